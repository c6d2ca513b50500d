// The star network's time constants with a compliant centre (a deformable
// 3D wall's dV/dp, initial::star_time_constants): for one RCR the 2x2
// system C dPc/dt = (P0 - Pc)/Rp - Pc/Rd, C0 dP0/dt = -(P0 - Pc)/Rp has
// the rates of its trace and determinant, -(1/Rp + 1/Rd)/C - 1/(Rp C0) and
// 1/(Rp Rd C C0), in closed form. For three RCRs of one tau = Rd C and a
// small Rp the slowest mode is one RC, tau (sum C + C0) / sum C. Without a
// centre compliance the time constants are OutletShooting's.
#include <kessel/initial/outlet_shooting.h>
#include <kessel/lumped/linear_outlet.h>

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
}
