// 0D end to end: a bifurcation with two RCR outlets (Rd C = 1.5 s and
// 2.5 s, T = 1 s, no vessel compliance) run for 80 cycles from rest, its
// outlet history fed to the periodicity analysis. Checks that the
// asymptotic error decays at about e^{-T/tau_bar} (tau_bar = mean Rd C),
// that the tool's verdict flips in the cycle where the true error (against
// the last cycle) passes 1 %, and that the run-until-periodic monitor stops
// there.

#include <kessel/lumped/simulator.h>
#include <kessel/lumped/svzerod_reader.h>
#include <kessel/periodicity/analysis.h>
#include <kessel/periodicity/monitor.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace
{
  std::string
  model_json(const unsigned int cycles)
  {
    std::ostringstream q, t;
    for (unsigned int i = 0; i <= 50; ++i)
      {
        const double ti = i / 50.;
        q << (i ? "," : "")
          << (ti < 0.35 ? 2. + 30. * std::sin(M_PI * ti / 0.35) : 2.);
        t << (i ? "," : "") << ti;
      }
    return R"({"simulation_parameters": {"number_of_cardiac_cycles": )" +
           std::to_string(cycles) +
           R"(, "number_of_time_pts_per_cardiac_cycle": 201,
      "steady_initial": false, "output_all_cycles": true},
     "boundary_conditions": [
      {"bc_name": "IN", "bc_type": "FLOW", "bc_values": {"Q": [)" +
           q.str() + "], \"t\": [" + t.str() + R"(]}},
      {"bc_name": "RCR_a", "bc_type": "RCR",
       "bc_values": {"Rp": 800.0, "C": 1.5e-4, "Rd": 10000.0, "Pd": 0.0}},
      {"bc_name": "RCR_b", "bc_type": "RCR",
       "bc_values": {"Rp": 1000.0, "C": 2.0e-4, "Rd": 12500.0, "Pd": 0.0}}],
     "vessels": [
      {"vessel_id": 0, "vessel_name": "trunk", "zero_d_element_values":
        {"R_poiseuille": 20.0, "L": 0.5}, "boundary_conditions": {"inlet": "IN"}},
      {"vessel_id": 1, "vessel_name": "a", "zero_d_element_values":
        {"R_poiseuille": 80.0, "L": 1.0}, "boundary_conditions": {"outlet": "RCR_a"}},
      {"vessel_id": 2, "vessel_name": "b", "zero_d_element_values":
        {"R_poiseuille": 60.0, "L": 1.0}, "boundary_conditions": {"outlet": "RCR_b"}}],
     "junctions": [{"junction_name": "J", "junction_type": "NORMAL_JUNCTION",
       "inlet_vessels": [0], "outlet_vessels": [1, 2]}]})";
  }
} // namespace

int
main()
{
  using namespace kessel;
  const double tolerance = 0.01;
  auto         model     = lumped::parse_svzerod_json(model_json(80), "model");
  const auto   results =
    lumped::simulate(*model, lumped::StartDerivative::consistent);

  std::vector<periodicity::OutletHistory> outlets;
  for (const auto &b : model->boundaries)
    if (b.rcr)
      {
        periodicity::OutletHistory o{b.name, *b.rcr, {}, {}};
        for (const auto &y : results.y)
          {
            o.flow.push_back(y[model->network.flow_index(b.connection)]);
            o.pressure.push_back(
              y[model->network.pressure_index(b.connection)]);
          }
        outlets.push_back(o);
      }
  const auto analysis =
    periodicity::analyse(results.times, outlets, model->period, tolerance, 0.);
  std::cout << "cycles analysed: " << analysis.n_cycles << '\n';

  // Decay rate: observed model time constant against the mean Rd C.
  std::cout << std::setprecision(3) << "mean Rd C " << analysis.mean_tau
            << " s, observed " << analysis.observed_tau << " s, within 10 %: "
            << (std::abs(analysis.observed_tau / analysis.mean_tau - 1.) < 0.1 ?
                  "yes" :
                  "no")
            << '\n';

  // The true error: the cycle mean against that of the last cycle.
  int true_flip = -1;
  for (unsigned int n = 0; n < analysis.n_cycles && true_flip < 0; ++n)
    {
      bool all = true;
      for (const auto &o : analysis.outlets)
        {
          const double last = o.cycles.back().mean_pressure;
          all               = all &&
                std::abs(o.cycles[n].mean_pressure - last) / last <= tolerance;
        }
      if (all)
        true_flip = n;
    }
  std::cout << "first cycle within 1 %: tool " << analysis.first_converged_cycle
            << ", true error " << true_flip << '\n';
  for (const auto &o : analysis.outlets)
    {
      const auto  &m    = o.cycles[true_flip];
      const double last = o.cycles.back().mean_pressure;
      std::cout << "  " << o.name << ": asymptotic "
                << 100. * m.asymptotic_error << " %, true "
                << 100. * std::abs(m.mean_pressure - last) / last
                << " %, cyclic " << 100. * m.cyclic_error << " %\n";
    }

  // The monitor stops a fresh run in the same cycle.
  auto fresh = lumped::parse_svzerod_json(model_json(80), "model");
  std::vector<periodicity::Monitor::Outlet> monitored;
  std::vector<unsigned int>                 connections;
  for (const auto &b : fresh->boundaries)
    if (b.rcr)
      {
        monitored.push_back({b.name, *b.rcr});
        connections.push_back(b.connection);
      }
  periodicity::Monitor monitor(monitored, fresh->period, tolerance);
  const auto          &net     = fresh->network;
  const auto           stopped = lumped::simulate(
    *fresh,
    lumped::StartDerivative::consistent,
    [&](unsigned int, const lumped::State &) {
      return !monitor.cycle_completed();
    },
    [&](const double t, const lumped::State &s) {
      std::vector<double> q, p;
      for (const unsigned int c : connections)
        {
          q.push_back(s.y[net.flow_index(c)]);
          p.push_back(s.y[net.pressure_index(c)]);
        }
      monitor.add_sample(t, q, p);
    });
  std::cout << "run until periodic stopped after " << stopped.n_cycles
            << " cycles\n";
}
