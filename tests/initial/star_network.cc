// The star network with fitted branches (initial::StarNetwork), the
// surrogate of the surrogate-Newton outlet step, on a model where the answer
// is known: an RCR and two coronary outlets (svZeroDSolver's CORONARY, with
// an intramyocardial pressure Pim(t); slowest tau/T about 3.4) that hang on
// the inflow node through branches with a resistance, an inertance and a
// constant pressure drop each (the 3D model's share of the way to each cap,
// which the outlets' own parameters do not contain). The truth is
// integrated here by RK4 (4,000 steps per cycle) from the circuit
// equations, its flows states of their own. Printed:
// - the discrete star without branches against OutletShooting's continuous
//   star (exp(M T)): the cycle maps converge, at first order in the step,
//   because a state jump keeps the flows of the step before it (as the 3D
//   run does: the flows follow within the first step);
// - the fit to the truth's first cycle from rest, sampled at the run's
//   100 steps: the cap-flow misfit before and after, and the branches found
//   against the truth's (the pressure drops up to a common constant, which
//   the flows cannot see);
// - the distance |x - x*| / |x*| of all five outlet states to the truth's
//   periodic state at the start of cycles 1-4 with the step after every
//   cycle, for the continuous star (OutletShooting), the discrete star
//   without branches, and the fitted star (refitted after every cycle);
//   the fitted star must land 10 times closer after one step.
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <kessel/initial/outlet_shooting.h>
#include <kessel/initial/star_network.h>
#include <kessel/periodicity/outlet_model.h>

#include "coronary_star.h"

#include <cmath>
#include <iomanip>
#include <iostream>

namespace
{
  using kessel::lumped::RCRParameters;

  const double R_branch[]  = {10., 30., 25.};   // dyn s/cm^5
  const double L_branch[]  = {0.5, 1.5, 1.2};   // g/cm^4
  const double dP_branch[] = {0., 300., -200.}; // dyn/cm^2

  double
  inflow(const double t)
  {
    return 60. * (1. - std::cos(2. * M_PI * t));
  }

  double
  dinflow(const double t)
  {
    return 120. * M_PI * std::sin(2. * M_PI * t);
  }

  struct Truth
  {
    RCRParameters                          rcr;
    kessel::lumped::CoronaryBC::Parameters cor[2];

    Truth()
    {
      coronary_star::set_outlets(rcr, cor);
    }

    std::vector<kessel::lumped::LinearOutlet>
    linear_systems() const
    {
      std::vector<kessel::lumped::LinearOutlet> l = {
        kessel::periodicity::OutletModel(rcr).linear_system()};
      for (const auto &c : cor)
        l.push_back(
          kessel::periodicity::OutletModel::make_coronary(c).linear_system());
      return l;
    }

    /// States Pc, then Pa and z = Pb - Pim of each coronary, then the
    /// three branch flows. L_k dQ_k/dt = P_0 - P_k - R_k Q_k - dP_k with
    /// P_k = x + Rp Q (RCR), Pa + Ra1 Q (coronary); sum_k dQ_k/dt = dQ_in/dt
    /// gives P_0.
    std::vector<double>
    rhs(const double t, const std::vector<double> &x) const
    {
      double p[3], d_series[3];
      p[0]        = x[0];
      d_series[0] = rcr.proximal_resistance;
      for (unsigned int k = 0; k < 2; ++k)
        {
          p[1 + k]        = x[1 + 2 * k];
          d_series[1 + k] = cor[k].Ra;
        }
      double num = dinflow(t), den = 0.;
      for (unsigned int k = 0; k < 3; ++k)
        {
          const double q = x[5 + k];
          num += (p[k] + (d_series[k] + R_branch[k]) * q + dP_branch[k]) /
                 L_branch[k];
          den += 1. / L_branch[k];
        }
      const double        p0 = num / den;
      std::vector<double> d(8);
      for (unsigned int k = 0; k < 3; ++k)
        d[5 + k] =
          (p0 - p[k] - (d_series[k] + R_branch[k]) * x[5 + k] - dP_branch[k]) /
          L_branch[k];
      d[0] = (x[5] - (x[0] - rcr.distal_pressure) / rcr.distal_resistance) /
             rcr.capacitance;
      for (unsigned int k = 0; k < 2; ++k)
        {
          const auto  &c  = cor[k];
          const double pa = x[1 + 2 * k], pb = x[2 + 2 * k] + c.Pim.value(t);
          d[1 + 2 * k] = (x[6 + k] - (pa - pb) / c.Ram) / c.Ca;
          d[2 + 2 * k] = ((pa - pb) / c.Ram - (pb - c.Pv) / c.Rv) / c.Cim;
        }
      return d;
    }

