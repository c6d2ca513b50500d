#ifndef KESSEL_THREED_STABILIZATION_H
#define KESSEL_THREED_STABILIZATION_H

#include <deal.II/base/derivative_form.h>
#include <deal.II/base/tensor.h>

#include <cmath>

namespace kessel::threed
{
  /**
   * The element metric G_ij = sum_kl dxi_k/dx_i c_kl dxi_l/dx_j from the
   * inverse Jacobian (dxi_k/dx_i). The constants of tau_M (C_I = 36, C_t =
   * 4) belong to the bi-unit cube [-1, 1]^3, whose dxi/dx is twice deal.II's
   * [0, 1]^3: c = 4 I for hexahedra. For tetrahedra c = 2^{-2/3} [2 1 1; 1 2
   * 1; 1 1 2], which makes G isotropic on a regular tetrahedron (the
   * correction of Whiting and Jansen, as in PHASTA and PERIGEE).
   */
  inline dealii::Tensor<2, 3>
  element_metric(const dealii::DerivativeForm<1, 3, 3> &inverse_jacobian,
                 const bool                             simplex)
  {
    dealii::Tensor<2, 3> g;
    const double         s = simplex ? std::pow(2., -2. / 3.) : 4.;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        for (unsigned int k = 0; k < 3; ++k)
          for (unsigned int l = 0; l < 3; ++l)
            {
              const double c =
                simplex ? (k == l ? 2. : 1.) : (k == l ? 1. : 0.);
              g[i][j] +=
                s * inverse_jacobian[k][i] * c * inverse_jacobian[l][j];
            }
    return g;
  }

  /// tau_M = 1 / (rho sqrt(C_t/dt^2 + u.G u + C_I nu^2 G:G)) (s cm^3/g, so
  /// that tau_M r_M is a velocity).
  inline double
  tau_momentum(const dealii::Tensor<2, 3> &g,
               const dealii::Tensor<1, 3> &u,
               const double                density,
               const double                viscosity,
               const double                dt,
               const double                c_inverse,
               const double                c_time)
  {
    const double nu = viscosity / density;
    return 1. / (density *
                 std::sqrt(c_time / (dt * dt) + u * (g * u) +
                           c_inverse * nu * nu * dealii::scalar_product(g, g)));
  }

  /// tau_C = 1 / (tau_M tr G) (g/(cm s), a viscosity).
  inline double
  tau_continuity(const dealii::Tensor<2, 3> &g, const double tau_m)
  {
    return 1. / (tau_m * dealii::trace(g));
  }
} // namespace kessel::threed

#endif
