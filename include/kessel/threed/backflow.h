#ifndef KESSEL_THREED_BACKFLOW_H
#define KESSEL_THREED_BACKFLOW_H

#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <array>
#include <vector>

namespace kessel::threed
{
  /**
   * Backflow stabilisation on one outlet face (Esmaily-Moghadam et al.
   * 2011): the traction gains beta rho (u.n)_- u, (u.n)_- = min(u.n, 0),
   * which removes the kinetic energy that flow entering through an outlet
   * would otherwise bring in (the boundary term rho/2 |u|^2 u.n of the
   * energy balance) and keeps aortic outlets with flow reversal stable;
   * it vanishes where the flow leaves.
   *
   * Adds -R (the residual term -(w, beta rho (u.n)_- u)_face) to
   * @p cell_rhs and, if @p cell_matrix is given, dR/du_{n+1} = @p d_state
   * dR/du to it; @p local_state holds the cell's dofs of the velocity at
   * which the momentum equation is evaluated, @p dof[a][c] the cell dof of
   * component c at node a.
   */
  void
  add_backflow_terms(const dealii::FEFaceValues<3>                  &face,
                     const std::vector<std::array<unsigned int, 4>> &dof,
                     const dealii::Vector<double> &local_state,
                     const double                  beta_rho,
                     const double                  d_state,
                     dealii::Vector<double>       &cell_rhs,
                     dealii::FullMatrix<double>   *cell_matrix);
} // namespace kessel::threed

#endif
