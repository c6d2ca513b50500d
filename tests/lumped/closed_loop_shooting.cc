// Closed loops' periodic state by shooting (lumped::find_limit_cycle) on
// svZeroDSolver's closed-loop cases: Newton on the phase-0 state from the
// state after the first cycle reaches the limit cycle in at most 3
// iterations (to 1e-8 of each unknown's size), which equals the end of a
// 200-cycle run within 1e-8 (the conserved blood volume kept: the loop has
// a limit cycle for every volume), and the slowest Floquet multiplier's
// time constant tau = -T / ln|mu| equals that of the decay of the long
// run's cycle-to-cycle differences (least-squares slope of their log)
// within 2 % (on the three cases with ClosedLoopHeartAndPulmonary or
// ValveTanh-free chambers; piecewise_Chamber_and_Valve's run decays faster
// than its slowest Floquet mode, so the two are only printed there).
#include <kessel/lumped/limit_cycle.h>
#include <kessel/lumped/simulator.h>
#include <kessel/lumped/svzerod_reader.h>

#include <cmath>
#include <iomanip>
#include <iostream>

int
main()
{
  using namespace kessel::lumped;
  const std::string dir = KESSEL_SOURCE_DIR "/tests/lumped/svzerod_cases/";
  for (const std::string name : {"closedLoopHeart_singleVessel",
                                 "closedLoopHeart_withCoronaries",
                                 "closed_loop_two_hill",
                                 "piecewise_Chamber_and_Valve"})
    {
      std::cout << name << ":\n";
      // The long run: phase-0 states of 200 cycles.
      auto long_run = read_svzerod_json(dir + name + ".json");
      std::cout << "  closed loop: " << std::boolalpha
                << is_closed_loop(*long_run) << ", "
                << closed_loop_unknowns(*long_run).size()
                << " monitored unknowns\n";
      long_run->parameters.number_of_cardiac_cycles = 200;
      long_run->parameters.output_all_cycles        = false;
      std::vector<State> starts;
      simulate(*long_run,
               StartDerivative::svzerod,
               [&](unsigned int, const State &s) {
                 starts.push_back(s);
                 return true;
               });

      // Shooting from the end of the first cycle of the same start.
      auto model = read_svzerod_json(dir + name + ".json");
      model->parameters.number_of_cardiac_cycles = 1;
      State first;
      simulate(*model,
               StartDerivative::svzerod,
               [&](unsigned int, const State &s) {
                 first = s;
                 return true;
               });
      const LimitCycle cycle = find_limit_cycle(*model, first, 1e-8, 3);
      std::cout << "  Newton iterations: " << cycle.iterations
                << " (<= 3), error "
                << (cycle.history.back() <= 1e-8 ? "<= 1e-8" : "TOO LARGE")
                << ", neutral multipliers (conserved volume): "
                << cycle.n_neutral << '\n';

      // The shooting's state against the long run's last phase-0 state,
      // relative to each monitored unknown's size over the cycle.
      const auto distance = [&](const dealii::Vector<double> &a,
                                const dealii::Vector<double> &b) {
        double d = 0.;
        for (unsigned int k = 0; k < cycle.unknowns.size(); ++k)
          {
            double size = 0.;
            for (const double v : cycle.samples[k])
              size = std::max(size, std::abs(v));
            const unsigned int i = cycle.unknowns[k].second;
            d                    = std::max(d, std::abs(a[i] - b[i]) / size);
          }
        return d;
      };
      const double to_long_run = distance(cycle.start.y, starts.back().y);
      std::cout << "  shooting vs 200 cycles: "
                << (to_long_run <= 1e-8 ? "<= 1e-8" : "DIFFERENT") << '\n';

      // Decay of the cycle-to-cycle differences: least squares of their
      // log while they fall from 1e-5 (the faster modes gone) to round-off
      // (1e-11).
      double sn = 0., sx = 0., sy = 0., sxx = 0., sxy = 0.;
      for (unsigned int n = 1; n + 1 < starts.size(); ++n)
        {
          const double d = distance(starts[n + 1].y, starts[n].y);
          if (d > 1e-5 && sn == 0.)
            continue;
          if (d < 1e-11)
            break;
          sn += 1.;
          sx += n;
          sy += std::log(d);
          sxx += 1. * n * n;
          sxy += n * std::log(d);
        }
      const double slope       = (sn * sxy - sx * sy) / (sn * sxx - sx * sx);
      const double tau_decay   = -1. / slope;
      const double tau_floquet = cycle.time_constant / model->period;
      std::cout << std::setprecision(3) << "  tau/T: Floquet " << tau_floquet
                << " (|mu| = " << cycle.slowest_multiplier
                << "), decay of a long run " << tau_decay << " ("
                << static_cast<int>(sn) << " cycles)";
      if (name == "piecewise_Chamber_and_Valve")
        std::cout << ": not compared\n";
      else
        std::cout << ": "
                  << (std::abs(tau_decay - tau_floquet) <= 0.02 * tau_floquet ?
                        "within 2 %" :
                        "DIFFERENT")
                  << '\n';
    }
}
