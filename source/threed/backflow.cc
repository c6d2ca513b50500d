#include <kessel/threed/backflow.h>

namespace kessel::threed
{
  void
  add_backflow_terms(const dealii::FEFaceValues<3>                  &face,
                     const std::vector<std::array<unsigned int, 4>> &dof,
                     const dealii::Vector<double> &local_state,
                     const double                  beta_rho,
                     const double                  d_state,
                     dealii::Vector<double>       &cell_rhs,
                     dealii::FullMatrix<double>   *cell_matrix)
  {
    const unsigned int  nv = dof.size();
    std::vector<double> phi(nv);
    for (unsigned int q = 0; q < face.n_quadrature_points; ++q)
      {
        dealii::Tensor<1, 3> u;
        for (unsigned int a = 0; a < nv; ++a)
          {
            phi[a] = face.shape_value(dof[a][0], q);
            for (unsigned int c = 0; c < 3; ++c)
              u[c] += phi[a] * local_state(dof[a][c]);
          }
        const auto  &n  = face.normal_vector(q);
        const double un = u * n;
        if (un >= 0.)
          continue;
        // R_w = -beta rho (u.n) (w.u) where u.n < 0.
        const double JxW = face.JxW(q);
        for (unsigned int a = 0; a < nv; ++a)
          for (unsigned int c = 0; c < 3; ++c)
            cell_rhs(dof[a][c]) += beta_rho * un * phi[a] * u[c] * JxW;
        if (cell_matrix == nullptr)
          continue;
        // d/du [(u.n) u] = (u.n) I + u (x) n.
        const double s = -beta_rho * d_state * JxW;
        for (unsigned int a = 0; a < nv; ++a)
          for (unsigned int b = 0; b < nv; ++b)
            {
              const double ab = s * phi[a] * phi[b];
              if (ab == 0.)
                continue;
              for (unsigned int c = 0; c < 3; ++c)
                {
                  (*cell_matrix)(dof[a][c], dof[b][c]) += ab * un;
                  for (unsigned int e = 0; e < 3; ++e)
                    (*cell_matrix)(dof[a][c], dof[b][e]) += ab * u[c] * n[e];
                }
            }
      }
  }
} // namespace kessel::threed
