#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <kessel/base/atomic_file.h>
#include <kessel/base/time_series.h>
#include <kessel/network/lpn_merge.h>
#include <kessel/network/vessel_network.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace kessel::network
{
  void
  NetworkParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Reduced models");
    prm.declare_entry("Maximum segment length",
                      "2",
                      dealii::Patterns::Double(0.),
                      "Split centreline branches into segments no longer "
                      "than this [cm].");
    prm.declare_entry("Maximum area change",
                      "0.25",
                      dealii::Patterns::Double(0.),
                      "Start a new segment when the section area has "
                      "changed by this fraction of the segment's first "
                      "area [-].");
    prm.declare_entry("Element size",
                      "0.1",
                      dealii::Patterns::Double(0.),
                      "1D finite-element size [cm].");
    prm.declare_entry("Density",
                      "1.06",
                      dealii::Patterns::Double(0.),
                      "Blood density [g/cm^3].");
    prm.declare_entry("Viscosity",
                      "0.04",
                      dealii::Patterns::Double(0.),
                      "Dynamic viscosity [g/(cm s) = poise].");
    prm.declare_entry("Olufsen k1",
                      "2e7",
                      dealii::Patterns::Double(),
                      "Wall law Eh/r0 = k1 exp(k2 r0) + k3: k1 [dyn/cm^2].");
    prm.declare_entry("Olufsen k2",
                      "-22.5267",
                      dealii::Patterns::Double(),
                      "Wall law: k2 [1/cm].");
    prm.declare_entry("Olufsen k3",
                      "8.65e5",
                      dealii::Patterns::Double(),
                      "Wall law: k3 [dyn/cm^2].");
    prm.declare_entry("Reference pressure",
                      "0",
                      dealii::Patterns::Double(),
                      "Pressure at which the section area is the "
                      "centreline's [dyn/cm^2].");
    prm.declare_entry("Inflow file",
                      "",
                      dealii::Patterns::FileName(),
                      "Inflow table 't [s]  Q [cm^3/s]' (one cardiac cycle, "
                      "both ends), relative to the parameter file.");
    prm.declare_entry("Inflow positive into model",
                      "true",
                      dealii::Patterns::Bool(),
                      "True if the table's Q > 0 enters the model "
                      "(SimVascular .flow for reduced models); false for "
                      "Q = integral of u.n with the outward normal.");
    prm.declare_entry("Time step",
                      "1e-3",
                      dealii::Patterns::Double(0.),
                      "1D time step [s].");
    prm.declare_entry("Cycles",
                      "10",
                      dealii::Patterns::Integer(1),
                      "Cardiac cycles to run [-].");
    prm.declare_entry("0D steps per cycle",
                      "500",
                      dealii::Patterns::Integer(2),
                      "Time points per cardiac cycle of the 0D model [-].");
    declare_outlet_condition_entries(
      prm,
      "Per outlet cap: 'cap: RCR Rp C Rd [Pd]; cap: RESISTANCE R [Pd]; cap: "
      "PRESSURE P; cap: CORONARY Ra1 Ra2 Rv1 Ca Cc PIM_FILE [P_v]' [dyn "
      "s/cm^5, cm^5/dyn, dyn/cm^2; PIM_FILE a `t Pim` table, s and dyn/cm^2, "
      "relative to the parameter file]. Every outlet needs one.");
    prm.leave_subsection();
  }



  void
  NetworkParameters::parse_parameters(dealii::ParameterHandler &prm,
                                      const std::string        &base_directory)
  {
    prm.enter_subsection("Reduced models");
    max_segment_length = prm.get_double("Maximum segment length");
    max_area_change    = prm.get_double("Maximum area change");
    element_size       = prm.get_double("Element size");
    density            = prm.get_double("Density");
    viscosity          = prm.get_double("Viscosity");
    k1                 = prm.get_double("Olufsen k1");
    k2                 = prm.get_double("Olufsen k2");
    k3                 = prm.get_double("Olufsen k3");
    reference_pressure = prm.get_double("Reference pressure");
    inflow_file        = prm.get("Inflow file");
    if (!inflow_file.empty())
      inflow_file = base::resolve_path(inflow_file, base_directory);
    inflow_positive_into_model = prm.get_bool("Inflow positive into model");
    time_step                  = prm.get_double("Time step");
    cycles                     = prm.get_integer("Cycles");
    zerod_steps_per_cycle      = prm.get_integer("0D steps per cycle");
    outlets =
      parse_outlet_condition_entries(prm, base_directory, "Reduced models");
    prm.leave_subsection();
  }



  double
  VesselNetwork::total_length() const
  {
    double l = 0.;
    for (const auto &s : segments)
      l += s.length;
    return l;
  }



  namespace
  {
    /// The condition given for outlet cap @p cap (throws if none).
    const OutletCondition &
    outlet_condition(const NetworkParameters &p, const std::string &cap)
    {
      const auto c = p.outlets.find(cap);
      AssertThrow(c != p.outlets.end(),
                  dealii::ExcMessage("Outlet conditions: the outlet cap '" +
                                     cap + "' has no condition."));
      return c->second;
    }
  } // namespace



  VesselNetwork
  build_vessel_network(
    const Centerline                                            &centerline,
    const std::vector<std::pair<std::string, dealii::Point<3>>> &caps,
    const NetworkParameters                                     &p)
  {
    VesselNetwork network;
    // Nearest cap to a branch end; each cap once.
    std::set<std::string> used;
    auto                  nearest_cap = [&](const dealii::Point<3> &x,
                           const double            radius,
                           const std::string      &what) {
      AssertThrow(!caps.empty(),
                  dealii::ExcMessage("No caps are given to name the inlet "
                                                      "and outlets."));
      auto best = caps.begin();
      for (auto c = caps.begin(); c != caps.end(); ++c)
        if (c->second.distance(x) < best->second.distance(x))
          best = c;
      AssertThrow(best->second.distance(x) <= 3. * radius,
                  dealii::ExcMessage("The " + what +
                                     " of the centreline has no cap within "
                                                      "three radii (nearest: '" +
                                     best->first + "', " +
                                     std::to_string(best->second.distance(x)) +
                                     " cm away)."));
      AssertThrow(used.insert(best->first).second,
                  dealii::ExcMessage("Cap '" + best->first +
                                     "' is nearest to two branch ends."));
      return best->first;
    };

    const auto add_node = [&](const dealii::Point<3> &x) {
      network.nodes.push_back(x);
      return static_cast<unsigned int>(network.nodes.size() - 1);
    };
    const unsigned int inlet_branch = centerline.inlet_branch();
    const Branch      &inlet        = centerline.branches[inlet_branch];
    network.inlet =
      nearest_cap(inlet.points.front(), inlet.radius.front(), "inlet");

    // Breadth-first over the branches; a branch starts at its parent's end
    // node (the bifurcation) and is split into segments.
    std::vector<int>          end_node(centerline.branches.size(), -1);
    std::vector<int>          last_segment(centerline.branches.size(), -1);
    std::vector<unsigned int> order{inlet_branch};
    for (std::size_t i = 0; i < order.size(); ++i)
      for (const int c : centerline.branches[order[i]].children)
        order.push_back(c);
    const double mu = p.viscosity;
    for (const unsigned int b : order)
      {
        const Branch &branch = centerline.branches[b];
        AssertThrow(branch.points.size() >= 2 && branch.length() > 0.,
                    dealii::ExcMessage("Centreline branch " +
                                       std::to_string(branch.id) +
                                       " has no length."));
        unsigned int node = branch.parent < 0 ?
                              add_node(branch.points.front()) :
                              end_node[branch.parent];
        // Segment ends: by length and by area change.
        std::vector<std::size_t> ends{0};
        for (std::size_t k = 1; k < branch.points.size(); ++k)
          {
            const std::size_t start = ends.back();
            const bool        last  = k + 1 == branch.points.size();
            const double      dl =
              branch.arc_length[k + (last ? 0 : 1)] - branch.arc_length[start];
            if (last || dl > p.max_segment_length ||
                std::abs(branch.area[k] - branch.area[start]) >
                  p.max_area_change * branch.area[start])
              ends.push_back(k);
          }
        for (std::size_t e = 1; e < ends.size(); ++e)
          {
            VesselSegment s;
            s.branch = b;
            s.name   = "branch" + std::to_string(branch.id) + "_seg" +
                     std::to_string(e - 1);
            const std::size_t i0 = ends[e - 1], i1 = ends[e];
            s.length      = branch.arc_length[i1] - branch.arc_length[i0];
            s.first_point = i0;
            s.last_point  = i1;
            s.area_in     = branch.area[i0];
            s.area_out    = branch.area[i1];
            // R, C, L integrated along the samples (trapezoidal rule).
            const auto eh = [&](const std::size_t j) {
              return p.membrane_eh_at ? p.membrane_eh_at(branch.points[j]) :
                                        p.membrane_eh;
            };
            for (std::size_t k = i0; k < i1; ++k)
              {
                const double ds =
                  branch.arc_length[k + 1] - branch.arc_length[k];
                auto f = [&](const std::size_t j, const int which) {
                  const double A = branch.area[j];
                  const double r = std::sqrt(A / M_PI);
                  // dA/dp: 3 A / (2 Eh/r0) of Olufsen's law (its 4/3),
                  // 2 A r / (E h) of the membrane.
                  const double compliance =
                    p.membrane_eh > 0. ?
                      2. * A * r / eh(j) :
                      3. * A / (2. * (p.k1 * std::exp(p.k2 * r) + p.k3));
                  return which == 0 ? 8. * mu / (M_PI * r * r * r * r) :
                         which == 1 ? compliance :
                                      p.density / A;
                };
                s.resistance += 0.5 * ds * (f(k, 0) + f(k + 1, 0));
                s.capacitance += 0.5 * ds * (f(k, 1) + f(k + 1, 1));
                s.inductance += 0.5 * ds * (f(k, 2) + f(k + 1, 2));
                if (p.membrane_eh > 0.)
                  s.membrane_eh += 0.5 * ds * (eh(k) + eh(k + 1)) / s.length;
              }
            s.inlet_node  = node;
            s.outlet_node = add_node(branch.points[i1]);
            node          = s.outlet_node;
            network.segments.push_back(s);
          }
        end_node[b]     = node;
        last_segment[b] = network.segments.size() - 1;
        if (branch.children.empty())
          network.segments.back().outlet =
            nearest_cap(branch.points.back(),
                        branch.radius.back(),
                        "end of branch " + std::to_string(branch.id));
      }

    // Junctions: every node with a segment ending and one starting there.
    std::map<unsigned int, VesselNetwork::Junction> at;
    for (unsigned int s = 0; s < network.segments.size(); ++s)
      {
        at[network.segments[s].outlet_node].inlets.push_back(s);
        at[network.segments[s].inlet_node].outlets.push_back(s);
      }
    for (auto &[node, j] : at)
      if (!j.inlets.empty() && !j.outlets.empty())
        {
          j.node = node;
          network.junctions.push_back(j);
        }

    // Conditions for exactly the outlets.
    for (const auto &s : network.segments)
      if (!s.outlet.empty() && !p.outlets.empty())
        outlet_condition(p, s.outlet);
    for (const auto &[name, c] : p.outlets)
      AssertThrow(std::any_of(network.segments.begin(),
                              network.segments.end(),
                              [&](const VesselSegment &s) {
                                return s.outlet == name;
                              }),
                  dealii::ExcMessage("Outlet conditions: '" + name +
                                     "' is not an outlet cap of the "
                                     "network (the inlet is '" +
                                     network.inlet + "')."));
    return network;
  }



  namespace
  {
    /// The inflow (t, Q into the model) of @p p.
    std::vector<std::pair<double, double>>
    inflow_table(const NetworkParameters &p)
    {
      AssertThrow(!p.inflow_file.empty(),
                  dealii::ExcMessage("Reduced models: an 'Inflow file' is "
                                     "needed."));
      const base::TimeSeries q    = base::read_time_series(p.inflow_file);
      const double           sign = p.inflow_positive_into_model ? 1. : -1.;
      std::vector<std::pair<double, double>> rows;
      if (q.is_constant())
        return {{0., sign * q.value(0.)}, {1., sign * q.value(0.)}};
      for (std::size_t i = 0; i < q.times().size(); ++i)
        rows.emplace_back(q.times()[i], sign * q.value(q.times()[i]));
      // The last sample closes the cycle at the first one's value.
      rows.back().second = rows.front().second;
      return rows;
    }
  } // namespace



  oned::Model
  VesselNetwork::oned_model(const NetworkParameters &p,
                            const std::string       &name) const
  {
    oned::Model m;
    m.name = name;
    for (unsigned int n = 0; n < nodes.size(); ++n)
      m.nodes[n] = nodes[n];
    oned::Material material;
    material.name               = "MAT1";
    material.law                = oned::Material::Law::olufsen;
    material.density            = p.density;
    material.viscosity          = p.viscosity;
    material.reference_pressure = p.reference_pressure;
    material.k1                 = p.k1;
    material.k2                 = p.k2;
    material.k3                 = p.k3;
    if (p.membrane_eh > 0.)
      {
        material.law       = oned::Material::Law::membrane;
        material.stiffness = p.membrane_eh;
      }
    m.materials["MAT1"] = material;
    // A membrane that varies: a material per segment with its E h.
    const bool per_segment = p.membrane_eh > 0. && p.membrane_eh_at;
    for (unsigned int s = 0; s < segments.size(); ++s)
      {
        const VesselSegment &v = segments[s];
        oned::Segment        seg;
        // 1D outlet segments carry their cap's name, so that 1D outlet
        // histories are labelled like the 3D caps. (The 0D vessels keep
        // branch names: svZeroDSolver's block names must differ from the
        // boundary conditions'.)
        seg.name        = v.outlet.empty() ? v.name : v.outlet;
        seg.id          = s;
        seg.length      = v.length;
        seg.n_elements  = std::max(1., std::ceil(v.length / p.element_size));
        seg.inlet_node  = v.inlet_node;
        seg.outlet_node = v.outlet_node;
        seg.area_in     = v.area_in;
        seg.area_out    = v.area_out;
        seg.material    = "MAT1";
        if (per_segment)
          {
            seg.material                        = "MAT" + std::to_string(s + 2);
            m.materials[seg.material]           = material;
            m.materials[seg.material].name      = seg.material;
            m.materials[seg.material].stiffness = v.membrane_eh;
          }
        if (!v.outlet.empty())
          {
            const OutletCondition &c = outlet_condition(p, v.outlet);
            seg.outlet_condition     = c.type;
            if (c.type == "LPN")
              {
                // Kessel's own: the network file, no table.
                seg.outlet_network       = c.lpn_file;
                seg.outlet_network_inlet = c.lpn_inlet;
                m.segments.push_back(seg);
                continue;
              }
            seg.outlet_table = "BC_" + v.outlet;
            auto &rows       = m.tables[seg.outlet_table];
            if (c.type == "CORONARY")
              {
                // svOneDSolver's order: Ra1, Ra2, Ca, Cc, Rv1, P_v, then
                // the rows (t, Pim).
                for (const unsigned int k : {0u, 1u, 3u, 4u, 2u, 5u})
                  rows.emplace_back(0., c.values[k]);
                for (std::size_t k = 0; k < c.pim_times.size(); ++k)
                  rows.emplace_back(c.pim_times[k], c.pim_values[k]);
              }
            else
              for (const double x : c.values)
                rows.emplace_back(0., x);
            // A Pd(t) table replaces the constant Pd row by its rows.
            if (!c.pd_times.empty())
              {
                rows.pop_back();
                for (std::size_t k = 0; k < c.pd_times.size(); ++k)
                  rows.emplace_back(c.pd_times[k], c.pd_values[k]);
              }
          }
        m.segments.push_back(seg);
      }
    for (unsigned int j = 0; j < junctions.size(); ++j)
      m.joints.push_back(oned::Joint{"J" + std::to_string(j),
                                     junctions[j].node,
                                     junctions[j].inlets,
                                     junctions[j].outlets});
    m.tables["INFLOW"] = inflow_table(p);
    const double period =
      m.tables["INFLOW"].back().first - m.tables["INFLOW"].front().first;
    m.options.time_step = p.time_step;
    const unsigned int steps_per_cycle =
      std::max(1., std::round(period / p.time_step));
    m.options.steps_between_saves = std::max(1u, steps_per_cycle / 50);
    m.options.max_steps           = p.cycles * steps_per_cycle;
    m.options.inlet_table         = "INFLOW";
    m.options.inlet_condition     = "FLOW";
    return m;
  }



  nlohmann::ordered_json
  VesselNetwork::zerod_model(const NetworkParameters &p) const
  {
    nlohmann::ordered_json j;
    j["description"] = {{"source", "Kessel reduced model of a centreline"},
                        {"units", "CGS"}};
    const auto             inflow = inflow_table(p);
    nlohmann::ordered_json bcs    = nlohmann::ordered_json::array();
    {
      nlohmann::ordered_json q = nlohmann::ordered_json::array(),
                             t = nlohmann::ordered_json::array();
      for (const auto &[ti, qi] : inflow)
        {
          t.push_back(ti);
          q.push_back(qi);
        }
      bcs.push_back({{"bc_name", "INFLOW"},
                     {"bc_type", "FLOW"},
                     {"bc_values", {{"Q", q}, {"t", t}}}});
    }
    nlohmann::ordered_json vessels = nlohmann::ordered_json::array();
    // LPN outlets: (vessel, cap), merged below.
    std::vector<std::pair<unsigned int, std::string>> networks;
    for (unsigned int s = 0; s < segments.size(); ++s)
      {
        const VesselSegment   &v = segments[s];
        nlohmann::ordered_json vessel;
        if (s == 0)
          vessel["boundary_conditions"]["inlet"] = "INFLOW";
        if (!v.outlet.empty())
          {
            vessel["boundary_conditions"]["outlet"] = v.outlet;
            const OutletCondition &c = outlet_condition(p, v.outlet);
            if (c.type == "LPN")
              networks.emplace_back(s, v.outlet);
            else
              {
                const auto            &x = c.values;
                nlohmann::ordered_json values;
                if (c.type == "RCR")
                  values = {{"Rp", x[0]},
                            {"C", x[1]},
                            {"Rd", x[2]},
                            {"Pd", x[3]}};
                else if (c.type == "RESISTANCE")
                  values = {{"R", x[0]}, {"Pd", x[1]}};
                else if (c.type == "CORONARY")
                  values = {{"Ra1", x[0]},
                            {"Ra2", x[1]},
                            {"Rv1", x[2]},
                            {"Ca", x[3]},
                            {"Cc", x[4]},
                            {"P_v", x[5]},
                            {"t", c.pim_times},
                            {"Pim", c.pim_values}};
                else
                  values = {{"P", x[0]}};
                if (!c.pd_times.empty()) // svZeroDSolver's Pd(t): lists with t
                  {
                    values["Pd"] = c.pd_values;
                    values["t"]  = c.pd_times;
                    if (c.type == "RESISTANCE")
                      values["R"] =
                        std::vector<double>(c.pd_times.size(), x[0]);
                  }
                bcs.push_back({{"bc_name", v.outlet},
                               {"bc_type", c.type},
                               {"bc_values", values}});
              }
          }
        vessel["vessel_id"]             = s;
        vessel["vessel_length"]         = v.length;
        vessel["vessel_name"]           = v.name;
        vessel["zero_d_element_type"]   = "BloodVessel";
        vessel["zero_d_element_values"] = {{"R_poiseuille", v.resistance},
                                           {"C", v.capacitance},
                                           {"L", v.inductance},
                                           {"stenosis_coefficient", 0.}};
        vessels.push_back(vessel);
      }
    nlohmann::ordered_json junction_list = nlohmann::ordered_json::array();
    for (unsigned int k = 0; k < junctions.size(); ++k)
      junction_list.push_back({{"inlet_vessels", junctions[k].inlets},
                               {"junction_name", "J" + std::to_string(k)},
                               {"junction_type", "NORMAL_JUNCTION"},
                               {"outlet_vessels", junctions[k].outlets}});
    j["boundary_conditions"]   = bcs;
    j["junctions"]             = junction_list;
    j["simulation_parameters"] = {{"number_of_cardiac_cycles", p.cycles},
                                  {"number_of_time_pts_per_cardiac_cycle",
                                   p.zerod_steps_per_cycle},
                                  {"output_all_cycles", false}};
    j["vessels"]               = vessels;
    for (const auto &[s, cap] : networks)
      {
        const OutletCondition &c = outlet_condition(p, cap);
        merge_outlet_network(j, s, cap, c.lpn_file, c.lpn_inlet);
      }
    return j;
  }
} // namespace kessel::network
