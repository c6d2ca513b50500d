// Nonlinear 0D networks at an outlet (valves, stenosis terms), which the
// linear outlet theory does not cover:
// - lumped::NetworkShooting, the network's own limit cycle under one cycle
//   of a recorded outlet flow by Newton on its phase-0 state (monodromy by
//   finite differences), against the last of 40 cycles of Kessel's 0D
//   solver running the same JSON with the flow as its FLOW table and the
//   same steps (within 1e-8 of the pressure range), for a vessel with a
//   stenosis term before an RCR, and for a linear three-element network
//   against the exact linear limit cycle (second order in the step: the
//   shooting steps by generalised-alpha, the linear theory exactly);
// - the slowest time constant from the Floquet multipliers: for the linear
//   network against the eigenvalue of the linear theory; for the stenosis
//   network against the decay of the cycle-mean error of a 0D run from
//   rest;
// - coupling::LumpedOutlet with the stenosis network, driven through the
//   outlet interface (trial steps, commit) by the same flow for 40 cycles:
//   equal to the 0D solver's run.
#include <kessel/coupling/lumped_outlet.h>
#include <kessel/lumped/linear_network.h>
#include <kessel/lumped/network_shooting.h>
#include <kessel/lumped/simulator.h>
#include <kessel/lumped/svzerod_reader.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace
{
  double
  flow(const double t)
  {
    return 5. + 4. * std::sin(2. * M_PI * t) + std::cos(6. * M_PI * t);
  }

  /// A FLOW table of @p samples intervals -> vessel (R, C, L, stenosis
  /// coefficient) -> RCR with Pd(t); 40 cycles of @p steps steps.
  std::string
  network(const unsigned int samples,
          const unsigned int cycles,
          const unsigned int steps,
          const double       stenosis,
          const bool         all_cycles)
  {
    std::ostringstream json, q, t;
    q.precision(17);
    t.precision(17);
    for (unsigned int k = 0; k <= samples; ++k)
      {
        q << (k ? "," : "") << flow(double(k) / samples);
        t << (k ? "," : "") << double(k) / samples;
      }
    json << R"({"simulation_parameters": {"number_of_cardiac_cycles": )"
         << cycles << R"(, "number_of_time_pts_per_cardiac_cycle": )"
         << steps + 1 << R"(, "steady_initial": true, "output_all_cycles": )"
         << (all_cycles ? "true" : "false") << R"(,
      "absolute_tolerance": 1e-10},
      "boundary_conditions": [
        {"bc_name": "IN", "bc_type": "FLOW", "bc_values": {"Q": [)"
         << q.str() << "], \"t\": [" << t.str() << R"(]}},
        {"bc_name": "OUT", "bc_type": "RCR", "bc_values": {"Rp": 500.0,
         "C": 4.0e-4, "Rd": 2500.0, "Pd": [1000.0, 3000.0, 1000.0],
         "t": [0.0, 0.5, 1.0]}}],
      "vessels": [{"vessel_id": 0, "vessel_name": "v",
        "zero_d_element_type": "BloodVessel",
        "zero_d_element_values": {"R_poiseuille": 100.0, "C": 1.0e-4,
          "L": 1.5, "stenosis_coefficient": )"
         << stenosis << R"(},
        "boundary_conditions": {"inlet": "IN", "outlet": "OUT"}}]})";
    return json.str();
  }

  std::string
  write(const std::string &name, const std::string &text)
  {
    std::ofstream(name) << text;
    return name;
  }

  double
  range(const std::vector<double> &v)
  {
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    return *hi - *lo;
  }

  /// The inlet pressure of the 0D solver's run, every step.
  std::vector<double>
  zero_d(const std::string &json, unsigned int &inlet_index)
  {
    auto       model = kessel::lumped::parse_svzerod_json(json, "network");
    const auto results =
      kessel::lumped::simulate(*model,
                               kessel::lumped::StartDerivative::svzerod);
    inlet_index =
      model->network.pressure_index(model->vessels[0].inlet_connection);
    std::vector<double> p;
    for (const auto &y : results.y)
      p.push_back(y[inlet_index]);
    return p;
  }
} // namespace

