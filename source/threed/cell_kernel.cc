// The stabilised Navier-Stokes equations on one cell: residual and tangent.
#include <kessel/threed/cell_kernel.h>
#include <kessel/threed/stabilization.h>

#include <array>

namespace kessel::threed
{
  DofTable
  dof_table(const dealii::FiniteElement<3> &fe)
  {
    DofTable dof(fe.n_dofs_per_cell() / 4);
    for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
      {
        const auto [c, a] = fe.system_to_component_index(i);
        dof[a][c]         = i;
      }
    return dof;
  }



  void
  assemble_cell(const dealii::FEValues<3>    &fe_values,
                const DofTable               &dof,
                const dealii::Vector<double> &local_evaluation,
                const dealii::Vector<double> &local_current,
                const dealii::Vector<double> &local_rate,
                const KernelCoefficients     &k,
                dealii::FullMatrix<double>   *matrix,
                dealii::Vector<double>       &cell_rhs)
  {
    const double       rho = k.rho, mu = k.mu, dt = k.dt, cm = k.cm, cf = k.cf;
    const bool         simplex     = k.simplex;
    const bool         with_matrix = matrix != nullptr;
    const unsigned int nv          = dof.size();
    const unsigned int nq          = fe_values.n_quadrature_points;
    AssertThrow(nv <= 8, dealii::ExcMessage("At most 8 nodes per cell."));
    std::array<double, 8>               phi, u_grad_phi;
    std::array<dealii::Tensor<1, 3>, 8> grad_phi;
    for (unsigned int q = 0; q < nq; ++q)
      {
        // Shape functions and the states at this point.
        dealii::Tensor<1, 3> u, u_t, grad_p;
        dealii::Tensor<2, 3> grad_u;
        double               p_value = 0., div_new = 0.;
        for (unsigned int a = 0; a < nv; ++a)
          {
            phi[a]      = fe_values.shape_value(dof[a][0], q);
            grad_phi[a] = fe_values.shape_grad(dof[a][0], q);
            for (unsigned int c = 0; c < 3; ++c)
              {
                const unsigned int i = dof[a][c];
                u[c] += phi[a] * local_evaluation(i);
                u_t[c] += phi[a] * local_rate(i);
                grad_u[c] += local_evaluation(i) * grad_phi[a];
                div_new += local_current(i) * grad_phi[a][c];
              }
            p_value += phi[a] * local_current(dof[a][3]);
            grad_p += local_current(dof[a][3]) * grad_phi[a];
          }
        // The advecting velocity (none for Stokes).
        const dealii::Tensor<1, 3> u_adv = k.convection ? u : 0. * u;
        const dealii::Tensor<2, 3> grad_u_adv =
          k.convection ? grad_u : 0. * grad_u;
        for (unsigned int a = 0; a < nv; ++a)
          u_grad_phi[a] = u_adv * grad_phi[a];
        const auto   g = element_metric(fe_values.inverse_jacobian(q), simplex);
        const double tau_m =
          tau_momentum(g, u_adv, rho, mu, dt, k.c_inverse, k.c_time);
        const double               tau_c   = tau_continuity(g, tau_m);
        const dealii::Tensor<1, 3> inertia = rho * (u_t + grad_u * u_adv);
        const dealii::Tensor<1, 3> r_m     = inertia + grad_p;
        const double               div_u   = dealii::trace(grad_u);
        const dealii::Tensor<2, 3> strain =
          k.symmetric_viscous ? grad_u + dealii::transpose(grad_u) : grad_u;
        const double JxW = fe_values.JxW(q);
        // Residual R (the right-hand side is -R). Continuity at
        // t_{n+1}, so that the cap flows balance at every step.
        for (unsigned int a = 0; a < nv; ++a)
          {
            const double supg = tau_m * rho * u_grad_phi[a];
            for (unsigned int c = 0; c < 3; ++c)
              cell_rhs(dof[a][c]) -=
                (phi[a] * inertia[c] + mu * (strain[c] * grad_phi[a]) -
                 p_value * grad_phi[a][c] + supg * r_m[c] +
                 tau_c * grad_phi[a][c] * div_u) *
                JxW;
            cell_rhs(dof[a][3]) -=
              (phi[a] * div_new + tau_m * (grad_phi[a] * r_m)) * JxW;
          }
        if (!with_matrix)
          continue;
        // The tangent, with JxW folded into per-point factors. For
        // the velocity block (a, c) x (b, e):
        //   w_a phi_b rho cf du_c/dx_e + cf mu (dphi_b/dx_c dphi_a/dx_e
        //   + delta_ce grad phi_a . grad phi_b) + tau_M rho cf phi_b
        //   r_M,c dphi_a/dx_e + tau_C cf dphi_a/dx_c dphi_b/dx_e
        //   + delta_ce w_a rho (cm phi_b + cf u . grad phi_b),
        // w_a = phi_a + tau_M rho u . grad phi_a (Galerkin + SUPG).
        const dealii::Tensor<2, 3> k_conv = (rho * cf * JxW) * grad_u_adv;
        // The SUPG test function's derivative (Navier-Stokes only).
        const dealii::Tensor<1, 3> r_supg =
          (k.convection ? tau_m * rho * cf * JxW : 0.) * r_m;
        const double c_visc = cf * mu * JxW, c_lsic = tau_c * cf * JxW;
        const double c_pspg = tau_m * JxW;
        for (unsigned int a = 0; a < nv; ++a)
          {
            const auto  &ga     = grad_phi[a];
            const double w_a    = phi[a] + tau_m * rho * u_grad_phi[a];
            const double supg_a = tau_m * rho * u_grad_phi[a] * JxW;
            const dealii::Tensor<1, 3> lsic_a = c_lsic * ga;
            // PSPG row: tau_M rho cf sum_c dphi_a/dx_c du_c/dx_e.
            const dealii::Tensor<1, 3> pspg_a =
              (tau_m * rho * cf * JxW) * (ga * grad_u_adv);
            for (unsigned int b = 0; b < nv; ++b)
              {
                const auto  &gb   = grad_phi[b];
                const double diag = rho * (cm * phi[b] + cf * u_grad_phi[b]);
                const double grad_dot = ga * gb;
                const double s_conv   = w_a * phi[b];
                const double s_diag   = w_a * diag * JxW + c_visc * grad_dot;
                const dealii::Tensor<1, 3> x =
                  (k.symmetric_viscous ? c_visc : 0.) * gb + phi[b] * r_supg;
                for (unsigned int c = 0; c < 3; ++c)
                  {
                    const unsigned int i = dof[a][c];
                    for (unsigned int e = 0; e < 3; ++e)
                      (*matrix)(i, dof[b][e]) += s_conv * k_conv[c][e] +
                                                 x[c] * ga[e] +
                                                 lsic_a[c] * gb[e];
                    (*matrix)(i, dof[b][c]) += s_diag;
                    (*matrix)(i, dof[b][3]) +=
                      -phi[b] * JxW * ga[c] + supg_a * gb[c];
                  }
                // Continuity row: Galerkin at n+1, PSPG at the
                // intermediate levels.
                const unsigned int i = dof[a][3];
                for (unsigned int e = 0; e < 3; ++e)
                  (*matrix)(i, dof[b][e]) += phi[a] * JxW * gb[e] +
                                             c_pspg * diag * ga[e] +
                                             phi[b] * pspg_a[e];
                (*matrix)(i, dof[b][3]) += c_pspg * grad_dot;
              }
          }
      }
  }
} // namespace kessel::threed
