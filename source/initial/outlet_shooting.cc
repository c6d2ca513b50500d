#include <deal.II/base/exceptions.h>
#include <deal.II/lac/vector.h>

#include <kessel/initial/outlet_shooting.h>

#include <algorithm>
#include <cmath>

namespace kessel::initial
{
  OutletShooting::OutletShooting(
    const std::vector<lumped::RCRParameters> &outlets,
    const double                              period)
  {
    const unsigned int m = outlets.size();
    AssertThrow(m > 0 && period > 0.,
                dealii::ExcMessage("Outlet shooting needs RCR outlets and a "
                                   "cardiac period."));
    // dP/dt = M P of the star network without inflow and distal pressure.
    double conductance = 0.;
    for (const auto &o : outlets)
      conductance += 1. / o.proximal_resistance;
    dealii::FullMatrix<double> M(m, m);
    for (unsigned int k = 0; k < m; ++k)
      {
        const auto &o = outlets[k];
        // P_0 = sum_j (P_j / Rp_j) / sum_j (1 / Rp_j).
        for (unsigned int j = 0; j < m; ++j)
          M(k, j) += 1. / (o.proximal_resistance * conductance *
                           outlets[j].proximal_resistance * o.capacitance);
        M(k, k) -= (1. / o.proximal_resistance + 1. / o.distal_resistance) /
                   o.capacitance;
      }
    // RK4 with a step well below the fastest time constant.
    double fastest = 1e300;
    for (unsigned int k = 0; k < m; ++k)
      fastest = std::min(fastest, 1. / std::abs(M(k, k)));
    const unsigned int n_steps =
      std::max(100u,
               static_cast<unsigned int>(std::ceil(10. * period / fastest)));
    const double h = period / n_steps;
    map.reinit(m, m);
    dealii::Vector<double> p(m), k1(m), k2(m), k3(m), k4(m), tmp(m);
    for (unsigned int c = 0; c < m; ++c)
      {
        p    = 0.;
        p[c] = 1.;
        for (unsigned int s = 0; s < n_steps; ++s)
          {
            M.vmult(k1, p);
            tmp = p;
            tmp.add(0.5 * h, k1);
            M.vmult(k2, tmp);
            tmp = p;
            tmp.add(0.5 * h, k2);
            M.vmult(k3, tmp);
            tmp = p;
            tmp.add(h, k3);
            M.vmult(k4, tmp);
            p.add(h / 6., k1, h / 3., k2);
            p.add(h / 3., k3, h / 6., k4);
          }
        for (unsigned int r = 0; r < m; ++r)
          map(r, c) = p[r];
      }
    newton.reinit(m, m);
    for (unsigned int r = 0; r < m; ++r)
      for (unsigned int c = 0; c < m; ++c)
        newton(r, c) = (r == c ? 1. : 0.) - map(r, c);
    newton.gauss_jordan();
  }



  std::vector<double>
  OutletShooting::step(const std::vector<double> &start,
                       const std::vector<double> &end) const
  {
    const unsigned int m = start.size();
    AssertThrow(m == map.m() && end.size() == m,
                dealii::ExcMessage("Outlet shooting: one pressure per RCR."));
    dealii::Vector<double> residual(m), correction(m);
    for (unsigned int k = 0; k < m; ++k)
      residual[k] = end[k] - start[k];
    newton.vmult(correction, residual);
    std::vector<double> next(m);
    for (unsigned int k = 0; k < m; ++k)
      next[k] = start[k] + correction[k];
    return next;
  }



  const dealii::FullMatrix<double> &
  OutletShooting::cycle_map() const
  {
    return map;
  }
} // namespace kessel::initial
