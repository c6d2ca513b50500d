// A rigid tube with a CORONARY outlet (svOneDSolver's table layout: Ra1,
// Ra2, Ca, Cc, Rv1, P_v, then the intramyocardial pressure):
// - driven by a steady flow, it must settle at
//   P_out = Q (Ra1 + Ra2 + Rv1) + P_v and P_in = P_out + Q 8 pi mu L / A^2;
// - driven by a pulsatile flow with a pulsatile Pim(t), from rest, for one
//   cycle: the outlet pressure of outlets.csv against the coronary circuit
//   integrated here, independently (RK4, 200 substeps per 1D step, driven
//   by the 1D outlet flow of outlets.csv linear between steps), within 1e-6
//   of the pressure range (Kessel steps the circuit exactly for a flow
//   linear over a step, coupling::LinearNetworkOutlet, as in 3D);
// - the same coronary as an LPN outlet (an svZeroDSolver network FLOW ->
//   vessel -> CORONARY): the same outlet pressures within 1e-8 of the
//   range;
// - that network with a stenosis term in its vessel (not linear, so coupled
//   through its own 0D blocks, coupling::LumpedOutlet): the outlet pressure
//   against Kessel's 0D solver running the network with the 1D outlet flow
//   as its FLOW table at the same steps, within 1e-8 of the range.

#include <deal.II/base/exceptions.h>

#include <kessel/lumped/simulator.h>
#include <kessel/lumped/svzerod_reader.h>
#include <kessel/oned/dat_file.h>
#include <kessel/oned/simulation.h>
#include <kessel/oned/svoned_reader.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

namespace
{
  /// A left-ventricle-like intramyocardial pressure (dyn/cm^2), T = 1 s.
  double
  pim(const double t)
  {
    const double s = t - std::floor(t);
    return s < 0.4 ? 6.e4 * std::pow(std::sin(M_PI * s / 0.4), 2) : 0.;
  }

  /// A 1D run's outlets.csv: time, Q_seg0, p_seg0.
  void
  read_outlets(const std::string   &file,
               std::vector<double> &t,
               std::vector<double> &q,
               std::vector<double> &p)
  {
    std::ifstream in(file);
    std::string   line;
    std::getline(in, line);
    while (std::getline(in, line))
      {
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream row(line);
        double             a, b, c;
        row >> a >> b >> c;
        t.push_back(a);
        q.push_back(b);
        p.push_back(c);
      }
  }

  /// The pulsatile part: the largest difference to the independent
  /// integration, relative to the outlet pressure range.
  void
  pulsatile()
  {
    auto         model = kessel::oned::read_svoned(std::string(KESSEL_DATA) +
                                           "/svoned/cases/tube_r.in");
    const double Ra1 = 30., Ra2 = 40., Ca = 1e-4, Cc = 2e-4, Rv1 = 30.,
                 Pv = 500.;
    // The coronary as an svZeroDSolver network FLOW "CAP" -> vessel "v"
    // (R = 0, stenosis coefficient S) -> CORONARY.
    const auto write_network = [&](const std::string &file,
                                   const double       stenosis,
                                   const bool         steady_initial) {
      std::ofstream json(file);
      json.precision(17);
      json << R"({"simulation_parameters": {"number_of_cardiac_cycles": 1,
        "number_of_time_pts_per_cardiac_cycle": 11, "steady_initial": )"
           << (steady_initial ? "true" : "false") << R"(},
        "boundary_conditions": [
          {"bc_name": "CAP", "bc_type": "FLOW",
           "bc_values": {"Q": [0.0, 0.0], "t": [0.0, 1.0]}},
          {"bc_name": "COR", "bc_type": "CORONARY", "bc_values": {"Ra1": )"
           << Ra1 << ", \"Ra2\": " << Ra2 << ", \"Rv1\": " << Rv1
           << ", \"Ca\": " << Ca << ", \"Cc\": " << Cc << ", \"P_v\": " << Pv
           << ", \"t\": [";
      for (unsigned int k = 0; k <= 100; ++k)
        json << (k ? ", " : "") << 0.01 * k;
      json << "], \"Pim\": [";
      for (unsigned int k = 0; k <= 100; ++k)
        json << (k ? ", " : "") << pim(0.01 * k);
      json << R"(]}}],
        "vessels": [{"vessel_id": 0, "vessel_name": "v",
          "zero_d_element_type": "BloodVessel",
          "zero_d_element_values": {"R_poiseuille": 0.0,
            "stenosis_coefficient": )"
           << stenosis << R"(},
          "boundary_conditions": {"inlet": "CAP", "outlet": "COR"}}]})";
    };
    model.segments[0].outlet_condition = "CORONARY";
    model.segments[0].outlet_table     = "COR";
    auto &cor                          = model.tables["COR"];
    cor = {{-6., Ra1}, {-5., Ra2}, {-4., Ca}, {-3., Cc}, {-2., Rv1}, {-1., Pv}};
    // Pim's samples every 0.01 s: linear between them, as the integration
    // below interpolates it.
    for (unsigned int k = 0; k <= 100; ++k)
      cor.emplace_back(0.01 * k, pim(0.01 * k));
    auto &inflow = model.tables[model.options.inlet_table];
    inflow.clear();
    for (unsigned int k = 0; k <= 100; ++k)
      {
        const double t = 0.01 * k;
        inflow.emplace_back(t, 100. + 60. * std::sin(2. * M_PI * t));
      }
    model.options.max_steps = 1000;
    kessel::oned::RunOptions options;
    options.output_directory = "coronary_pulsatile";
    std::ostringstream log;
    kessel::oned::run(model, options, log);

