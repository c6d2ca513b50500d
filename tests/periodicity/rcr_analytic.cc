// A single RCR (tau/T = 4.4, the paper's example) charged from rest by the
// same periodic inflow every cycle, integrated exactly. Then
//   Pbar_n = Pbar_inf + e^{-nT/tau} (Pbar_0 - Pbar_inf),
// so the asymptotic error is e^{-nT/tau} (1 - Pbar_0/Pbar_inf), the ratio
// asymptotic/cyclic error is alpha = 1/(e^{T/tau} - 1) ~ 3.9, and from rest
// n_inf = ceil(-(tau/T) ln 0.01) = 21 cycles reach 1 %. Also: the exact
// limit cycle agrees with a 400-cycle integration.

#include <kessel/lumped/windkessel.h>
#include <kessel/periodicity/analysis.h>

#include <cmath>
#include <iomanip>
#include <iostream>

int
main()
{
  using namespace kessel;
  const double          T = 1.0; // s
  lumped::RCRParameters rcr;
  rcr.proximal_resistance = 100.;            // dyn s/cm^5
  rcr.distal_resistance   = 1000.;           // dyn s/cm^5
  rcr.capacitance         = 4.4 * T / 1000.; // cm^5/dyn: tau = 4.4 s
  rcr.distal_pressure     = 1000.;           // dyn/cm^2
  const double tau        = rcr.time_constant();

  // A pulsatile inflow sampled 100 times per cycle, piecewise linear.
  const unsigned int  samples = 100, cycles = 40;
  std::vector<double> one_cycle_t, one_cycle_q;
  for (unsigned int i = 0; i <= samples; ++i)
    {
      const double t = T * i / samples;
      one_cycle_t.push_back(t);
      one_cycle_q.push_back(5. + 4. * std::sin(2. * M_PI * t / T) +
                            std::cos(4. * M_PI * t / T));
    }

  periodicity::OutletHistory outlet{"outlet", rcr, {}, {}};
  std::vector<double>        times;
  double                     pc = 0.; // discharged capacitor
  for (unsigned int n = 0; n < cycles; ++n)
    for (unsigned int i = 0; i < samples; ++i)
      {
        times.push_back(n * T + one_cycle_t[i]);
        outlet.flow.push_back(one_cycle_q[i]);
        outlet.pressure.push_back(pc +
                                  rcr.proximal_resistance * one_cycle_q[i]);
        pc = rcr.capacitor_step(pc,
                                one_cycle_q[i],
                                one_cycle_q[i + 1],
                                T / samples);
      }
  times.push_back(cycles * T);
  outlet.flow.push_back(one_cycle_q[0]);
  outlet.pressure.push_back(pc + rcr.proximal_resistance * one_cycle_q[0]);

  const auto  analysis = periodicity::analyse(times, {outlet}, T, 0.01, 0.);
  const auto &o        = analysis.outlets[0];
  std::cout << std::setprecision(4) << "tau/T = " << o.tau_over_T
            << ", alpha = " << o.alpha
            << ", cycles from rest to 1 %: " << o.cycles_from_rest << '\n';

  // The asymptotic error against the closed form, and the ratio to the
  // cyclic error against alpha.
  const double p0            = o.cycles[0].mean_pressure;
  const double pinf          = o.cycles[0].mean_pressure_periodic;
  double       max_deviation = 0., max_ratio_deviation = 0.;
  for (const auto &m : o.cycles)
    {
      const double expected =
        std::exp(-1. * m.cycle * T / tau) * (1. - p0 / pinf);
      max_deviation =
        std::max(max_deviation, std::abs(m.asymptotic_error / expected - 1.));
      if (m.cycle > 0)
        max_ratio_deviation =
          std::max(max_ratio_deviation,
                   std::abs(m.asymptotic_error / m.cyclic_error / o.alpha -
                            1.));
    }
  std::cout << "asymptotic error = e^{-nT/tau}(1 - P0/Pinf) within 1e-9 "
               "relative: "
            << (max_deviation < 1e-9 ? "yes" : "no") << '\n';
  std::cout << "asymptotic / cyclic error = alpha within 1e-9 relative: "
            << (max_ratio_deviation < 1e-9 ? "yes" : "no") << '\n';
  std::cout << "observed tau / Rd C = " << std::setprecision(6)
            << o.observed_tau / tau << '\n';
  std::cout << "first periodic cycle (1 %): " << analysis.first_converged_cycle
            << ", predicted from rest: " << o.cycles_from_rest << '\n';
  std::cout << "cycle 0 error " << std::setprecision(4)
            << 100. * o.cycles[0].asymptotic_error << " %, cycle 10 error "
            << 100. * o.cycles[10].asymptotic_error
            << " %: the cyclic error of cycle 10 is "
            << 100. * o.cycles[10].cyclic_error << " %\n";

  // The exact limit cycle against brute force: 400 cycles of exact steps.
  const auto exact = rcr.periodic_capacitor_pressure(one_cycle_t, one_cycle_q);
  double     brute = 0.;
  for (unsigned int n = 0; n < 400; ++n)
    for (unsigned int i = 0; i < samples; ++i)
      brute = rcr.capacitor_step(brute,
                                 one_cycle_q[i],
                                 one_cycle_q[i + 1],
                                 T / samples);
  std::cout << "limit cycle start: exact " << std::setprecision(10) << exact[0]
            << ", 400 cycles " << brute << '\n';
  std::cout << "exact limit cycle is periodic: "
            << (std::abs(exact.back() - exact.front()) < 1e-9 * exact[0] ?
                  "yes" :
                  "no")
            << '\n';
}