    /// One cycle (T = 1 s) from @p x; @p flows (if given) gets the branch
    /// flows every @p every steps, from t = 0 on.
    std::vector<double>
    cycle(std::vector<double>               x,
          std::vector<std::vector<double>> *flows = nullptr,
          const unsigned int                every = 40) const
    {
      const unsigned int n    = 4000;
      const double       h    = 1. / n;
      const auto         axpy = [](std::vector<double>        y,
                           const double               a,
                           const std::vector<double> &z) {
        for (unsigned int k = 0; k < y.size(); ++k)
          y[k] += a * z[k];
        return y;
      };
      if (flows)
        flows->assign(1, {x[5], x[6], x[7]});
      for (unsigned int i = 0; i < n; ++i)
        {
          const double t  = i * h;
          const auto   k1 = rhs(t, x);
          const auto   k2 = rhs(t + h / 2., axpy(x, h / 2., k1));
          const auto   k3 = rhs(t + h / 2., axpy(x, h / 2., k2));
          const auto   k4 = rhs(t + h, axpy(x, h, k3));
          for (unsigned int k = 0; k < x.size(); ++k)
            x[k] += h / 6. * (k1[k] + 2. * k2[k] + 2. * k3[k] + k4[k]);
          if (flows && (i + 1) % every == 0)
            flows->push_back({x[5], x[6], x[7]});
        }
      return x;
    }

    /// The fixed point of the cycle map, by probing it in the seven
    /// independent states (the RCR branch's flow is Q_in - Q_1 - Q_2).
    std::vector<double>
    periodic_state() const
    {
      const unsigned int m    = 7;
      const auto         full = [](const std::vector<double> &u) {
        std::vector<double> x(u.begin(), u.begin() + 5);
        x.push_back(inflow(0.) - u[5] - u[6]);
        x.push_back(u[5]);
        x.push_back(u[6]);
        return x;
      };
      const auto reduced = [](const std::vector<double> &x) {
        std::vector<double> u(x.begin(), x.begin() + 5);
        u.push_back(x[6]);
        u.push_back(x[7]);
        return u;
      };
      const std::vector<double>  zero(m, 0.);
      const auto                 b = reduced(cycle(full(zero)));
      dealii::FullMatrix<double> I_A(m, m);
      for (unsigned int c = 0; c < m; ++c)
        {
          auto e       = zero;
          e[c]         = 1e2;
          const auto a = reduced(cycle(full(e)));
          for (unsigned int r = 0; r < m; ++r)
            I_A(r, c) = (r == c ? 1. : 0.) - (a[r] - b[r]) / 1e2;
        }
      I_A.gauss_jordan();
      dealii::Vector<double> rhs(b.begin(), b.end()), u(m);
      I_A.vmult(u, rhs);
      return full(std::vector<double>(u.begin(), u.end()));
    }
  };

  double
  distance(const std::vector<double> &x, const std::vector<double> &y)
  {
    double d = 0., n = 0.;
    for (unsigned int k = 0; k < 5; ++k)
      {
        d += (x[k] - y[k]) * (x[k] - y[k]);
        n += y[k] * y[k];
      }
    return std::sqrt(d / n);
  }
} // namespace