    std::vector<double> t, q, p;
    read_outlets("coronary_pulsatile/outlets.csv", t, q, p);
    std::string line;
    auto        pim_linear = [](const double time) {
      const double s = time - std::floor(time);
      const int    k = std::min(99, static_cast<int>(s / 0.01));
      const double w = (s - 0.01 * k) / 0.01;
      return (1. - w) * pim(0.01 * k) + w * pim(0.01 * (k + 1));
    };
    // Ca dPa/dt = Q - (Pa - Pb)/Ra2, Cc d(Pb - Pim)/dt = (Pa - Pb)/Ra2 -
    // (Pb - Pv)/Rv1, P = Pa + Ra1 Q; at rest at t = 0.
    auto f =
      [&](const double time, const double Q, const double Pa, const double z) {
        const double Pb = z + pim_linear(time);
        return std::make_pair((Q - (Pa - Pb) / Ra2) / Ca,
                              ((Pa - Pb) / Ra2 - (Pb - Pv) / Rv1) / Cc);
      };
    double Pa = Pv, z = Pv - pim_linear(t[0]);
    double worst = 0., low = 1e300, high = -1e300;
    for (std::size_t n = 0; n + 1 < t.size(); ++n)
      {
        const unsigned int m = 200;
        const double       h = (t[n + 1] - t[n]) / m;
        auto               Q = [&](const double s) {
          return q[n] + (q[n + 1] - q[n]) * (s - t[n]) / (t[n + 1] - t[n]);
        };
        for (unsigned int k = 0; k < m; ++k)
          {
            const double s  = t[n] + k * h;
            const auto   k1 = f(s, Q(s), Pa, z);
            const auto   k2 = f(s + h / 2,
                              Q(s + h / 2),
                              Pa + h / 2 * k1.first,
                              z + h / 2 * k1.second);
            const auto   k3 = f(s + h / 2,
                              Q(s + h / 2),
                              Pa + h / 2 * k2.first,
                              z + h / 2 * k2.second);
            const auto   k4 =
              f(s + h, Q(s + h), Pa + h * k3.first, z + h * k3.second);
            Pa += h / 6 * (k1.first + 2 * k2.first + 2 * k3.first + k4.first);
            z +=
              h / 6 * (k1.second + 2 * k2.second + 2 * k3.second + k4.second);
          }
        const double P = Pa + Ra1 * q[n + 1];
        worst          = std::max(worst, std::abs(P - p[n + 1]));
        low            = std::min(low, p[n + 1]);
        high           = std::max(high, p[n + 1]);
      }
    // The same coronary as an LPN outlet: an svZeroDSolver network FLOW ->
    // vessel (R = 0) -> CORONARY, reduced by linear_outlet_of_network to
    // other states; the same 1D run.
    write_network("coronary_network.json", 0., true);
    model.segments[0].outlet_condition     = "LPN";
    model.segments[0].outlet_table         = "";
    model.segments[0].outlet_network       = "coronary_network.json";
    model.segments[0].outlet_network_inlet = "CAP";
    options.output_directory               = "lpn_pulsatile";
    kessel::oned::run(model, options, log);
    std::ifstream lpn_in("lpn_pulsatile/outlets.csv");
    std::getline(lpn_in, line);
    double lpn_worst = 0.;
    for (std::size_t n = 0; std::getline(lpn_in, line); ++n)
      {
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream row(line);
        double             a, b, c;
        row >> a >> b >> c;
        lpn_worst = std::max(lpn_worst, std::abs(c - p.at(n)));
      }

