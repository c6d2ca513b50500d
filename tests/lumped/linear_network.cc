// Any linear svZeroDSolver network as a linear outlet
// (lumped::linear_outlet_of_network(): the network's DAE E y' + F y + c(t)
// + B Q = 0 reduced to dx/dt = M x + b Q + S s(t) at its inlet):
// - pulsatile flow -> R -> RCR (svZeroDSolver's pulsatileFlow_R_RCR):
//   time constant Rd C and the periodic inlet pressure R Q + the RCR's own
//   exact limit cycle, to round-off;
// - pulsatile flow -> R -> CORONARY (svZeroDSolver's
//   pulsatileFlow_R_coronary): the time constants and the limit cycle of
//   Kessel's coronary outlet model (periodicity::OutletModel) with Ra1 + R,
//   to round-off;
// - a three-element network (a BloodVessel with R, C and L, then an RCR
//   with Pd), written here: its limit cycle against Kessel's 0D solver
//   running the same JSON for 30 cycles of 40,000 steps (within 1e-8 of the
//   pressure range), and its slowest time constant against the decay of
//   the cycle-mean pressure error of a 0D run from rest (within 1 %);
// - a network with a stenosis term (not linear) and one with a
//   time-varying resistance (not time-invariant): refused, with the reason.
#include <kessel/lumped/linear_network.h>
#include <kessel/lumped/simulator.h>
#include <kessel/lumped/svzerod_reader.h>
#include <kessel/periodicity/outlet_model.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace
{
  using kessel::lumped::LinearOutlet;

  double
  flow(const double t)
  {
    return 5. + 3. * std::sin(2. * M_PI * t) + std::cos(6. * M_PI * t);
  }

  /// The table's samples (s, cm^3/s) of a FLOW block of @p model.
  void
  inflow_samples(const kessel::lumped::Model &model,
                 const std::string           &name,
                 std::vector<double>         &t,
                 std::vector<double>         &q)
  {
    const auto *block = dynamic_cast<const kessel::lumped::FlowBC *>(
      model.network.find_block(name));
    t = block->flow.times();
    q = block->flow.values();
  }

  double
  largest_relative(const std::vector<double> &a, const std::vector<double> &b)
  {
    double e = 0., scale = 0.;
    for (std::size_t k = 0; k < a.size(); ++k)
      {
        e     = std::max(e, std::abs(a[k] - b[k]));
        scale = std::max(scale, std::abs(b[k]));
      }
    return e / scale;
  }

  std::string
  three_element(const unsigned int cycles,
                const unsigned int steps,
                const bool         all_cycles)
  {
    std::ostringstream json, q, t, pd;
    q.precision(17);
    for (unsigned int k = 0; k <= 100; ++k)
      {
        q << (k ? "," : "") << flow(k / 100.);
        t << (k ? "," : "") << k / 100.;
      }
    json << R"({"simulation_parameters": {"number_of_cardiac_cycles": )"
         << cycles << R"(, "number_of_time_pts_per_cardiac_cycle": )"
         << steps + 1 << R"(, "steady_initial": false, "output_all_cycles": )"
         << (all_cycles ? "true" : "false") << R"(,
      "absolute_tolerance": 1e-7},
      "boundary_conditions": [
        {"bc_name": "IN", "bc_type": "FLOW", "bc_values": {"Q": [)"
         << q.str() << "], \"t\": [" << t.str() << R"(]}},
        {"bc_name": "OUT", "bc_type": "RCR", "bc_values": {"Rp": 500.0,
         "C": 4.0e-4, "Rd": 2500.0, "Pd": [1000.0, 3000.0, 1000.0],
         "t": [0.0, 0.5, 1.0]}}],
      "vessels": [{"vessel_id": 0, "vessel_name": "v",
        "zero_d_element_type": "BloodVessel",
        "zero_d_element_values": {"R_poiseuille": 100.0, "C": 1.0e-4,
          "L": 1.5},
        "boundary_conditions": {"inlet": "IN", "outlet": "OUT"}}]})";
    return json.str();
  }
} // namespace

