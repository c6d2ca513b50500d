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
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <kessel/initial/outlet_shooting.h>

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
}
