#include <deal.II/base/exceptions.h>
#include <deal.II/lac/vector.h>

#include <kessel/initial/outlet_shooting.h>

#include <algorithm>
#include <cmath>

namespace kessel::initial
{
  namespace
  {
    /// An RCR as a linear outlet: C dPc/dt = Q - Pc/Rd, P = Pc + Rp Q (its
    /// distal pressure, a source, does not enter the cycle map's matrix).
    std::vector<lumped::LinearOutlet>
    linear_outlets(const std::vector<lumped::RCRParameters> &outlets)
    {
      std::vector<lumped::LinearOutlet> linear;
      for (const auto &o : outlets)
        {
          lumped::LinearOutlet l;
          l.M.reinit(1, 1);
          l.M(0, 0) = -1. / (o.distal_resistance * o.capacitance);
          l.b.reinit(1);
          l.b[0] = 1. / o.capacitance;
          l.c.reinit(1);
          l.c[0] = 1.;
          l.d    = o.proximal_resistance;
          linear.push_back(l);
        }
      return linear;
    }

    /// The time constants (s, slowest first) of dx/dt = M x.
    std::vector<double>
    modes(const dealii::FullMatrix<double> &M)
    {
      lumped::LinearOutlet l;
      l.M = M;
      l.b.reinit(M.m());
      return l.time_constants();
    }
  } // namespace



  OutletShooting::OutletShooting(
    const std::vector<lumped::RCRParameters> &outlets,
    const double                              period)
    : OutletShooting(linear_outlets(outlets), period)
  {}



  OutletShooting::OutletShooting(
    const std::vector<lumped::LinearOutlet> &outlets,
    const double                             period,
    const double                             centre)
  {
    AssertThrow(period > 0.,
                dealii::ExcMessage("Outlet shooting needs a cardiac period."));
    star = star_matrix(outlets, centre);
    set_map(exponential_map(star, period));
  }



  dealii::FullMatrix<double>
  star_matrix(const std::vector<lumped::LinearOutlet> &outlets,
              const double                             centre)
  {
    AssertThrow(!outlets.empty() && centre >= 0.,
                dealii::ExcMessage("The star network needs outlets and a "
                                   "centre compliance >= 0."));
    // dx/dt = M x of the star network without inflow and sources:
    // P_0 = sum_j (c_j.x_j / d_j) / sum_j (1 / d_j) (no centre compliance);
    // with one, P_0 is the last state, C_0 dP_0/dt = -sum_j (P_0 -
    // c_j.x_j) / d_j.
    std::vector<unsigned int> first;
    unsigned int              m           = 0;
    double                    conductance = 0.;
    for (const auto &o : outlets)
      {
        AssertThrow(o.d > 0.,
                    dealii::ExcMessage(
                      "Outlet shooting needs a series resistance (Rp, Ra1) "
                      "> 0 at every outlet."));
        first.push_back(m);
        m += o.n_states();
        conductance += 1. / o.d;
      }
    dealii::FullMatrix<double> M(m + (centre > 0.), m + (centre > 0.));
    for (unsigned int k = 0; k < outlets.size(); ++k)
      {
        const auto &o = outlets[k];
        for (unsigned int r = 0; r < o.n_states(); ++r)
          {
            for (unsigned int c = 0; c < o.n_states(); ++c)
              M(first[k] + r, first[k] + c) +=
                o.M(r, c) - o.b[r] * o.c[c] / o.d;
            if (centre > 0.)
              M(first[k] + r, m) += o.b[r] / o.d;
            else
              for (unsigned int j = 0; j < outlets.size(); ++j)
                for (unsigned int c = 0; c < outlets[j].n_states(); ++c)
                  M(first[k] + r, first[j] + c) +=
                    o.b[r] * outlets[j].c[c] /
                    (o.d * conductance * outlets[j].d);
          }
        if (centre > 0.)
          for (unsigned int c = 0; c < o.n_states(); ++c)
            M(m, first[k] + c) += o.c[c] / (o.d * centre);
      }
    if (centre > 0.)
      M(m, m) = -conductance / centre;
    return M;
  }



  std::vector<double>
  star_time_constants(const std::vector<lumped::LinearOutlet> &outlets,
                      const double                             centre)
  {
    return modes(star_matrix(outlets, centre));
  }



  OutletShooting::OutletShooting(const dealii::FullMatrix<double> &cycle_map)
  {
    AssertThrow(cycle_map.m() > 0 && cycle_map.m() == cycle_map.n(),
                dealii::ExcMessage("Outlet shooting: a square cycle map."));
    set_map(cycle_map);
  }



  void
  OutletShooting::set_map(const dealii::FullMatrix<double> &cycle_map)
  {
    map                  = cycle_map;
    const unsigned int m = map.m();
    newton.reinit(m, m);
    for (unsigned int r = 0; r < m; ++r)
      for (unsigned int c = 0; c < m; ++c)
        newton(r, c) = (r == c ? 1. : 0.) - map(r, c);
    newton.gauss_jordan();
  }



  dealii::FullMatrix<double>
  OutletShooting::exponential_map(const dealii::FullMatrix<double> &M,
                                  const double                      period)
  {
    const unsigned int m = M.m();
    // RK4 with a step well below the fastest time constant.
    double fastest = 1e300;
    for (unsigned int k = 0; k < m; ++k)
      fastest = std::min(fastest, 1. / std::abs(M(k, k)));
    const unsigned int n_steps =
      std::max(100u,
               static_cast<unsigned int>(std::ceil(10. * period / fastest)));
    const double               h = period / n_steps;
    dealii::FullMatrix<double> map(m, m);
    dealii::Vector<double>     p(m), k1(m), k2(m), k3(m), k4(m), tmp(m);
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
    return map;
  }



  std::vector<double>
  OutletShooting::step(const std::vector<double> &start,
                       const std::vector<double> &end) const
  {
    const unsigned int m = start.size();
    AssertThrow(m == map.m() && end.size() == m,
                dealii::ExcMessage("Outlet shooting: one value per outlet "
                                   "state."));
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



  std::vector<double>
  OutletShooting::time_constants() const
  {
    if (star.m() == 0)
      return {};
    return modes(star);
  }
} // namespace kessel::initial