int
main()
{
  const Truth truth;
  const auto  linear = truth.linear_systems();
  std::cout << std::scientific << std::setprecision(2);

  {
    // The time-discrete star converges to the continuous one (first order:
    // the first step's flows are those before the jump).
    const kessel::initial::OutletShooting continuous(linear, 1.);
    const auto                           &exact = continuous.cycle_map();
    std::cout << "discrete star without branches vs exp(M T), largest "
                 "difference relative to the largest entry:";
    double previous = 0.;
    for (const unsigned int n : {250u, 500u, 1000u})
      {
        const kessel::initial::StarNetwork fine(linear, 0., 1. / n, n);
        const auto discrete = fine.cycle_map(fine.no_branches());
        double     diff = 0., size = 0.;
        for (unsigned int r = 0; r < exact.m(); ++r)
          for (unsigned int c = 0; c < exact.n(); ++c)
            {
              diff = std::max(diff, std::abs(discrete(r, c) - exact(r, c)));
              size = std::max(size, std::abs(exact(r, c)));
            }
        std::cout << "  h = 1/" << n << " s: " << diff / size;
        if (previous > 0.)
          std::cout << " (ratio " << std::fixed << std::setprecision(1)
                    << previous / (diff / size) << std::scientific
                    << std::setprecision(2) << ')';
        previous = diff / size;
      }
    std::cout << '\n';
  }

  const kessel::initial::StarNetwork star(linear, 0., 0.01, 100);
  {
    std::vector<std::vector<double>> flows;
    truth.cycle(std::vector<double>(8, 0.), &flows);
    const auto fit = star.fit(std::vector<double>(5, 0.), flows);
    std::cout << "fit to the first cycle: cap-flow misfit " << fit.misfit_before
              << " -> " << fit.misfit_after
              << " (below 1e-2: " << (fit.misfit_after < 1e-2 ? "yes" : "no")
              << ")\n"
              << std::fixed << std::setprecision(1);
    for (unsigned int k = 0; k < 3; ++k)
      std::cout << "  branch " << k << ": R " << fit.branches.resistance[k]
                << " (truth " << R_branch[k] << "), L " << std::setprecision(2)
                << fit.branches.inertance[k] << " (truth " << L_branch[k]
                << "), dP - dP_0 " << std::setprecision(0)
                << fit.branches.pressure_drop[k] - fit.branches.pressure_drop[0]
                << " (truth " << dP_branch[k] - dP_branch[0] << ")\n"
                << std::setprecision(1);
    std::cout << std::scientific << std::setprecision(2);
  }

  const auto          x_inf = truth.periodic_state();
  std::vector<double> after_one;
  for (const std::string surrogate :
       {"continuous star", "discrete star", "fitted star"})
    {
      const kessel::initial::OutletShooting continuous(linear, 1.);
      std::vector<double>                   x(8, 0.);
      std::cout << surrogate << ':';
      for (unsigned int n = 0; n < 4; ++n)
        {
          std::cout << "  " << distance(x, x_inf);
          std::vector<std::vector<double>> flows;
          const auto                       end = truth.cycle(x, &flows);
          const std::vector<double>        start(x.begin(), x.begin() + 5),
            end5(end.begin(), end.begin() + 5);
          std::vector<double> next;
          if (surrogate == "continuous star")
            next = continuous.step(start, end5);
          else
            {
              const auto branches = surrogate == "fitted star" ?
                                      star.fit(start, flows).branches :
                                      star.no_branches();
              next = kessel::initial::OutletShooting(star.cycle_map(branches))
                       .step(start, end5);
            }
          std::copy(next.begin(), next.end(), x.begin());
          std::copy(end.begin() + 5, end.end(), x.begin() + 5);
          if (n == 0)
            after_one.push_back(distance(x, x_inf));
        }
      std::cout << '\n';
    }
  std::cout << "after one step the fitted star is 10 times closer than the "
               "continuous one: "
            << (after_one[2] * 10. < after_one[0] ? "yes" : "no") << '\n';
}
