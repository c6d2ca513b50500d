// The parts of svZeroDSolver inputs that join blocks and make closed
// loops: junctions, valves, chambers, the ClosedLoopHeartAndPulmonary block and
// the boundary conditions that return flow to it, and external coupling blocks.
#include <kessel/lumped/activation.h>
#include <kessel/lumped/boundary_conditions.h>
#include <kessel/lumped/chambers.h>
#include <kessel/lumped/closed_loop.h>
#include <kessel/lumped/coronary.h>
#include <kessel/lumped/junctions.h>
#include <kessel/lumped/svzerod_reader_internal.h>
#include <kessel/lumped/valve.h>

#include <algorithm>
#include <cmath>

namespace kessel::lumped::internal
{
  double
  Reader::current_period() const
  {
    if (period)
      return period->first;
    if (heart_period > 0.)
      return heart_period;
    if (model.parameters.cardiac_period > 0.)
      return model.parameters.cardiac_period;
    return 1.;
  }



  bool
  Reader::read_special_boundary(const std::string     &type,
                                const std::string     &name,
                                const json            &values,
                                const std::string     &where,
                                std::set<std::string> &keys)
  {
    auto flag = [&](const std::string &key) {
      if (!values.contains(key))
        return false;
      if (!values.at(key).is_boolean())
        fail(where + ": '" + key + "' must be true or false.");
      return values.at(key).get<bool>();
    };
    if (type == "ClosedLoopRCR")
      {
        const double Rp = number(values, "Rp", where);
        const double C  = number(values, "C", where);
        const double Rd = number(values, "Rd", where);
        if (Rp < 0. || C <= 0. || Rd <= 0.)
          fail(where + ": Rp >= 0, Rd > 0 (dyn s/cm^5) and C > 0 (cm^5/dyn) "
                       "are required.");
        add(std::make_unique<ClosedLoopRCR>(name, Rp, C, Rd));
        if (flag("closed_loop_outlet"))
          closed_loop_bcs.push_back(name);
        keys = {"Rp", "C", "Rd", "closed_loop_outlet"};
        return true;
      }
    if (type == "ClosedLoopCoronaryLeft" || type == "ClosedLoopCoronaryRight")
      {
        if (!heart_parameters)
          fail(where + ": a " + type +
               " needs the ClosedLoopHeartAndPulmonary block (its "
               "ventricular pressure drives the intramyocardial pressure).");
        ClosedLoopCoronary::Parameters p;
        p.Ra  = number(values, "Ra", where);
        p.Ram = number(values, "Ram", where);
        p.Rv  = number(values, "Rv", where);
        p.Ca  = number(values, "Ca", where);
        p.Cim = number(values, "Cim", where);
        if (p.Ra < 0. || p.Ram < 0. || p.Rv < 0. || p.Ca < 0. || p.Cim < 0.)
          fail(where + ": Ra, Ram, Rv (dyn s/cm^5), Ca and Cim (cm^5/dyn) "
                       "must not be negative.");
        const bool  left  = type == "ClosedLoopCoronaryLeft";
        const auto &names = ClosedLoopHeartPulmonary::parameter_names;
        const auto  im =
          std::find(names.begin(), names.end(), left ? "iml" : "imr");
        const double scale = (*heart_parameters)[im - names.begin()];
        add(std::make_unique<ClosedLoopCoronary>(name, left, p, "CLH", scale));
        closed_loop_bcs.push_back(name);
        keys = {"Ra", "Ram", "Rv", "Ca", "Cim"};
        return true;
      }
    if (type == "CORONARY_VAR_RES")
      {
        CoronaryBC::Parameters                     p;
        CoronaryBC::Parameters::VariableResistance v;
        p.Ra           = number(values, "Ra1", where);
        p.Rv           = number(values, "Rv1", where);
        p.Ca           = number(values, "Ca", where);
        p.Cim          = number(values, "Cc", where);
        p.Pv           = number(values, "P_v", where, 0.);
        p.Pim          = table(values, "Pim", where);
        v.minimum      = number(values, "Ra2_min", where);
        v.maximum      = number(values, "Ra2_max", where);
        v.T_vc         = number(values, "T_vc", where);
        v.T_vr         = number(values, "T_vr", where);
        p.Ram          = v.minimum;
        p.variable_Ram = v;
        if (p.Ra < 0. || p.Rv <= 0. || p.Ca <= 0. || p.Cim <= 0. ||
            v.minimum < 0. || v.maximum < 0. || v.T_vc <= 0. || v.T_vr <= 0.)
          fail(where + ": Ra1, Ra2_min, Ra2_max >= 0, Rv1 > 0 (dyn s/cm^5), "
                       "Ca, Cc > 0 (cm^5/dyn) and T_vc, T_vr > 0 (s) are "
                       "required.");
        if (flag("closed_loop_outlet"))
          fail(where + ": closed-loop coronaries are not supported.");
        add(std::make_unique<CoronaryBC>(name, p));
        keys = {"Ra1",
                "Rv1",
                "Ca",
                "Cc",
                "t",
                "Pim",
                "P_v",
                "Ra2_min",
                "Ra2_max",
                "T_vc",
                "T_vr",
                "closed_loop_outlet"};
        return true;
      }
    return false;
  }



