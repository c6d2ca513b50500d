// The star network's time constants with a compliant centre (a deformable
// 3D wall's dV/dp, initial::star_time_constants): for one RCR the 2x2
// system C dPc/dt = (P0 - Pc)/Rp - Pc/Rd, C0 dP0/dt = -(P0 - Pc)/Rp has
// the rates of its trace and determinant, -(1/Rp + 1/Rd)/C - 1/(Rp C0) and
// 1/(Rp Rd C C0), in closed form. For three RCRs of one tau = Rd C and a
// small Rp the slowest mode is one RC, tau (sum C + C0) / sum C. Without a
// centre compliance the time constants are OutletShooting's. The
// surrogate-Newton step with the centre's pressure as a state (the wall's)
// against an RK4 truth of that star.
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <kessel/initial/outlet_shooting.h>
#include <kessel/lumped/linear_outlet.h>

#include <array>
#include <cmath>
#include <iomanip>
#include <iostream>

namespace
{
  kessel::lumped::LinearOutlet
  rcr(const double Rp, const double C, const double Rd)
  {
    kessel::lumped::LinearOutlet l;
    l.M.reinit(1, 1);
    l.M(0, 0) = -1. / (Rd * C);
    l.b.reinit(1);
    l.b[0] = 1. / C;
    l.c.reinit(1);
    l.c[0] = 1.;
    l.d    = Rp;
    return l;
  }

  /// One cycle (T = 1 s, inflow 60 (1 - cos 2 pi t)) of the star of
  /// @p rcrs (Rp, C, Rd) around a centre of compliance @p C0 by RK4 (2,000
  /// steps): the states Pc_k, then P0.
  std::vector<double>
  cycle(const std::vector<std::array<double, 3>> &rcrs,
        const double                              C0,
        std::vector<double>                       x)
  {
    const unsigned int n = 2000, m = rcrs.size();
    const double       h   = 1. / n;
    const auto         rhs = [&](const double t, const std::vector<double> &y) {
      std::vector<double> d(m + 1);
      double              out = 0.;
      for (unsigned int k = 0; k < m; ++k)
        {
          const auto [Rp, C, Rd] = rcrs[k];
          const double q         = (y[m] - y[k]) / Rp;
          d[k]                   = (q - y[k] / Rd) / C;
          out += q;
        }
      d[m] = (60. * (1. - std::cos(2. * M_PI * t)) - out) / C0;
      return d;
    };
    const auto axpy = [](std::vector<double> a, double c, const auto &b) {
      for (unsigned int k = 0; k < a.size(); ++k)
        a[k] += c * b[k];
      return a;
    };
    for (unsigned int i = 0; i < n; ++i)
      {
        const double t  = i * h;
        const auto   k1 = rhs(t, x);
        const auto   k2 = rhs(t + h / 2., axpy(x, h / 2., k1));
        const auto   k3 = rhs(t + h / 2., axpy(x, h / 2., k2));
        const auto   k4 = rhs(t + h, axpy(x, h, k3));
        for (unsigned int k = 0; k <= m; ++k)
          x[k] += h / 6. * (k1[k] + 2. * k2[k] + 2. * k3[k] + k4[k]);
      }
    return x;
  }
} // namespace


