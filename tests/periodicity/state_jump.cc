// A history with a jump of the outlet state between cycles, as the
// surrogate-Newton outlet acceleration makes it: an RCR (tau/T = 4.4)
// charged from rest for two cycles, then its capacitor set to the exact
// periodic value. The jump is recorded as two samples at t = 2T (before and
// after). The analysis must close cycle 1 with the value before the jump and
// start cycle 2 from the value after it, so cycles 2.. are periodic to
// round-off; the means of cycles 0 and 1 equal those of the history without
// the jump. Recording only the value before the jump (the old behaviour)
// leaves cycle 2 with an error of about (dt / 2T) times the jump.

#include <kessel/lumped/windkessel.h>
#include <kessel/periodicity/analysis.h>

#include <cmath>
#include <iomanip>
#include <iostream>

namespace
{
  using namespace kessel;

  periodicity::OutletHistory
  history(const lumped::RCRParameters &rcr,
          std::vector<double>         &times,
          const int                    mode) // 0 no jump, 1 jump, 2 stale
  {
    const double       T       = 1.;
    const unsigned int samples = 20, cycles = 5;
    const auto         q = [&](const double t) {
      return 5. + 4. * std::sin(2. * M_PI * t / T) +
             std::cos(4. * M_PI * t / T);
    };
    std::vector<double> ct, cq;
    for (unsigned int i = 0; i <= samples; ++i)
      {
        ct.push_back(T * i / samples);
        cq.push_back(q(ct.back()));
      }
    const double periodic = rcr.periodic_capacitor_pressure(ct, cq)[0];

    periodicity::OutletHistory outlet{"outlet", rcr, {}, {}};
    times.clear();
    double pc = 0.;
    for (unsigned int n = 0; n < cycles; ++n)
      for (unsigned int i = 0; i < samples; ++i)
        {
          if (n == 2 && i == 0 && mode > 0)
            {
              // The state before the jump ...
              times.push_back(n * T);
              outlet.flow.push_back(cq[0]);
              outlet.pressure.push_back(pc + rcr.proximal_resistance * cq[0]);
              pc = periodic;
              if (mode == 2) // ... and nothing after it (stale)
                {
                  pc = rcr.capacitor_step(pc, cq[0], cq[1], T / samples);
                  continue;
                }
            }
          times.push_back(n * T + ct[i]);
          outlet.flow.push_back(cq[i]);
          outlet.pressure.push_back(pc + rcr.proximal_resistance * cq[i]);
          pc = rcr.capacitor_step(pc, cq[i], cq[i + 1], T / samples);
        }
    times.push_back(cycles * T);
    outlet.flow.push_back(cq[0]);
    outlet.pressure.push_back(pc + rcr.proximal_resistance * cq[0]);
    return outlet;
  }
} // namespace

int
main()
{
  lumped::RCRParameters rcr;
  rcr.proximal_resistance = 100.;   // dyn s/cm^5
  rcr.distal_resistance   = 1000.;  // dyn s/cm^5
  rcr.capacitance         = 4.4e-3; // cm^5/dyn: tau = 4.4 s
  rcr.distal_pressure     = 1000.;  // dyn/cm^2

  std::vector<double> t0, t1, t2;
  const auto          plain = history(rcr, t0, 0);
  const auto          jump  = history(rcr, t1, 1);
  const auto          stale = history(rcr, t2, 2);
  const auto          a0    = periodicity::analyse(t0, {plain}, 1., 0.01, 0.);
  const auto          a1    = periodicity::analyse(t1, {jump}, 1., 0.01, 0.);
  std::cout << "cycles: " << a0.n_cycles << " without, " << a1.n_cycles
            << " with the jump\n";
  std::cout << std::scientific << std::setprecision(3);
  for (unsigned int n = 0; n < 2; ++n)
    std::cout << "cycle " << n << ": mean pressure relative difference "
              << std::abs(a1.outlets[0].cycles[n].mean_pressure -
                          a0.outlets[0].cycles[n].mean_pressure) /
                   a0.outlets[0].cycles[n].mean_pressure
              << (std::abs(a1.outlets[0].cycles[n].mean_pressure -
                           a0.outlets[0].cycles[n].mean_pressure) <
                      1e-12 * a0.outlets[0].cycles[n].mean_pressure ?
                    " (equal)\n" :
                    " (DIFFERENT)\n");
  for (unsigned int n = 0; n < a1.n_cycles; ++n)
    {
      const double e = a1.outlets[0].cycles[n].asymptotic_error;
      std::cout << "with the jump, cycle " << n << ": asymptotic error "
                << std::fixed << std::setprecision(4) << 100. * e << " %"
                << (n >= 2 ? (e < 1e-12 ? " (periodic)" : " (NOT periodic)") :
                             "")
                << '\n'
                << std::scientific;
    }
  const auto a2 = periodicity::analyse(t2, {stale}, 1., 0.01, 0.);
  std::cout << "stale sample only, cycle 2: asymptotic error " << std::fixed
            << std::setprecision(4)
            << 100. * a2.outlets[0].cycles[2].asymptotic_error << " %\n";
  return 0;
}