int
main()
{
  using namespace kessel;
  const unsigned int  samples = 100, cycles = 40;
  std::vector<double> times, q;
  for (unsigned int k = 0; k <= samples; ++k)
    {
      times.push_back(double(k) / samples);
      q.push_back(flow(times.back()));
    }

  // 1. The stenosis network against the 0D solver's 40th cycle.
  const double stenosis = 40.;
  const auto   file =
    write("stenosis.json", network(samples, 1, samples, stenosis, false));
  const lumped::NetworkShooting shooting(file, "IN");
  const auto                    cycle = shooting.periodic_cycle(times, q);
  unsigned int                  c     = 0;
  const auto p = zero_d(network(samples, cycles, samples, stenosis, false), c);
  double     e = 0.;
  for (unsigned int k = 0; k <= samples; ++k)
    e = std::max(e, std::abs(p[k] - cycle.pressure[k]));
  std::cout << std::scientific << std::setprecision(2)
            << "stenosis network (S = " << std::fixed << std::setprecision(0)
            << stenosis << std::scientific << std::setprecision(2)
            << "): shooting converged in " << cycle.iterations
            << " Newton iterations (at most 6: "
            << (cycle.iterations <= 6 ? "yes" : "no")
            << "); against the 0D solver's cycle " << cycles
            << " within 1e-8 of the range: "
            << (e < 1e-8 * range(cycle.pressure) ? "yes" : "NO") << '\n';

  // 2. The linear network (S = 0): second order towards the exact cycle.
  std::cout << "linear network (S = 0) against the exact linear cycle, "
               "largest difference relative to the range:";
  double previous = 0.;
  for (const unsigned int n : {100u, 200u, 400u})
    {
      std::vector<double> t, f;
      for (unsigned int k = 0; k <= n; ++k)
        {
          t.push_back(double(k) / n);
          f.push_back(flow(t.back()));
        }
      const auto linear_file =
        write("linear.json", network(n, 1, n, 0., false));
      const auto exact =
        lumped::read_linear_outlet_network(linear_file, "IN", 1.)
          .periodic_pressure(t, f);
      const lumped::NetworkShooting linear(linear_file, "IN");
      const auto                    shot = linear.periodic_cycle(t, f);
      double                        d    = 0.;
      for (unsigned int k = 0; k <= n; ++k)
        d = std::max(d, std::abs(shot.pressure[k] - exact[k]));
      d /= range(exact);
      std::cout << "  " << n << " steps " << d;
      if (previous > 0.)
        std::cout << " (ratio " << std::fixed << std::setprecision(1)
                  << previous / d << std::scientific << std::setprecision(2)
                  << ')';
      previous = d;
      if (n == 400)
        {
          const double tau = linear.time_constants().front();
          const double exact_tau =
            lumped::read_linear_outlet_network(linear_file, "IN", 1.)
              .time_constants()
              .front();
          std::cout << "\n  slowest Floquet time constant " << std::fixed
                    << std::setprecision(4) << tau << " s, eigenvalue "
                    << exact_tau << " s: within 1e-4: "
                    << (std::abs(tau / exact_tau - 1.) < 1e-4 ? "yes" : "NO")
                    << std::scientific << std::setprecision(2);
        }
    }
  std::cout << '\n';

  // 3. The stenosis network's slowest time constant against the decay of
  // the cycle-mean error from rest.
  {
    const auto   tau = shooting.time_constants().front();
    unsigned int c2  = 0;
    const auto run  = zero_d(network(samples, 12, samples, stenosis, true), c2);
    double     mean = 0.;
    for (unsigned int k = 0; k < samples; ++k)
      mean += 0.5 * (cycle.pressure[k] + cycle.pressure[k + 1]) / samples;
    std::vector<double> error;
    for (unsigned int n = 0; n < 12; ++n)
      {
        double m = 0.;
        for (unsigned int k = 0; k < samples; ++k)
          m +=
            0.5 * (run[n * samples + k] + run[n * samples + k + 1]) / samples;
        error.push_back(m - mean);
      }
    const double fitted = -1. / std::log(error[9] / error[8]);
    std::cout << std::fixed << std::setprecision(4)
              << "stenosis network: slowest Floquet time constant " << tau
              << " s; fitted to the decay of the cycle-mean error (cycles 9 "
                 "to 10 from rest) "
              << fitted << " s: within 1 %: "
              << (std::abs(fitted / tau - 1.) < 0.01 ? "yes" : "NO") << '\n';
  }

  // 4. The outlet interface over 40 cycles against the 0D solver.
  {
    coupling::LumpedOutlet outlet(lumped::read_svzerod_json(file), "IN");
    const double           dt = 1. / samples;
    double                 d = 0., f = q[0];
    std::vector<double>    pressures;
    for (unsigned int n = 0; n < cycles * samples; ++n)
      {
        const double t  = n * dt;
        const double f1 = flow(t + dt);
        outlet.begin_step(t, dt, f);
        const double p_trial = outlet.pressure(f1);
        outlet.commit(f1);
        f = f1;
        if (n >= (cycles - 1) * samples)
          {
            const unsigned int k = n + 1 - (cycles - 1) * samples;
            d = std::max(d, std::abs(p_trial - cycle.pressure[k]));
          }
      }
    std::cout << "coupling::LumpedOutlet, 40 cycles through the outlet "
                 "interface: cycle 40 equals the shooting's within 1e-8 of "
                 "the range: "
              << (d < 1e-8 * range(cycle.pressure) ? "yes" : "NO") << '\n';
  }
}
