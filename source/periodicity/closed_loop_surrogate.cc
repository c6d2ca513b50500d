#include <deal.II/base/exceptions.h>

#include <kessel/coupling/lumped_outlet.h>
#include <kessel/lumped/svzerod_reader.h>
#include <kessel/periodicity/closed_loop_surrogate.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace kessel::periodicity
{
  using json = nlohmann::ordered_json;

  namespace
  {
    std::string
    vessel_name(const std::string &face)
    {
      return "3D_" + face;
    }
  } // namespace



  ClosedLoopSurrogate::ClosedLoopSurrogate(
    const std::string              &network_json,
    const std::vector<std::string> &faces)
    : network(network_json)
    , faces(faces)
  {
    const json root = json::parse(network_json);
    AssertThrow(root.contains("external_solver_coupling_blocks"),
                dealii::ExcMessage(
                  "Closed loop: the 0D network has no coupling blocks."));
    unsigned int n_inlets = 0;
    for (unsigned int i = 0; i < faces.size(); ++i)
      {
        bool found = false;
        for (const auto &b : root.at("external_solver_coupling_blocks"))
          if (b.value("name", std::string()) == faces[i])
            {
              found = true;
              connected.push_back(b.value("connected_block", std::string()));
              if (b.value("location", std::string()) == "outlet")
                {
                  inlet_face = i;
                  ++n_inlets;
                }
            }
        AssertThrow(found,
                    dealii::ExcMessage("Closed loop: the 0D network has no "
                                       "coupling block '" +
                                       faces[i] + "'."));
      }
    AssertThrow(n_inlets == 1 && faces.size() > 1,
                dealii::ExcMessage(
                  "Closed loop: the periodic state of the loop needs a "
                  "coupled model with one inlet face (a coupling block at "
                  "location outlet, fed by the heart) and at least one "
                  "outlet face; the coupled faces have " +
                  std::to_string(n_inlets) + " inlets and " +
                  std::to_string(faces.size() - n_inlets) + " outlets."));
  }



  unsigned int
  ClosedLoopSurrogate::inlet() const
  {
    return inlet_face;
  }



  std::string
  ClosedLoopSurrogate::face_connection(const unsigned int i) const
  {
    return i == inlet_face ? connected[i] + ":" + faces[i] :
                             faces[i] + ":" + connected[i];
  }



  ClosedLoopSurrogate::Fit
  ClosedLoopSurrogate::fit(const std::vector<std::vector<double>> &flows,
                           const std::vector<std::vector<double>> &pressures,
                           const double                            dt) const
  {
    AssertThrow(flows.size() == faces.size() &&
                  pressures.size() == faces.size(),
                dealii::ExcMessage("One flow and pressure history per face."));
    Fit                fit;
    const unsigned int k = faces.size();
    fit.resistance.assign(k, 0.);
    fit.inductance.assign(k, 0.);
    const auto &p_in = pressures[inlet_face];
    for (unsigned int i = 0; i < k; ++i)
      {
        if (i == inlet_face)
          continue;
        const auto &q = flows[i];
        // P_in - P_i = R Q + L dQ/dt at the interior samples (central
        // differences), by the normal equations.
        double qq = 0., qd = 0., dd = 0., qp = 0., dp = 0.;
        for (std::size_t n = 1; n + 1 < q.size(); ++n)
          {
            const double dq   = (q[n + 1] - q[n - 1]) / (2. * dt);
            const double drop = p_in[n] - pressures[i][n];
            qq += q[n] * q[n];
            qd += q[n] * dq;
            dd += dq * dq;
            qp += q[n] * drop;
            dp += dq * drop;
          }
        const double det        = qq * dd - qd * qd;
        const bool   two_params = det > 1e-12 * qq * dd && det > 0.;
        double       R = 0., L = 0.;
        if (two_params)
          {
            R = (qp * dd - dp * qd) / det;
            L = (qq * dp - qd * qp) / det;
          }
        if (L < 0. || !two_params)
          {
            L = 0.;
            R = qq > 0. ? qp / qq : 0.;
          }
        if (R < 0.)
          {
            R = 0.;
            L = dd > 0. ? std::max(0., dp / dd) : 0.;
          }
        fit.resistance[i] = R;
        fit.inductance[i] = L;
      }
    return fit;
  }



  std::string
  ClosedLoopSurrogate::loop_json(const Fit         &fit,
                                 const unsigned int points) const
  {
    json root = json::parse(network);
    // The coupling blocks out; junctions of their names in.
    json kept = json::array();
    for (const auto &b : root.at("external_solver_coupling_blocks"))
      if (std::find(faces.begin(), faces.end(), b.value("name", "")) ==
          faces.end())
        kept.push_back(b);
    if (kept.empty())
      root.erase("external_solver_coupling_blocks");
    else
      root["external_solver_coupling_blocks"] = kept;
    if (!root.contains("vessels"))
      root["vessels"] = json::array();
    if (!root.contains("junctions"))
      root["junctions"] = json::array();
    int next_id = 0;
    for (const auto &v : root["vessels"])
      {
        next_id = std::max(next_id, v.value("vessel_id", 0) + 1);
        AssertThrow(v.value("vessel_name", std::string()).rfind("3D_", 0) != 0,
                    dealii::ExcMessage(
                      "Closed loop: the 0D network's vessel '" +
                      v.value("vessel_name", std::string()) +
                      "' has the prefix 3D_ that the stand-in of the coupled "
                      "model takes."));
      }
    json stand_in = json::array();
    for (unsigned int i = 0; i < faces.size(); ++i)
      if (i != inlet_face)
        {
          json values = {{"R_poiseuille", fit.resistance[i]}};
          if (fit.inductance[i] > 0.)
            values["L"] = fit.inductance[i];
          root["vessels"].push_back({{"vessel_id", next_id++},
                                     {"vessel_name", vessel_name(faces[i])},
                                     {"vessel_length", 1.},
                                     {"zero_d_element_type", "BloodVessel"},
                                     {"zero_d_element_values", values}});
          root["junctions"].push_back(
            {{"junction_name", faces[i]},
             {"junction_type", "NORMAL_JUNCTION"},
             {"inlet_blocks", json::array({vessel_name(faces[i])})},
             {"outlet_blocks", json::array({connected[i]})}});
          stand_in.push_back(vessel_name(faces[i]));
        }
    root["junctions"].push_back(
      {{"junction_name", faces[inlet_face]},
       {"junction_type", "NORMAL_JUNCTION"},
       {"inlet_blocks", json::array({connected[inlet_face]})},
       {"outlet_blocks", stand_in}});
    auto &sim                                   = root["simulation_parameters"];
    sim["number_of_time_pts_per_cardiac_cycle"] = points;
    sim["number_of_cardiac_cycles"]             = 1;
    sim["steady_initial"]                       = false;
    // The monodromy matrix by finite differences of whole cycles: each
    // step's Newton solve much tighter than the file's, so that the
    // conserved volume's direction, which the shooting keeps, is exact to
    // far below the run's tolerance.
    sim["absolute_tolerance"] = 1e-4 * sim.value("absolute_tolerance", 1e-8);
    return root.dump();
  }



  ClosedLoopSurrogate::Prediction
  ClosedLoopSurrogate::predict(
    const Fit                                              &fit,
    const unsigned int                                      points,
    const std::map<std::string, std::pair<double, double>> &guess,
    const double                                            tolerance) const
  {
    auto          model = lumped::parse_svzerod_json(loop_json(fit, points),
                                            "closed-loop stand-in");
    lumped::State state =
      coupling::coupling_start_state(*model,
                                     model->parameters.absolute_tolerance);
    // The network's unknowns by name; the stand-in vessels' from the face
    // values (inflow pressure upstream, the outlet's flow and pressure).
    std::map<std::string, std::pair<double, double>> start = guess;
    const auto value = [&](const std::string &name) {
      const auto it = guess.find(name);
      AssertThrow(it != guess.end(),
                  dealii::ExcMessage("Closed loop: the network has no "
                                     "unknown '" +
                                     name + "'."));
      return it->second;
    };
    const std::string inlet = face_connection(inlet_face);
    for (unsigned int i = 0; i < faces.size(); ++i)
      if (i != inlet_face)
        {
          const std::string v      = vessel_name(faces[i]);
          const std::string outlet = face_connection(i);
          start["flow:" + faces[inlet_face] + ":" + v] =
            value("flow:" + outlet);
          start["pressure:" + faces[inlet_face] + ":" + v] =
            value("pressure:" + inlet);
          start["flow:" + v + ":" + faces[i]]     = value("flow:" + outlet);
          start["pressure:" + v + ":" + faces[i]] = value("pressure:" + outlet);
        }
    for (const auto &[name, index] : model->named_unknowns())
      if (const auto it = start.find(name); it != start.end())
        {
          state.y[index]    = it->second.first;
          state.ydot[index] = it->second.second;
        }
    // The tighter Newton tolerance of loop_json(), but not below what
    // round-off leaves of the loop's largest values.
    double scale = 0.;
    for (const double y : state.y)
      scale = std::max(scale, std::abs(y));
    auto &absolute = model->parameters.absolute_tolerance;
    absolute       = std::max(absolute, 1e-13 * scale);
    // The distance is measured on the chambers' pressures and volumes and
    // on the flows at the coupled faces: unknowns of the network itself,
    // not of the stand-in.
    std::vector<std::pair<std::string, unsigned int>> monitored;
    for (const auto &u : lumped::closed_loop_unknowns(*model))
      if (guess.count(u.first))
        monitored.push_back(u);
    for (unsigned int i = 0; i < faces.size(); ++i)
      for (const auto &[name, index] : model->named_unknowns())
        if (name == "flow:" + face_connection(i))
          monitored.emplace_back(name, index);
    Prediction prediction;
    prediction.cycle =
      lumped::find_limit_cycle(*model, state, tolerance, 10, &monitored);
    for (const auto &[name, index] : model->named_unknowns())
      prediction.start[name] = {prediction.cycle.start.y[index],
                                prediction.cycle.start.ydot[index]};
    return prediction;
  }
} // namespace kessel::periodicity