int
main()
{
  using namespace kessel;
  std::cout << std::scientific << std::setprecision(2);
  const std::string cases = std::string(KESSEL_DATA) + "/svzerod/cases/";

  // 1. R -> RCR.
  {
    const auto l =
      lumped::read_linear_outlet_network(cases + "pulsatileFlow_R_RCR.json",
                                         "",
                                         1.);
    std::shared_ptr<lumped::Model> model =
      lumped::read_svzerod_json(cases + "pulsatileFlow_R_RCR.json");
    std::vector<double> t, q;
    inflow_samples(*model, "INFLOW", t, q);
    lumped::RCRParameters rcr;
    rcr.proximal_resistance = 1000. + 100.; // the vessel's R in series
    rcr.capacitance         = 1.e-4;
    rcr.distal_resistance   = 1000.;
    const auto   exact = periodicity::OutletModel(rcr).periodic_pressure(t, q);
    const auto   general = l.periodic_pressure(t, q);
    const double tau     = l.time_constants().at(0);
    std::cout << "R -> RCR: " << l.n_states() << " state; tau = Rd C to 1e-12: "
              << (std::abs(tau / 0.1 - 1.) < 1e-12 ? "yes" : "NO")
              << "; limit cycle = R Q + the RCR's exact one to 1e-12: "
              << (largest_relative(general, exact) < 1e-12 ? "yes" : "NO")
              << '\n';
  }

  // 2. R -> CORONARY.
  {
    const std::string file = cases + "pulsatileFlow_R_coronary.json";
    const auto l = lumped::read_linear_outlet_network(file, "INFLOW", 1.);
    std::shared_ptr<lumped::Model> model = lumped::read_svzerod_json(file);
    std::vector<double>            t, q;
    inflow_samples(*model, "INFLOW", t, q);
    const auto *block = dynamic_cast<const lumped::CoronaryBC *>(
      model->network.find_block("OUT"));
    auto p = block->parameters;
    p.Ra += 100.;
    const auto   coronary = periodicity::OutletModel::make_coronary(p);
    const auto   tau      = l.time_constants();
    const auto   tau_c    = coronary.time_constants();
    const double e_tau    = std::max(std::abs(tau[0] / tau_c[0] - 1.),
                                  std::abs(tau[1] / tau_c[1] - 1.));
    std::cout << "R -> CORONARY: " << l.n_states() << " states ("
              << l.state_names[0] << ", " << l.state_names[1]
              << "); time constants " << std::setprecision(6) << tau[0] << ' '
              << tau[1] << std::setprecision(2)
              << " s equal the coronary model's to 1e-10: "
              << (e_tau < 1e-10 ? "yes" : "NO")
              << "; limit cycle equal to 1e-10: "
              << (largest_relative(l.periodic_pressure(t, q),
                                   coronary.periodic_pressure(t, q)) < 1e-10 ?
                    "yes" :
                    "NO")
              << '\n';
  }

  // 3. Three elements: vessel (R, C, L) -> RCR with Pd(t).
  {
    std::shared_ptr<lumped::Model> network =
      lumped::parse_svzerod_json(three_element(1, 100, false), "three");
    const auto l =
      lumped::linear_outlet_of_network(network, "IN", 1., "three-element");
    std::vector<double> t, q;
    inflow_samples(*network, "IN", t, q);
    const auto periodic = l.periodic_pressure(t, q);
    double     low = 1e300, high = -1e300;
    for (const double v : periodic)
      low = std::min(low, v), high = std::max(high, v);
    const auto tau = l.time_constants();

    // 30 cycles of 40,000 steps: the last one.
    const unsigned int steps = 40000;
    auto               model =
      lumped::parse_svzerod_json(three_element(30, steps, false), "three");
    auto results =
      lumped::simulate(*model, lumped::StartDerivative::consistent);
    const unsigned int c =
      model->network.pressure_index(model->vessels[0].inlet_connection);
    double e = 0.;
    for (unsigned int k = 0; k <= 100; ++k)
      e = std::max(e, std::abs(results.y[k * steps / 100][c] - periodic[k]));
    std::cout << "three elements (vessel R C L, RCR with Pd(t)): "
              << l.n_states() << " states, time constants";
    for (const double s : tau)
      std::cout << ' ' << std::setprecision(4) << s;
    std::cout << " s; limit cycle (range " << std::fixed << std::setprecision(0)
              << high - low
              << " dyn/cm^2) vs 30 cycles of the 0D solver at 40,000 steps "
                 "per cycle within 1e-8 of the range: "
              << (e < 1e-8 * (high - low) ? "yes" : "NO") << '\n'
              << std::scientific << std::setprecision(1) << "  (difference "
              << e / (high - low) << " of the range)\n";

    // The decay from rest: cycle means of the inlet pressure against the
    // periodic mean, 12 cycles of 4,000 steps.
    const unsigned int n = 4000, cycles = 12;
    model = lumped::parse_svzerod_json(three_element(cycles, n, true), "three");
    results     = lumped::simulate(*model, lumped::StartDerivative::consistent);
    double mean = 0.;
    for (unsigned int k = 0; k < 100; ++k)
      mean += 0.5 * (periodic[k] + periodic[k + 1]) / 100.;
    std::vector<double> error;
    for (unsigned int cycle = 0; cycle < cycles; ++cycle)
      {
        double m = 0.;
        for (unsigned int k = 0; k < n; ++k)
          m += 0.5 *
               (results.y[cycle * n + k][c] + results.y[cycle * n + k + 1][c]) /
               n;
        error.push_back(m - mean);
      }
    const double fitted = -1. / std::log(error[7] / error[6]);
    std::cout << std::setprecision(4) << "slowest time constant " << tau[0]
              << " s; fitted to the decay of the cycle-mean error (cycles 7 "
                 "to 8 of a run from rest) "
              << fitted << " s: within 1 %: "
              << (std::abs(fitted / tau[0] - 1.) < 0.01 ? "yes" : "NO") << '\n';
  }

  // 4. Not linear, or not time-invariant: refused, with the reason.
  const std::string varying = R"({"simulation_parameters": {
      "number_of_cardiac_cycles": 1, "number_of_time_pts_per_cardiac_cycle": 11},
    "boundary_conditions": [
      {"bc_name": "INFLOW", "bc_type": "FLOW", "bc_values": {"Q": [1.0, 1.0],
        "t": [0.0, 1.0]}},
      {"bc_name": "OUT", "bc_type": "RESISTANCE", "bc_values": {
        "R": [100.0, 300.0, 100.0], "Pd": [0.0, 0.0, 0.0],
        "t": [0.0, 0.5, 1.0]}}],
    "vessels": [{"vessel_id": 0, "vessel_name": "v",
      "zero_d_element_type": "BloodVessel",
      "zero_d_element_values": {"R_poiseuille": 10.0, "C": 1.0e-4},
      "boundary_conditions": {"inlet": "INFLOW", "outlet": "OUT"}}]})";
  for (const std::string name :
       {"pulsatileFlow_CStenosis_steadyPressure.json", "varying"})
    try
      {
        std::shared_ptr<lumped::Model> model =
          name == "varying" ? lumped::parse_svzerod_json(varying, name) :
                              lumped::read_svzerod_json(cases + name);
        lumped::linear_outlet_of_network(model,
                                         "INFLOW",
                                         name == "varying" ? 1. : 0.,
                                         name);
        std::cout << name << ": accepted (WRONG)\n";
      }
    catch (const std::exception &e)
      {
        const std::string what = e.what();
        std::cout << name << ": refused, "
                  << (what.find("is not linear") != std::string::npos ?
                        "not linear" :
                      what.find("vary in time") != std::string::npos ?
                        "not time-invariant" :
                        "for another reason: " + what)
                  << '\n';
      }
}