int
main()
{
  std::cout << std::scientific << std::setprecision(2);
  {
    const double Rp = 100., C = 1e-3, Rd = 1500., C0 = 4e-4;
    const auto   taus =
      kessel::initial::star_time_constants({rcr(Rp, C, Rd)}, C0);
    const double trace = -(1. / Rp + 1. / Rd) / C - 1. / (Rp * C0);
    const double det   = 1. / (Rp * Rd * C * C0);
    const double root  = std::sqrt(trace * trace - 4. * det);
    const double slow  = -1. / (0.5 * (trace + root)),
                 fast  = -1. / (0.5 * (trace - root));
    std::cout << "one RCR, C0 = 0.4 C: " << taus.size()
              << " modes; slow and fast time constants against the closed "
                 "form within 1e-10: "
              << (std::abs(taus.at(0) / slow - 1.) < 1e-10 &&
                      std::abs(taus[1] / fast - 1.) < 1e-10 ?
                    "yes" :
                    "NO")
              << "; the rigid model's Rd C " << std::fixed
              << std::setprecision(3) << Rd * C << " s, with the wall "
              << taus[0] << " s\n"
              << std::scientific;
  }
  {
    // tau = 2 s at each outlet, Rp = 1e-3 Rd.
    std::vector<kessel::lumped::LinearOutlet> outlets;
    double                                    sum_c = 0.;
    for (const double Rd : {1000., 1500., 2500.})
      {
        outlets.push_back(rcr(1e-3 * Rd, 2. / Rd, Rd));
        sum_c += 2. / Rd;
      }
    const double C0       = 0.5 * sum_c;
    const auto   wall     = kessel::initial::star_time_constants(outlets, C0);
    const auto   rigid    = kessel::initial::star_time_constants(outlets, 0.);
    const auto   shooting = kessel::initial::OutletShooting(outlets, 1.);
    const double lumped   = 2. * (sum_c + C0) / sum_c;
    std::cout << "three RCRs of tau 2 s, C0 = sum C / 2: slowest " << std::fixed
              << std::setprecision(4) << wall.at(0)
              << " s against one RC of tau (sum C + C0)/sum C = " << lumped
              << " s, within 1e-3: "
              << (std::abs(wall[0] / lumped - 1.) < 1e-3 ? "yes" : "NO")
              << "; without the wall " << rigid.at(0)
              << " s, OutletShooting's within 1e-12: "
              << (std::abs(rigid[0] / shooting.time_constants().at(0) - 1.) <
                      1e-12 ?
                    "yes" :
                    "NO")
              << '\n';
  }
  {
    // The surrogate-Newton step with the wall's pressure as a state: the
    // truth is the star with a compliant centre; its periodic state by
    // probing its affine cycle map. An exact surrogate lands on it in one
    // step; one whose Rp are 1.5 times too small (the 3D vessel's
    // resistance) converges over a few; the rigid star (the wall left to
    // drift) does not.
    const std::vector<std::array<double, 3>> truth = {{{150., 3e-3, 1000.}},
                                                      {{225., 2.67e-3, 1500.}},
                                                      {{300., 2e-3, 2500.}}};
    const double                             C0    = 4e-3;
    const unsigned int                       m     = truth.size();
    std::vector<double>                      zero(m + 1, 0.);
    const auto                               b = cycle(truth, C0, zero);
    dealii::FullMatrix<double>               I_A(m + 1, m + 1);
    for (unsigned int c = 0; c <= m; ++c)
      {
        std::vector<double> e(m + 1, 0.);
        e[c]         = 1e4;
        const auto a = cycle(truth, C0, e);
        for (unsigned int r = 0; r <= m; ++r)
          I_A(r, c) = (r == c ? 1. : 0.) - (a[r] - b[r]) / 1e4;
      }
    I_A.gauss_jordan();
    dealii::Vector<double> rhs(b.begin(), b.end()), periodic(m + 1);
    I_A.vmult(periodic, rhs);
    const auto distance = [&](const std::vector<double> &x) {
      double d = 0., n = 0.;
      for (unsigned int k = 0; k <= m; ++k)
        {
          d += (x[k] - periodic[k]) * (x[k] - periodic[k]);
          n += periodic[k] * periodic[k];
        }
      return std::sqrt(d / n);
    };
    for (const double scale : {1., 1. / 1.5})
      {
        std::vector<kessel::lumped::LinearOutlet> surrogate;
        for (const auto &[Rp, C, Rd] : truth)
          surrogate.push_back(rcr(scale * Rp, C, Rd));
        const kessel::initial::OutletShooting shooting(surrogate, 1., C0);
        std::vector<double>                   x = zero;
        std::cout << (scale == 1. ? "exact surrogate:" : "surrogate Rp / 1.5:")
                  << std::scientific << std::setprecision(2);
        for (unsigned int c = 0; c < 4; ++c)
          {
            std::cout << ' ' << (distance(x) < 1e-6 ? 0. : distance(x));
            x = shooting.step(x, cycle(truth, C0, x));
          }
        std::cout << '\n';
      }
    // The rigid star's step on the outlets alone.
    std::vector<kessel::lumped::LinearOutlet> outlets;
    for (const auto &[Rp, C, Rd] : truth)
      outlets.push_back(rcr(Rp, C, Rd));
    const kessel::initial::OutletShooting rigid(outlets, 1.);
    std::vector<double>                   x = zero;
    std::cout << "rigid star, the wall left out:";
    for (unsigned int c = 0; c < 4; ++c)
      {
        std::cout << ' ' << distance(x);
        const auto end  = cycle(truth, C0, x);
        const auto next = rigid.step({x.begin(), x.begin() + m},
                                     {end.begin(), end.begin() + m});
        x               = end;
        std::copy(next.begin(), next.end(), x.begin());
      }
    std::cout << '\n';
  }
}