  void
  Reader::read_heart_parameters(const json &blocks)
  {
    if (!blocks.is_array())
      fail("'closed_loop_blocks' must be a list.");
    for (const auto &b : blocks)
      {
        const std::string type  = b.value("closed_loop_type", std::string());
        const std::string where = "closed-loop block '" + type + "'";
        if (type != "ClosedLoopHeartAndPulmonary")
          fail(where + ": unknown closed_loop_type (Kessel knows "
                       "ClosedLoopHeartAndPulmonary).");
        if (heart_parameters)
          fail("only one ClosedLoopHeartAndPulmonary can be included.");
        heart_period = number(b, "cardiac_cycle_period", where);
        if (heart_period <= 0.)
          fail(where + ": cardiac_cycle_period must be positive (s).");
        if (!b.contains("parameters") || !b.at("parameters").is_object())
          fail(where + " needs 'parameters'.");
        const json            &values = b.at("parameters");
        std::array<double, 27> p;
        const auto &names = ClosedLoopHeartPulmonary::parameter_names;
        for (unsigned int i = 0; i < names.size(); ++i)
          p[i] = number(values, names[i], where);
        check_keys(values,
                   where,
                   std::set<std::string>(names.begin(), names.end()),
                   {});
        for (const std::string key : {"Rpd", "Cp", "Cpa"})
          if (p[std::find(names.begin(), names.end(), key) - names.begin()] <=
              0.)
            fail(where + ": '" + key + "' must be positive.");
        heart_parameters = p;
        check_keys(b,
                   where,
                   {"closed_loop_type",
                    "cardiac_cycle_period",
                    "parameters",
                    "outlet_blocks"},
                   {});
      }
  }



  void
  Reader::read_closed_loop_blocks(const json &blocks)
  {
    if (!heart_parameters)
      return;
    if (period && std::abs(period->first - heart_period) > 1e-10 * heart_period)
      fail("the ClosedLoopHeartAndPulmonary's cardiac_cycle_period = " +
           std::to_string(heart_period) + " s disagrees with " +
           period->second + ", whose table spans " +
           std::to_string(period->first) + " s.");
    // svZeroDSolver's layout: the heart is "CLH" between two junctions;
    // every closed-loop boundary condition returns into the inlet one.
    add(std::make_unique<ClosedLoopHeartPulmonary>("CLH",
                                                   *heart_parameters,
                                                   heart_period));
    add(std::make_unique<Junction>("J_heart_inlet"));
    connect("J_heart_inlet", "CLH");
    for (const std::string &bc : closed_loop_bcs)
      connect(bc, "J_heart_inlet");
    add(std::make_unique<Junction>("J_heart_outlet"));
    connect("CLH", "J_heart_outlet");
    const json &b = blocks.at(0);
    if (!b.contains("outlet_blocks") || !b.at("outlet_blocks").is_array())
      fail("the ClosedLoopHeartAndPulmonary needs 'outlet_blocks' (the "
           "vessels the aorta feeds).");
    for (const auto &outlet : b.at("outlet_blocks"))
      {
        if (!outlet.is_string())
          fail("'outlet_blocks' of the ClosedLoopHeartAndPulmonary must "
               "name blocks.");
        connect("J_heart_outlet", outlet.get<std::string>());
      }
  }



