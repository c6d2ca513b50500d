// Surrogate-Newton shooting of the outlet capacitor pressures
// (initial::OutletShooting) on a model where the answer is known: the star
// network of three RCR outlets (tau/T = 3, 4, 5) driven by a pulsatile
// inflow, integrated independently here by RK4 (2,000 steps per cycle).
// Its periodic state P* is the fixed point of the affine cycle map, found
// by probing the map. Printed: the relative distance |P - P*| / |P*| of the
// capacitor pressures at the start of each cycle, starting from P = 0, for
// the plain run (no step: it decays like e^{-nT/tau}), with the step and an
// exact surrogate (one step lands on P*), and with the step when the
// "truth" has its proximal resistances 1.5 and 3 times the surrogate's
// (the 3D model's unknown vessel resistance).
// The same for the star of one RCR and two coronary outlets (Kim et al.,
// svZeroDSolver's CORONARY, with an intramyocardial pressure Pim(t); slowest
// tau/T about 3.4) on all five outlet states (the general constructor from
// the outlets' linear systems): the truth integrated here from the circuit
// equations, the truth's Ra1 and Rp 1.5 times the surrogate's.
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <kessel/initial/outlet_shooting.h>
#include <kessel/periodicity/outlet_model.h>

#include "coronary_star.h"

#include <cmath>
#include <iomanip>
#include <iostream>

namespace
{
  using kessel::lumped::RCRParameters;

  std::vector<RCRParameters>
  outlets(const double rp_scale)
  {
    std::vector<RCRParameters> o(3);
    const double               rp[]  = {100., 150., 200.};
    const double               rd[]  = {1000., 1500., 2000.};
    const double               tau[] = {3., 4., 5.};
    for (unsigned int k = 0; k < 3; ++k)
      {
        o[k].proximal_resistance = rp_scale * rp[k];
        o[k].distal_resistance   = rd[k];
        o[k].capacitance         = tau[k] / rd[k];
        o[k].distal_pressure     = 0.;
      }
    return o;
  }

  /// One cycle (T = 1 s) of the star network from @p p.
  std::vector<double>
  cycle(const std::vector<RCRParameters> &o, std::vector<double> p)
  {
    const unsigned int n   = 2000;
    const double       h   = 1. / n;
    const auto         rhs = [&](const double t, const std::vector<double> &x) {
      const double q_in = 60. * (1. - std::cos(2. * M_PI * t));
      double       g = 0., s = q_in;
      for (unsigned int k = 0; k < 3; ++k)
        {
          g += 1. / o[k].proximal_resistance;
          s += x[k] / o[k].proximal_resistance;
        }
      const double        p0 = s / g;
      std::vector<double> d(3);
      for (unsigned int k = 0; k < 3; ++k)
        d[k] = ((p0 - x[k]) / o[k].proximal_resistance -
                x[k] / o[k].distal_resistance) /
               o[k].capacitance;
      return d;
    };
    const auto axpy = [](const std::vector<double> &x,
                         const double               a,
                         const std::vector<double> &y) {
      std::vector<double> z(x);
      for (unsigned int k = 0; k < x.size(); ++k)
        z[k] += a * y[k];
      return z;
    };
    for (unsigned int i = 0; i < n; ++i)
      {
        const double t  = i * h;
        const auto   k1 = rhs(t, p);
        const auto   k2 = rhs(t + h / 2., axpy(p, h / 2., k1));
        const auto   k3 = rhs(t + h / 2., axpy(p, h / 2., k2));
        const auto   k4 = rhs(t + h, axpy(p, h, k3));
        for (unsigned int k = 0; k < 3; ++k)
          p[k] += h / 6. * (k1[k] + 2. * k2[k] + 2. * k3[k] + k4[k]);
      }
    return p;
  }

  /// The fixed point of the affine map P -> A P + b.
  std::vector<double>
  periodic_state(const std::vector<RCRParameters> &o)
  {
    const auto                 b = cycle(o, {0., 0., 0.});
    dealii::FullMatrix<double> I_A(3, 3);
    for (unsigned int c = 0; c < 3; ++c)
      {
        std::vector<double> e(3, 0.);
        e[c]         = 1e4;
        const auto a = cycle(o, e);
        for (unsigned int r = 0; r < 3; ++r)
          I_A(r, c) = (r == c ? 1. : 0.) - (a[r] - b[r]) / 1e4;
      }
    I_A.gauss_jordan();
    dealii::Vector<double> rhs(b.begin(), b.end()), x(3);
    I_A.vmult(x, rhs);
    return {x[0], x[1], x[2]};
  }

  double
  distance(const std::vector<double> &p, const std::vector<double> &q)
  {
    double d = 0., n = 0.;
    for (unsigned int k = 0; k < 3; ++k)
      {
        d += (p[k] - q[k]) * (p[k] - q[k]);
        n += q[k] * q[k];
      }
    return std::sqrt(d / n);
  }

  /// The star of an RCR and two coronaries; @p scale multiplies the
  /// series resistances (Rp, Ra1). States Pc, then Pa and z = Pb - Pim of
  /// each coronary.
  struct CoronaryStar
  {
    double                                 scale = 1.;
    RCRParameters                          rcr;
    kessel::lumped::CoronaryBC::Parameters cor[2];

    explicit CoronaryStar(const double scale)
      : scale(scale)
    {
      coronary_star::set_outlets(rcr, cor);
    }