    // The network with a stenosis term (S Q|Q|, not linear): coupled
    // through its own 0D blocks (coupling::LumpedOutlet); the 1D outlet
    // pressure against Kessel's 0D solver running the same network with
    // the 1D outlet flow as its FLOW table, at the same steps.
    write_network("stenosis_network.json", 0.05, false);
    model.segments[0].outlet_network = "stenosis_network.json";
    options.output_directory         = "lpn_nonlinear";
    kessel::oned::run(model, options, log);
    std::vector<double> tn, qn, pn;
    read_outlets("lpn_nonlinear/outlets.csv", tn, qn, pn);
    double nonlinear_worst = 0., nonlinear_range = 0.;
    {
      std::ifstream      network_file("stenosis_network.json");
      std::ostringstream text;
      text << network_file.rdbuf();
      auto json = nlohmann::json::parse(text.str());
      json["boundary_conditions"][0]["bc_values"] = {{"Q", qn}, {"t", tn}};
      json["simulation_parameters"]["number_of_time_pts_per_cardiac_cycle"] =
        tn.size();
      json["simulation_parameters"]["absolute_tolerance"] = 1e-10;
      auto       zero_d = kessel::lumped::parse_svzerod_json(json.dump(), "0D");
      const auto results =
        kessel::lumped::simulate(*zero_d,
                                 kessel::lumped::StartDerivative::svzerod);
      const unsigned int c =
        zero_d->network.pressure_index(zero_d->vessels[0].inlet_connection);
      AssertThrow(results.y.size() == pn.size(), dealii::ExcInternalError());
      const auto [lo, hi] = std::minmax_element(pn.begin(), pn.end());
      nonlinear_range     = *hi - *lo;
      for (std::size_t n = 0; n < pn.size(); ++n)
        nonlinear_worst =
          std::max(nonlinear_worst, std::abs(results.y[n][c] - pn[n]));
    }

    std::cout << "pulsatile flow and Pim(t), " << t.size() - 1
              << " steps: the outlet pressure (range "
              << std::lround(high - low)
              << " dyn/cm^2) equals the independently integrated coronary "
                 "within 1e-6 of the range: "
              << (worst < 1e-6 * (high - low) ? "yes" : "no") << '\n';
    std::cout << "the same coronary as an LPN network: the outlet pressure "
                 "equals the CORONARY run's within 1e-8 of the range: "
              << (lpn_worst < 1e-8 * (high - low) ? "yes" : "no") << '\n';
    std::cout << "the network with a stenosis term (nonlinear): the outlet "
                 "pressure equals the 0D solver's driven by the 1D flow "
                 "within 1e-8 of the range: "
              << (nonlinear_worst < 1e-8 * nonlinear_range ? "yes" : "no")
              << '\n';
    std::cerr << "nonlinear LPN: largest difference "
              << nonlinear_worst / nonlinear_range << " of the range\n";
    std::cerr << "LPN: largest difference " << lpn_worst / (high - low)
              << " of the range\n";
    std::cerr << "largest difference " << worst / (high - low)
              << " of the range\n";
  }
} // namespace



int
main()
{
  auto model = kessel::oned::read_svoned(std::string(KESSEL_DATA) +
                                         "/svoned/cases/tube_r.in");
  model.segments[0].outlet_condition = "CORONARY";
  model.segments[0].outlet_table     = "COR";
  model.tables["COR"]                = {{-6., 30.},
                                        {-5., 40.},
                                        {-4., 1e-4},
                                        {-3., 2e-4},
                                        {-2., 30.},
                                        {-1., 500.},
                                        {0., 1000.},
                                        {1., 1000.}};
  kessel::oned::RunOptions options;
  options.output_directory = "coronary";
  std::ostringstream log;
  kessel::oned::run(model, options, log);
  const double      Q      = 100.;
  const double      p_out  = Q * (30. + 40. + 30.) + 500.;
  const double      p_in   = p_out + Q * 8. * M_PI * 0.04 * 10.;
  const std::string prefix = "coronary/" + model.name + "seg0_pressure.dat";
  std::cout << "outlet pressure within 1e-8: "
            << (std::abs(kessel::oned::last_saved_value(prefix, true) / p_out -
                         1.) < 1e-8 ?
                  "yes" :
                  "no")
            << "; inlet pressure within 1e-7: "
            << (std::abs(kessel::oned::last_saved_value(prefix, false) / p_in -
                         1.) < 1e-7 ?
                  "yes" :
                  "no")
            << '\n';
  pulsatile();
}