  void
  Reader::read_coupling_blocks(const json &blocks)
  {
    if (!blocks.is_array())
      fail("'external_solver_coupling_blocks' must be a list.");
    for (const auto &b : blocks)
      {
        const std::string name      = b.value("name", std::string());
        const std::string where     = "external coupling block '" + name + "'";
        const std::string type      = b.value("type", std::string());
        const std::string location  = b.value("location", std::string());
        const std::string connected = b.value("connected_block", std::string());
        if (!b.contains("values") || !b.at("values").is_object())
          fail(where + " needs 'values'.");
        if (b.contains("periodic") && b.at("periodic") == false)
          fail(where + ": non-periodic tables (periodic: false) are for "
                       "external solvers that drive the block; Kessel's 0D "
                       "solver needs periodic ones.");
        const json &values = b.at("values");
        if (type == "FLOW")
          add(std::make_unique<FlowBC>(name, table(values, "Q", where)));
        else if (type == "PRESSURE")
          add(std::make_unique<PressureBC>(name, table(values, "P", where)));
        else
          fail(where + ": type '" + type +
               "' (Kessel takes FLOW and PRESSURE coupling blocks).");
        check_keys(values, where, {"t", "Q", "P"}, {});
        check_keys(
          b,
          where,
          {"name", "type", "location", "connected_block", "values", "periodic"},
          {});
        model.boundaries.push_back({name, type, 0, false, {}});

        // What the block may join, as in svZeroDSolver.
        std::string connected_type;
        if (connected == "ClosedLoopHeartAndPulmonary")
          connected_type = connected;
        else if (bc_types.count(connected) != 0)
          connected_type = bc_types.at(connected);
        else if (pending_index.count(connected) != 0 &&
                 pending_index.at(connected) < n_vessels)
          connected_type = "BloodVessel";
        else
          fail(where + ": connected_block '" + connected +
               "' is neither a boundary condition, a vessel nor "
               "ClosedLoopHeartAndPulmonary.");
        const std::set<std::string> inlet_types  = {"RESISTANCE",
                                                    "RCR",
                                                    "ClosedLoopRCR",
                                                    "CORONARY",
                                                    "ClosedLoopCoronaryLeft",
                                                    "ClosedLoopCoronaryRight",
                                                    "BloodVessel"};
        const std::set<std::string> outlet_types = {
          "ClosedLoopRCR", "ClosedLoopHeartAndPulmonary", "BloodVessel"};
        if (location == "inlet")
          {
            if (inlet_types.count(connected_type) == 0)
              fail(where + ": an inlet coupling block cannot feed a " +
                   connected_type + ".");
            connect(name, connected);
          }
        else if (location == "outlet")
          {
            if (outlet_types.count(connected_type) == 0)
              fail(where + ": an outlet coupling block cannot drain a " +
                   connected_type + ".");
            // The heart's outlet is joined by its outlet_blocks.
            if (connected_type != "ClosedLoopHeartAndPulmonary")
              connect(connected, name);
          }
        else
          fail(where + ": location must be 'inlet' or 'outlet'.");
      }
  }
  void
  Reader::read_junctions(const json &junctions)
  {
    if (!junctions.is_array())
      fail("'junctions' must be a list.");
    for (const auto &j : junctions)
      {
        const std::string name = j.value("junction_name", std::string());
        if (name.empty())
          fail("a junction without a 'junction_name'.");
        const std::string where = "junction '" + name + "'";
        const std::string type =
          j.value("junction_type", std::string("NORMAL_JUNCTION"));
        const json values =
          j.contains("junction_values") ? j.at("junction_values") : json{};
        auto list = [&](const std::string &key) {
          if (!values.contains(key) || !values.at(key).is_array())
            fail(where + " needs the list '" + key + "' in junction_values.");
          return values.at(key).get<std::vector<double>>();
        };
        if (type == "NORMAL_JUNCTION" || type == "internal_junction")
          add(std::make_unique<Junction>(name));
        else if (type == "resistive_junction")
          {
            std::vector<double> R;
            if (values.contains("R") && values.at("R").is_number())
              R = {values.at("R").get<double>()};
            else
              R = list("R");
            add(std::make_unique<ResistiveJunction>(name, R));
          }
        else if (type == "BloodVesselJunction")
          add(std::make_unique<BloodVesselJunction>(name,
                                                    list("R_poiseuille"),
                                                    list("L"),
                                                    list(
                                                      "stenosis_coefficient")));
        else
          fail(where + ": unknown junction_type '" + type +
               "' (Kessel knows NORMAL_JUNCTION, resistive_junction, "
               "BloodVesselJunction).");

        auto blocks = [&](const std::string &by_id,
                          const std::string &by_name) {
          std::vector<std::string> names;
          if (j.contains(by_id))
            for (const auto &id : j.at(by_id))
              {
                if (!id.is_number_integer() ||
                    vessel_by_id.count(id.get<long>()) == 0)
                  fail(where + ": '" + by_id + "' names vessel_id " +
                       id.dump() + ", which no vessel has.");
                names.push_back(vessel_by_id.at(id.get<long>()));
              }
          else if (j.contains(by_name))
            names = j.at(by_name).get<std::vector<std::string>>();
          else
            fail(where + " needs '" + by_id + "' (or '" + by_name + "').");
          return names;
        };
        for (const auto &v : blocks("inlet_vessels", "inlet_blocks"))
          connect(v, name);
        for (const auto &v : blocks("outlet_vessels", "outlet_blocks"))
          connect(name, v);
        check_keys(j,
                   where,
                   {"junction_name",
                    "junction_type",
                    "junction_values",
                    "inlet_vessels",
                    "outlet_vessels",
                    "inlet_blocks",
                    "outlet_blocks"},
                   {});
      }
  }



