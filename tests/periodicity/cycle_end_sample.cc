// A cycle's end sample a rounding error before t_0 + T, as a time
// accumulated step by step gives it (100 steps of 0.00588 s end at
// 0.5879999999999997, not 0.588): the analysis of one cycle closes it with
// that sample, as it does with the exact time, instead of with the cycle's
// first value (the periodic closure of a stored cycle). Before the fix the
// SimVascular demo aorta's run judged its first cycle at 0.948 % and its
// report, once the next cycle's samples had arrived, at 1.023 %. Printed:
// the asymptotic error and mean pressure of the cycle with accumulated and
// with exact times, and whether they agree to 1e-12.
#include <kessel/periodicity/analysis.h>

#include <cmath>
#include <iomanip>
#include <iostream>

int
main()
{
  using namespace kessel;
  const double          T = 0.588, dt = T / 100;
  lumped::RCRParameters rcr;
  rcr.proximal_resistance = 100.;
  rcr.capacitance         = 4e-4;
  rcr.distal_resistance   = 1100.;
  // One cycle of an outlet whose first sample is off (as a mapped start's
  // pressure is): a closure with it instead of the end sample shows.
  std::vector<double>        exact, accumulated;
  periodicity::OutletHistory h{"cap", periodicity::OutletModel(rcr), {}, {}};
  double                     t = 0.;
  for (unsigned int k = 0; k <= 100; ++k)
    {
      exact.push_back(k * dt);
      accumulated.push_back(t);
      t += dt;
      const double q = 4.5 + 4. * std::sin(2. * M_PI * k / 100.);
      h.flow.push_back(q);
      h.pressure.push_back(k == 0 ? 4500. : 5400. + 100. * q);
    }
  std::cout << "last accumulated time below T: "
            << (accumulated.back() < T ? "yes" : "no") << '\n';
  const auto  a  = periodicity::analyse(exact, {h}, T, 0.01, 0.);
  const auto  b  = periodicity::analyse(accumulated, {h}, T, 0.01, 0.);
  const auto &ma = a.outlets[0].cycles.at(0), &mb = b.outlets[0].cycles.at(0);
  std::cout << std::fixed << std::setprecision(6)
            << "exact times:       mean pressure " << ma.mean_pressure
            << " dyn/cm^2, asymptotic error " << ma.asymptotic_error << '\n'
            << "accumulated times: mean pressure " << mb.mean_pressure
            << " dyn/cm^2, asymptotic error " << mb.asymptotic_error << '\n'
            << "equal to 1e-12: "
            << (std::abs(ma.mean_pressure - mb.mean_pressure) <
                      1e-12 * ma.mean_pressure &&
                    std::abs(ma.asymptotic_error - mb.asymptotic_error) <
                      1e-12 ?
                  "yes" :
                  "NO")
            << '\n';
}