    std::vector<double>
    rhs(const double t, const std::vector<double> &x) const
    {
      const double q_in = 60. * (1. - std::cos(2. * M_PI * t));
      const double rp   = scale * rcr.proximal_resistance;
      double       g = 1. / rp, s = q_in + x[0] / rp;
      for (unsigned int k = 0; k < 2; ++k)
        {
          g += 1. / (scale * cor[k].Ra);
          s += x[1 + 2 * k] / (scale * cor[k].Ra);
        }
      const double        p0 = s / g;
      std::vector<double> d(5);
      d[0] = ((p0 - x[0]) / rp -
              (x[0] - rcr.distal_pressure) / rcr.distal_resistance) /
             rcr.capacitance;
      for (unsigned int k = 0; k < 2; ++k)
        {
          const auto  &c  = cor[k];
          const double pa = x[1 + 2 * k], pb = x[2 + 2 * k] + c.Pim.value(t);
          const double q = (p0 - pa) / (scale * c.Ra);
          d[1 + 2 * k]   = (q - (pa - pb) / c.Ram) / c.Ca;
          d[2 + 2 * k]   = ((pa - pb) / c.Ram - (pb - c.Pv) / c.Rv) / c.Cim;
        }
      return d;
    }

    /// One cycle (T = 1 s) from @p x, RK4 with 4,000 steps.
    std::vector<double>
    cycle(std::vector<double> x) const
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
      for (unsigned int i = 0; i < n; ++i)
        {
          const double t  = i * h;
          const auto   k1 = rhs(t, x);
          const auto   k2 = rhs(t + h / 2., axpy(x, h / 2., k1));
          const auto   k3 = rhs(t + h / 2., axpy(x, h / 2., k2));
          const auto   k4 = rhs(t + h, axpy(x, h, k3));
          for (unsigned int k = 0; k < x.size(); ++k)
            x[k] += h / 6. * (k1[k] + 2. * k2[k] + 2. * k3[k] + k4[k]);
        }
      return x;
    }

    /// The fixed point of the cycle map, by probing it.
    std::vector<double>
    periodic_state() const
    {
      const unsigned int         m = 5;
      const auto                 b = cycle(std::vector<double>(m, 0.));
      dealii::FullMatrix<double> I_A(m, m);
      for (unsigned int c = 0; c < m; ++c)
        {
          std::vector<double> e(m, 0.);
          e[c]         = 1e4;
          const auto a = cycle(e);
          for (unsigned int r = 0; r < m; ++r)
            I_A(r, c) = (r == c ? 1. : 0.) - (a[r] - b[r]) / 1e4;
        }
      I_A.gauss_jordan();
      dealii::Vector<double> rhs(b.begin(), b.end()), x(m);
      I_A.vmult(x, rhs);
      return std::vector<double>(x.begin(), x.end());
    }
  };

  double
  distance_n(const std::vector<double> &p, const std::vector<double> &q)
  {
    double d = 0., n = 0.;
    for (unsigned int k = 0; k < p.size(); ++k)
      {
        d += (p[k] - q[k]) * (p[k] - q[k]);
        n += q[k] * q[k];
      }
    return std::sqrt(d / n);
  }
} // namespace

int
main()
{
  const kessel::initial::OutletShooting shooting(outlets(1.), 1.);
  std::cout << std::scientific << std::setprecision(2);
  for (const auto &[label, scale, step] :
       std::vector<std::tuple<std::string, double, bool>>{
         {"no step", 1., false},
         {"step, exact surrogate", 1., true},
         {"step, truth Rp x1.5", 1.5, true},
         {"step, truth Rp x3", 3., true}})
    {
      const auto          truth = outlets(scale);
      const auto          p_inf = periodic_state(truth);
      std::vector<double> p(3, 0.);
      std::cout << label << ':';
      for (unsigned int n = 0; n < 5; ++n)
        {
          const double d = distance(p, p_inf);
          std::cout << "  " << (d < 1e-7 ? 0. : d);
          const auto end = cycle(truth, p);
          p              = step ? shooting.step(p, end) : end;
        }
      std::cout << '\n';
    }

  // The coronary star, on all outlet states.
  const CoronaryStar                        surrogate(1.);
  std::vector<kessel::lumped::LinearOutlet> linear = {
    kessel::periodicity::OutletModel(surrogate.rcr).linear_system()};
  for (const auto &c : surrogate.cor)
    linear.push_back(
      kessel::periodicity::OutletModel::make_coronary(c).linear_system());
  const kessel::initial::OutletShooting general(linear, 1.);
  const auto                            tau =
    kessel::periodicity::OutletModel::make_coronary(surrogate.cor[0])
      .time_constant();
  std::cout << "RCR and two coronaries (slowest coronary tau/T " << std::fixed
            << std::setprecision(2) << tau << "):\n"
            << std::scientific;
  for (const auto &[label, scale, step] :
       std::vector<std::tuple<std::string, double, bool>>{
         {"no step", 1., false},
         {"step, exact surrogate", 1., true},
         {"step, truth Rp and Ra1 x1.5", 1.5, true}})
    {
      const CoronaryStar  truth(scale);
      const auto          x_inf = truth.periodic_state();
      std::vector<double> x(5, 0.);
      std::cout << label << ':';
      for (unsigned int n = 0; n < 5; ++n)
        {
          const double d = distance_n(x, x_inf);
          std::cout << "  " << (d < 1e-7 ? 0. : d);
          const auto end = truth.cycle(x);
          x              = step ? general.step(x, end) : end;
        }
      std::cout << '\n';
    }
}