  void
  Reader::read_valves(const json &valves)
  {
    if (!valves.is_array())
      fail("'valves' must be a list.");
    for (const auto &v : valves)
      {
        const std::string name  = v.value("name", std::string());
        const std::string where = "valve '" + name + "'";
        const std::string type  = v.value("type", std::string());
        if (!v.contains("params"))
          fail(where + " needs 'params'.");
        const json &p = v.at("params");
        if (type == "ValveTanh")
          {
            add(std::make_unique<ValveTanh>(name,
                                            number(p, "Rmin", where),
                                            number(p, "Rmax", where),
                                            number(p, "Steepness", where)));
            check_keys(p,
                       where,
                       {"Rmin",
                        "Rmax",
                        "Steepness",
                        "upstream_block",
                        "downstream_block"},
                       {});
          }
        else if (type == "PiecewiseValve")
          {
            add(std::make_unique<PiecewiseValve>(name,
                                                 number(p, "Rmin", where),
                                                 number(p, "Rmax", where)));
            check_keys(p,
                       where,
                       {"Rmin", "Rmax", "upstream_block", "downstream_block"},
                       {});
          }
        else
          fail(where + ": unknown valve type '" + type +
               "' (Kessel knows ValveTanh and PiecewiseValve).");
        connect(p.value("upstream_block", std::string()), name);
        connect(name, p.value("downstream_block", std::string()));
      }
  }



