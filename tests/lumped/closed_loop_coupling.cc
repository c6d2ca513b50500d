// One 0D network coupled at several faces (coupling::LumpedNetworkCoupling),
// the structure of a 3D model inside a closed loop: svZeroDSolver's
// closedLoopHeart_singleVessel_decomposed (four chambers, ValveTanh valves,
// pulmonary and systemic beds) cut open at its aorta, whose place the
// coupled model takes between two coupling blocks (svZeroDSolver's layout
// for svFSI: external_outlet drains the aortic capacitor into the coupled
// model's inlet face, external_inlet feeds its outlet face's flow into the
// systemic bed). A rigid resistance R stands for the coupled model, solved
// by Newton on the face flows with the 2 x 2 matrix dP/dQ, against the
// uncut loop with that resistance as its aorta (one monolithic 0D run):
// equal within the solvers' tolerance over 3 cycles, and the loop's blood
// volume (chamber volumes plus the aortic and systemic capacitors' volumes)
// constant within 1e-8 of the total after the first step, as a rigid
// coupled model demands. (svZeroDSolver's pulmonary BloodVesselRC, like the
// ClosedLoopHeartAndPulmonary's pulmonary bed, passes Q_in = Q_out and
// charges its capacitor beside the flow: its volume is not part of the
// conserved one.)
#include <kessel/base/text_file.h>
#include <kessel/coupling/lumped_network.h>
#include <kessel/lumped/simulator.h>
#include <kessel/lumped/svzerod_reader.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>

int
main()
{
  using namespace kessel;
  const std::string file = KESSEL_SOURCE_DIR
    "/tests/lumped/svzerod_cases/closedLoopHeart_singleVessel_decomposed.json";
  const unsigned int n_cycles = 3;
  auto json = nlohmann::json::parse(base::read_text_file(file, "0D input"));
  json["simulation_parameters"]["number_of_cardiac_cycles"] = n_cycles;
  json["simulation_parameters"]["absolute_tolerance"]       = 1e-10;
  double R                                                  = 0.;
  for (auto &v : json["vessels"])
    if (v["vessel_name"] == "branch0_seg0")
      {
        R = v["zero_d_element_values"]["R_poiseuille"];
        v["zero_d_element_values"].erase("L");
      }

  // Monolithic: the aorta a resistance.
  auto       monolithic = lumped::parse_svzerod_json(json.dump(), "monolithic");
  const auto index      = [](const lumped::Model &m, const std::string &name) {
    for (const auto &[n, i] : m.named_unknowns())
      if (n == name)
        return i;
    AssertThrow(false, dealii::ExcMessage("no unknown " + name));
    return 0u;
  };
  const unsigned int p_in  = index(*monolithic, "pressure:aortic_cap:J_cap");
  const unsigned int p_out = index(*monolithic, "pressure:J_sys1:sys_Rp");
  std::vector<std::pair<double, double>> reference;
  lumped::simulate(*monolithic,
                   lumped::StartDerivative::svzerod,
                   {},
                   [&](const double, const lumped::State &s) {
                     reference.emplace_back(s.y[p_in], s.y[p_out]);
                   });

  // Cut open: the aorta and its two junctions replaced by coupling blocks.
  const double T       = json["simulation_parameters"]["cardiac_period"];
  auto        &vessels = json["vessels"];
  for (auto it = vessels.begin(); it != vessels.end(); ++it)
    if ((*it)["vessel_name"] == "branch0_seg0")
      {
        vessels.erase(it);
        break;
      }
  auto &junctions = json["junctions"];
  for (const std::string name : {"J_cap", "J_sys1"})
    for (auto it = junctions.begin(); it != junctions.end(); ++it)
      if ((*it)["junction_name"] == name)
        {
          junctions.erase(it);
          break;
        }
  const nlohmann::json table              = {{"t", {0., T}}, {"Q", {0., 0.}}};
  json["external_solver_coupling_blocks"] = {{{"name", "external_outlet"},
                                              {"type", "FLOW"},
                                              {"location", "outlet"},
                                              {"connected_block", "aortic_cap"},
                                              {"values", table}},
                                             {{"name", "external_inlet"},
                                              {"type", "FLOW"},
                                              {"location", "inlet"},
                                              {"connected_block", "sys_Rp"},
                                              {"values", table}}};
  auto model           = lumped::parse_svzerod_json(json.dump(), "cut open");
  const unsigned int N = model->parameters.number_of_time_pts_per_cardiac_cycle;
  const double       dt = model->period / (N - 1);
  // The faces in the coupled model's order (its inlet, its outlet), flows
  // positive outward: -Q at the inlet, +Q at the outlet.
  coupling::LumpedNetworkCoupling loop(std::move(model),
                                       {"external_outlet", "external_inlet"});
  const auto                      volume = [&]() {
    const auto &m = loop.model();
    const auto &y = loop.state().y;
    double      v = 0.;
    for (const std::string name : {"Vc:RA", "Vc:RV", "Vc:LA", "Vc:LV"})
      v += y[index(m, name)];
    v += 0.556854 * y[index(m, "pressure:AV:aortic_cap")]; // aortic
    v += 0.238401833 *
         (y[index(m, "pressure:external_inlet:sys_Rp")] -
          0.134156617 * y[index(m, "flow:external_inlet:sys_Rp")]); // systemic
    return v;
  };
  // The file's start (chamber volumes, every pressure zero) is not
  // consistent: the capacitors take their pressures in the first step. The
  // loop's volume is measured from then on.
  double             volume_start = 0.;
  double             Q = 0., worst_pressure = 0., worst_volume = 0., scale = 0.;
  unsigned int       newton  = 0;
  const unsigned int n_steps = n_cycles * (N - 1);
  for (unsigned int i = 0; i < n_steps; ++i)
    {
      loop.begin_step(dt * i, dt, {-Q, Q});
      double q = Q;
      for (unsigned int it = 0; it < 30; ++it, ++newton)
        {
          const auto   p = loop.pressures({-q, q});
          const double r = p[0] - p[1] - R * q;
          if (std::abs(r) < 1e-10)
            break;
          const auto J = loop.jacobian({-q, q});
          q -= r / (-J(0, 0) + J(0, 1) + J(1, 0) - J(1, 1) - R);
        }
      loop.commit({-q, q});
      Q                    = q;
      const auto &m        = loop.model();
      const auto &y        = loop.state().y;
      const auto &[pi, po] = reference[i + 1];
      scale                = std::max(scale, std::abs(pi));
      worst_pressure       = std::max(
        {worst_pressure,
               std::abs(y[index(m, "pressure:aortic_cap:external_outlet")] - pi),
               std::abs(y[index(m, "pressure:external_inlet:sys_Rp")] - po)});
      if (i == 0)
        volume_start = volume();
      worst_volume = std::max(worst_volume,
                              std::abs(volume() - volume_start) / volume_start);
    }
  std::cout << n_steps << " steps, " << newton
            << " coupled Newton iterations\n";
  std::cout << "face pressures vs the monolithic loop: "
            << (worst_pressure <= 1e-8 * scale ? "within 1e-8 of the peak" :
                                                 "DIFFERENT")
            << '\n';
  std::cout << "loop volume: "
            << (worst_volume <= 1e-8 ? "constant within 1e-8" : "NOT KEPT")
            << '\n';
}