  void
  Reader::read_chambers(const json &chambers)
  {
    if (!chambers.is_array())
      fail("'chambers' must be a list.");
    for (const auto &c : chambers)
      {
        const std::string name  = c.value("name", std::string());
        const std::string where = "chamber '" + name + "'";
        const std::string type  = c.value("type", std::string());
        if (!c.contains("values") || !c.at("values").is_object())
          fail(where + " needs 'values'.");
        const json &values = c.at("values");
        if (!c.contains("activation_function") ||
            !c.at("activation_function").is_object())
          fail(where + " needs an 'activation_function' ({\"type\": "
                       "\"half_cosine\", \"t_active\": 0.2, \"t_twitch\": "
                       "0.3}, or piecewise_cosine, two_hill, "
                       "wrapping_cosine, fourier with their parameters).");
        const json                   &af = c.at("activation_function");
        std::map<std::string, double> activation_parameters;
        for (const auto &item : af.items())
          if (item.key() != "type" && item.key().rfind('_', 0) != 0)
            activation_parameters[item.key()] =
              number(af, item.key(), where + " activation_function");
        const Activation activation(af.value("type", std::string()),
                                    activation_parameters,
                                    current_period(),
                                    where);
        if (type == "ChamberElastanceInductor" ||
            type == "ChamberElastanceInductorExponential")
          {
            ChamberElastanceInductor::Parameters p;
            p.exponential = type == "ChamberElastanceInductorExponential";
            p.inductance  = number(values, "Impedance", where);
            p.Emax        = number(values, "Emax", where);
            if (p.exponential)
              {
                p.Kxp  = number(values, "Kxp", where);
                p.Kxv  = number(values, "Kxv", where);
                p.Vaso = number(values, "Vaso", where);
                check_keys(values,
                           where,
                           {"Impedance", "Emax", "Kxp", "Kxv", "Vaso"},
                           {});
              }
            else
              {
                p.Emin = number(values, "Emin", where);
                p.Vrd  = number(values, "Vrd", where);
                p.Vrs  = number(values, "Vrs", where);
                check_keys(values,
                           where,
                           {"Impedance", "Emax", "Emin", "Vrd", "Vrs"},
                           {});
              }
            add(
              std::make_unique<ChamberElastanceInductor>(name, p, activation));
          }
        else if (type == "LinearElastanceChamber")
          {
            add(std::make_unique<LinearElastanceChamber>(
              name,
              number(values, "Emax", where),
              number(values, "Epass", where),
              number(values, "Vrest", where),
              activation));
            check_keys(values, where, {"Emax", "Epass", "Vrest"}, {});
          }
        else
          fail(where + ": unknown chamber type '" + type +
               "' (Kessel knows ChamberElastanceInductor, "
               "ChamberElastanceInductorExponential, LinearElastanceChamber; "
               "ChamberSphere is a vessel type).");
        check_keys(c,
                   where,
                   {"name", "type", "values", "activation_function"},
                   {});
      }
  }



  std::unique_ptr<Block>
  Reader::read_chamber_sphere(const std::string &name,
                              const json        &values,
                              const std::string &where)
  {
    ChamberSphere::Parameters                            p;
    const std::vector<std::pair<const char *, double *>> fields = {
      {"rho", &p.rho},
      {"thick0", &p.thick0},
      {"radius0", &p.radius0},
      {"W1", &p.W1},
      {"W2", &p.W2},
      {"eta", &p.eta},
      {"sigma_max", &p.sigma_max},
      {"alpha_max", &p.alpha_max},
      {"alpha_min", &p.alpha_min},
      {"tsys", &p.tsys},
      {"tdias", &p.tdias},
      {"steepness", &p.steepness}};
    std::set<std::string> keys;
    for (const auto &[key, target] : fields)
      {
        *target = number(values, key, where);
        keys.insert(key);
      }
    check_keys(values, where, keys, {});
    if (p.radius0 <= 0. || p.thick0 <= 0. || p.steepness <= 0.)
      fail(where + ": radius0, thick0 (cm) and steepness (s) must be "
                   "positive.");
    return std::make_unique<ChamberSphere>(name, p);
  }
} // namespace kessel::lumped::internal
