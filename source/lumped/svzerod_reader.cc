#include <deal.II/base/exceptions.h>

#include <kessel/base/text_file.h>
#include <kessel/lumped/blood_vessel.h>
#include <kessel/lumped/boundary_conditions.h>
#include <kessel/lumped/coronary.h>
#include <kessel/lumped/junctions.h>
#include <kessel/lumped/svzerod_reader.h>
#include <kessel/lumped/svzerod_reader_internal.h>
#include <kessel/lumped/valve.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace kessel::lumped
{
  namespace internal
  {
    void
    Reader::check_keys(const json                  &object,
                       const std::string           &where,
                       const std::set<std::string> &used,
                       const std::set<std::string> &ignored)
    {
      for (const auto &item : object.items())
        {
          const std::string &key = item.key();
          if (used.count(key) != 0 || key.rfind('_', 0) == 0)
            continue;
          // Keys svZeroDSolver accepts without effect on its results are
          // taken silently; anything else is reported once per key.
          if (ignored.count(key) == 0 && warned_keys.insert(key).second)
            warn(where + ": unknown key '" + key +
                 "' is ignored (svZeroDSolver does not use it either, or "
                 "it is misspelt).");
        }
    }



    double
    Reader::number(const json                 &object,
                   const std::string          &key,
                   const std::string          &where,
                   const std::optional<double> default_value) const
    {
      if (!object.contains(key))
        {
          if (default_value)
            return *default_value;
          fail(where + " needs the value '" + key + "'.");
        }
      const json &v = object.at(key);
      if (!v.is_number())
        fail(where + ": '" + key + "' must be a number, not " +
             std::string(v.type_name()) + ".");
      const double x = v.get<double>();
      if (!std::isfinite(x))
        fail(where + ": '" + key + "' is not finite.");
      return x;
    }



    base::TimeSeries
    Reader::table(const json        &values,
                  const std::string &key,
                  const std::string &where)
    {
      if (!values.contains(key))
        fail(where + " needs the value '" + key + "'.");
      const json &v = values.at(key);
      if (v.is_number())
        return base::TimeSeries(v.get<double>());
      if (!v.is_array() || v.empty())
        fail(where + ": '" + key + "' must be a number or a list of numbers.");
      std::vector<double> samples;
      for (const auto &x : v)
        {
          if (!x.is_number())
            fail(where + ": '" + key + "' holds a value that is not a number.");
          samples.push_back(x.get<double>());
        }
      if (samples.size() == 1)
        return base::TimeSeries(samples[0]);
      if (!values.contains("t") || !values.at("t").is_array())
        fail(where + ": the table '" + key +
             "' needs a list 't' of times in s.");
      std::vector<double> times;
      for (const auto &x : values.at("t"))
        {
          if (!x.is_number())
            fail(where + ": 't' holds a value that is not a number.");
          times.push_back(x.get<double>());
        }
      base::TimeSeries series(times,
                              samples,
                              source + ": " + where + ", table '" + key + "'");
      // All periodic tables share one cardiac period.
      const double T = series.period();
      if (!period)
        period = std::make_pair(T, where);
      else if (std::abs(period->first - T) > 1e-10 * period->first)
        {
          std::ostringstream m;
          m.precision(10);
          m << where << ": the table '" << key << "' has period " << T
            << " s but " << period->second << " has " << period->first
            << " s; every time table must cover one and the same cardiac "
               "cycle.";
          fail(m.str());
        }
      return series;
    }



    void
    Reader::read_simulation_parameters(const json &p)
    {
      const std::string where = "simulation_parameters";
      if (!p.is_object())
        fail("'simulation_parameters' must be an object.");
      auto &s              = model.parameters;
      auto  unsigned_value = [&](const std::string          &key,
                                const std::optional<double> d) {
        const double x = number(p, key, where, d);
        if (x < 1. || x != std::floor(x))
          fail(where + ": '" + key + "' must be a positive integer.");
        return static_cast<unsigned int>(x);
      };
      auto boolean = [&](const std::string &key, const bool d) {
        if (!p.contains(key))
          return d;
        if (!p.at(key).is_boolean())
          fail(where + ": '" + key + "' must be true or false.");
        return p.at(key).get<bool>();
      };
      if (boolean("coupled_simulation", false))
        fail("coupled simulations (coupled_simulation: true) are not "
             "supported by Kessel's 0D solver.");
      s.number_of_cardiac_cycles =
        unsigned_value("number_of_cardiac_cycles", {});
      s.number_of_time_pts_per_cardiac_cycle =
        unsigned_value("number_of_time_pts_per_cardiac_cycle", {});
      if (s.number_of_time_pts_per_cardiac_cycle < 2)
        fail(where + ": 'number_of_time_pts_per_cardiac_cycle' must be at "
                     "least 2.");
      s.absolute_tolerance = number(p, "absolute_tolerance", where, 1e-8);
      if (s.absolute_tolerance <= 0.)
        fail(where + ": 'absolute_tolerance' must be positive.");
      s.maximum_nonlinear_iterations =
        unsigned_value("maximum_nonlinear_iterations", 30.);
      s.steady_initial = boolean("steady_initial", true);
      s.rho_infinity   = number(p, "rho_infty", where, 0.5);
      if (s.rho_infinity < 0. || s.rho_infinity > 1.)
        fail(where + ": 'rho_infty' must lie in [0, 1].");
      s.output_variable_based    = boolean("output_variable_based", false);
      s.output_interval          = unsigned_value("output_interval", 1.);
      s.output_mean_only         = boolean("output_mean_only", false);
      s.output_derivative        = boolean("output_derivative", false);
      s.output_all_cycles        = boolean("output_all_cycles", false);
      s.use_cycle_to_cycle_error = boolean("use_cycle_to_cycle_error", false);
      s.cycle_to_cycle_percent_error =
        number(p, "sim_cycle_to_cycle_percent_error", where, 1.0);
      s.cardiac_period = number(p, "cardiac_period", where, -1.);
      check_keys(p,
                 where,
                 {"number_of_cardiac_cycles",
                  "number_of_time_pts_per_cardiac_cycle",
                  "absolute_tolerance",
                  "maximum_nonlinear_iterations",
                  "steady_initial",
                  "rho_infty",
                  "output_variable_based",
                  "output_interval",
                  "output_mean_only",
                  "output_derivative",
                  "output_all_cycles",
                  "use_cycle_to_cycle_error",
                  "sim_cycle_to_cycle_percent_error",
                  "cardiac_period",
                  "coupled_simulation"},
                 {"density",
                  "viscosity",
                  "model_name",
                  "cardiac_cycle_period",
                  "external_step_size",
                  "number_of_time_pts"});
    }



    void
    Reader::read_vessels(const json &vessels)
    {
      if (!vessels.is_array())
        fail("'vessels' must be a list.");
      for (const auto &v : vessels)
        {
          if (!v.contains("vessel_name") || !v.at("vessel_name").is_string())
            fail("a vessel without a 'vessel_name'.");
          const std::string name  = v.at("vessel_name").get<std::string>();
          const std::string where = "vessel '" + name + "'";
          const std::string type =
            v.value("zero_d_element_type", std::string("BloodVessel"));
          if (type != "BloodVessel" && type != "BloodVesselCRL" &&
              type != "BloodVesselRC" && type != "ChamberSphere")
            fail(where + ": unknown zero_d_element_type '" + type +
                 "' (Kessel knows BloodVessel, BloodVesselCRL, "
                 "BloodVesselRC and ChamberSphere).");
          if (!v.contains("zero_d_element_values"))
            fail(where + " needs 'zero_d_element_values'.");
          const json &values = v.at("zero_d_element_values");
          if (type == "ChamberSphere")
            add(read_chamber_sphere(name, values, where));
          else if (type == "BloodVesselRC")
            {
              check_keys(values, where, {"Rpd", "Cp"}, {});
              const double R = number(values, "Rpd", where);
              const double C = number(values, "Cp", where);
              if (R <= 0. || C < 0.)
                fail(where + ": Rpd > 0 (dyn s/cm^5) and Cp >= 0 (cm^5/dyn) "
                             "are required.");
              add(std::make_unique<BloodVesselRC>(name, R, C));
            }
          else
            {
              for (const auto &item : values.items())
                if (item.key().rfind('_', 0) != 0 &&
                    std::set<std::string>{
                      "R_poiseuille", "C", "L", "stenosis_coefficient"}
                        .count(item.key()) == 0)
                  fail(where + ": unknown parameter '" + item.key() +
                       "' (BloodVessel takes R_poiseuille, C, L, "
                       "stenosis_coefficient).");
              const double R = number(values, "R_poiseuille", where);
              const double C = number(values, "C", where, 0.);
              const double L = number(values, "L", where, 0.);
              const double S =
                number(values, "stenosis_coefficient", where, 0.);
              // Negative stenosis coefficients occur in fitted models (pressure
              // recovery); svZeroDSolver runs them, so Kessel does too.
              if (R < 0. || C < 0. || L < 0.)
                fail(where + ": R_poiseuille (dyn s/cm^5), C (cm^5/dyn) and L "
                             "(dyn s^2/cm^5) must not be negative.");
              if (type == "BloodVessel")
                add(std::make_unique<BloodVessel>(name, R, C, L, S));
              else
                add(std::make_unique<BloodVesselCRL>(name, R, C, L, S));
            }
          if (v.contains("vessel_id"))
            {
              if (!v.at("vessel_id").is_number_integer())
                fail(where + ": 'vessel_id' must be an integer.");
              const long id = v.at("vessel_id").get<long>();
              if (vessel_by_id.count(id) != 0)
                fail(where + ": vessel_id " + std::to_string(id) +
                     " is used by '" + vessel_by_id[id] + "' already.");
              vessel_by_id[id] = name;
            }
          if (v.contains("boundary_conditions"))
            {
              const json &b    = v.at("boundary_conditions");
              vessel_bcs[name] = {b.value("inlet", std::string()),
                                  b.value("outlet", std::string())};
              check_keys(b,
                         where + " boundary_conditions",
                         {"inlet", "outlet"},
                         {});
            }
          check_keys(v,
                     where,
                     {"vessel_name",
                      "zero_d_element_type",
                      "zero_d_element_values",
                      "vessel_id",
                      "boundary_conditions"},
                     {"vessel_length"});
        }
    }



    void
    Reader::read_boundary_conditions(const json &bcs)
    {
      if (!bcs.is_array())
        fail("'boundary_conditions' must be a list.");
      for (const auto &bc : bcs)
        {
          if (!bc.contains("bc_name") || !bc.at("bc_name").is_string())
            fail("a boundary condition without a 'bc_name'.");
          const std::string name  = bc.at("bc_name").get<std::string>();
          const std::string type  = bc.value("bc_type", std::string());
          const std::string where = "boundary condition '" + name + "'";
          if (!bc.contains("bc_values") || !bc.at("bc_values").is_object())
            fail(where + " needs 'bc_values'.");
          const json           &values = bc.at("bc_values");
          std::set<std::string> keys;
          Model::Boundary       boundary{name, type, 0, false, {}};
          if (type == "FLOW")
            {
              add(std::make_unique<FlowBC>(name, table(values, "Q", where)));
              keys = {"Q", "t"};
            }
          else if (type == "PRESSURE")
            {
              add(
                std::make_unique<PressureBC>(name, table(values, "P", where)));
              keys = {"P", "t"};
            }
          else if (type == "RESISTANCE")
            {
              const auto R  = table(values, "R", where);
              const auto Pd = table(values, "Pd", where);
              for (const double r : R.values())
                if (r <= 0.)
                  fail(where + ": R must be > 0 dyn s/cm^5.");
              add(std::make_unique<ResistanceBC>(name, R, Pd));
              keys = {"R", "Pd", "t"};
            }
          else if (type == "RCR")
            {
              RCRParameters p;
              p.proximal_resistance = number(values, "Rp", where);
              p.capacitance         = number(values, "C", where);
              p.distal_resistance   = number(values, "Rd", where);
              if (values.contains("Pd") && values.at("Pd").is_array())
                {
                  // svZeroDSolver's time-dependent Pd (with "t").
                  p.distal_pressure_table = table(values, "Pd", where);
                  p.distal_pressure       = p.distal_pressure_table.value(0.);
                }
              else
                p.distal_pressure = number(values, "Pd", where, 0.);
              try
                {
                  p.check(name);
                }
              catch (const dealii::ExceptionBase &e)
                {
                  std::ostringstream m;
                  m << where << ": Rp >= 0, C > 0 and Rd > 0 are required "
                    << "(Rp = " << p.proximal_resistance
                    << " dyn s/cm^5, C = " << p.capacitance
                    << " cm^5/dyn, Rd = " << p.distal_resistance
                    << " dyn s/cm^5).";
                  fail(m.str());
                }
              boundary.rcr = p;
              add(std::make_unique<WindkesselBC>(name, p));
              keys = {"Rp", "C", "Rd", "Pd", "t"};
            }
          else if (type == "CORONARY")
            {
              CoronaryBC::Parameters p;
              p.Ra  = number(values, "Ra1", where);
              p.Ram = number(values, "Ra2", where);
              p.Rv  = number(values, "Rv1", where);
              p.Ca  = number(values, "Ca", where);
              p.Cim = number(values, "Cc", where);
              p.Pv  = number(values, "P_v", where, 0.);
              p.Pim = table(values, "Pim", where);
              if (p.Ra < 0. || p.Ram < 0. || p.Rv <= 0. || p.Ca <= 0. ||
                  p.Cim <= 0.)
                fail(where + ": Ra1, Ra2 >= 0, Rv1 > 0 (dyn s/cm^5) and "
                             "Ca, Cc > 0 (cm^5/dyn) are required.");
              add(std::make_unique<CoronaryBC>(name, p));
              keys = {"Ra1", "Ra2", "Rv1", "Ca", "Cc", "Pim", "t", "P_v"};
              if (values.contains("closed_loop_outlet") &&
                  values.at("closed_loop_outlet") == true)
                fail(where + ": closed-loop coronaries are not supported.");
              keys.insert("closed_loop_outlet");
            }
          else if (!read_special_boundary(type, name, values, where, keys))
            fail(where + ": unknown bc_type '" + type +
                 "' (Kessel knows FLOW, PRESSURE, RESISTANCE, RCR, "
                 "CORONARY, CORONARY_VAR_RES, ClosedLoopRCR, "
                 "ClosedLoopCoronaryLeft, ClosedLoopCoronaryRight).");
          bc_types[name] = type;
          check_keys(values, where, keys, {});
          check_keys(bc, where, {"bc_name", "bc_type", "bc_values"}, {});
          model.boundaries.push_back(boundary);
        }
    }



    void
    Reader::connect(const std::string &upstream, const std::string &downstream)
    {
      // Made once all blocks are known (valves and junctions may name
      // chambers, which come last), in svZeroDSolver's order.
      connections.emplace_back(upstream, downstream);
    }



    void
    Reader::make_connections()
    {
      for (const auto &[upstream, downstream] : connections)
        {
          for (const std::string &n : {upstream, downstream})
            if (pending_index.count(n) == 0)
              fail("'" + n + "' is named in a connection but is not defined.");
          const unsigned int c = model.network.add_connection(
            "connection " + upstream + " -> " + downstream);
          model.connection_names.push_back(upstream + ":" + downstream);
          pending[pending_index[upstream]].outlets.push_back(c);
          pending[pending_index[downstream]].inlets.push_back(c);
        }
    }



    void
    Reader::read(const json &root)
    {
      if (!root.is_object())
        fail("the input must be a JSON object.");
      if (root.contains("calibration_parameters"))
        fail("this is an input of svZeroDSolver's calibrator "
             "(calibration_parameters, y, dy: measured states to fit the "
             "parameters to), not a simulation; Kessel's 0D solver runs "
             "simulations only (svZeroDSolver's svzerodcalibrator fits).");
      if (!root.contains("simulation_parameters"))
        fail("'simulation_parameters' is missing.");
      if (!root.contains("boundary_conditions"))
        fail("'boundary_conditions' is missing.");
      read_simulation_parameters(root.at("simulation_parameters"));
      if (root.contains("closed_loop_blocks"))
        read_heart_parameters(root.at("closed_loop_blocks"));
      read_vessels(root.value("vessels", json::array()));
      n_vessels = pending.size();
      read_boundary_conditions(root.at("boundary_conditions"));

      // Vessel boundary conditions, in vessel order: inlet BC -> vessel,
      // vessel -> outlet BC.
      std::map<std::string, std::string> bc_user;
      for (std::size_t i = 0; i < n_vessels; ++i)
        {
          const std::string vessel = pending[i].block->name();
          if (vessel_bcs.count(vessel) == 0)
            continue;
          const auto &[inlet, outlet] = vessel_bcs[vessel];
          for (const std::string &bc : {inlet, outlet})
            if (!bc.empty())
              {
                if (pending_index.count(bc) == 0 ||
                    pending_index[bc] < n_vessels)
                  fail("vessel '" + vessel +
                       "' names the boundary condition '" + bc +
                       "', which is not defined.");
                if (bc_user.count(bc) != 0)
                  fail("the boundary condition '" + bc + "' is used by '" +
                       bc_user[bc] + "' and by '" + vessel +
                       "'; each vessel end needs its own.");
                bc_user[bc] = vessel;
              }
          if (!inlet.empty())
            connect(inlet, vessel);
          if (!outlet.empty())
            connect(vessel, outlet);
        }
      read_coupling_blocks(
        root.value("external_solver_coupling_blocks", json::array()));
      read_junctions(root.value("junctions", json::array()));
      read_closed_loop_blocks(root.value("closed_loop_blocks", json::array()));
      read_valves(root.value("valves", json::array()));
      read_chambers(root.value("chambers", json::array()));
      make_connections();
      for (auto &b : model.boundaries)
        {
          const auto &p = pending[pending_index[b.name]];
          if (p.inlets.empty() && p.outlets.empty())
            fail("the boundary condition '" + b.name +
                 "' is not attached to any vessel or block.");
          b.is_outlet  = !p.inlets.empty();
          b.connection = b.is_outlet ? p.inlets[0] : p.outlets[0];
        }

      // Each vessel has exactly one inlet and one outlet.
      for (std::size_t i = 0; i < n_vessels; ++i)
        {
          const auto        &p    = pending[i];
          const std::string &name = p.block->name();
          for (const auto &[list, end] : {std::make_pair(&p.inlets, "inlet"),
                                          std::make_pair(&p.outlets, "outlet")})
            {
              if (list->empty())
                fail("the " + std::string(end) + " of vessel '" + name +
                     "' is connected to nothing: give it a boundary "
                     "condition or join it to a junction.");
              if (list->size() > 1)
                fail("the " + std::string(end) + " of vessel '" + name +
                     "' is connected " + std::to_string(list->size()) +
                     " times (boundary condition, junction or valve); it "
                     "needs exactly one.");
            }
          // svZeroDSolver's newest code leaves BloodVesselCRL out of the
          // vessel-based CSV; its reference results (and Kessel) keep it.
          model.vessels.push_back({name, p.inlets[0], p.outlets[0]});
        }
      // Every other block's equations need its connections: a boundary
      // condition one, a valve, chamber, heart or closed-loop condition an
      // inlet and an outlet (a closed_loop_outlet without a heart has none).
      for (std::size_t i = n_vessels; i < pending.size(); ++i)
        {
          const auto  &p     = pending[i];
          const Block *block = p.block.get();
          if (dynamic_cast<const Junction *>(block) != nullptr ||
              dynamic_cast<const ResistiveJunction *>(block) != nullptr ||
              dynamic_cast<const BloodVesselJunction *>(block) != nullptr)
            continue;
          const bool one_port =
            dynamic_cast<const BoundaryCondition *>(block) != nullptr;
          const bool joined = one_port ?
                                p.inlets.size() + p.outlets.size() == 1 :
                                p.inlets.size() == 1 && p.outlets.size() == 1;
          if (!joined)
            fail("the " + block->type() + " '" + block->name() + "' has " +
                 std::to_string(p.inlets.size()) + " upstream and " +
                 std::to_string(p.outlets.size()) +
                 " downstream connections; it needs " +
                 (one_port ? "one in all." :
                             "one of each (a closed_loop_outlet needs a "
                             "ClosedLoopHeartAndPulmonary to return to)."));
        }

      // The cardiac period: from the tables, the heart, cardiac_period, or
      // 1 s; svZeroDSolver refuses any two that differ, and so does Kessel.
      const double given = model.parameters.cardiac_period;
      if (period && given > 0. &&
          std::abs(period->first - given) > 1e-10 * given)
        fail("cardiac_period = " + std::to_string(given) +
             " s disagrees with " + period->second + ", whose table spans " +
             std::to_string(period->first) + " s.");
      if (heart_period > 0. && given > 0. &&
          std::abs(heart_period - given) > 1e-10 * given)
        fail("cardiac_period = " + std::to_string(given) +
             " s disagrees with the ClosedLoopHeartAndPulmonary's "
             "cardiac_cycle_period = " +
             std::to_string(heart_period) + " s.");
      model.period = current_period();
      for (auto &p : pending)
        if (p.block)
          p.block->set_cardiac_period(model.period);

      for (auto &p : pending)
        model.network.add_block(std::move(p.block), p.inlets, p.outlets);
      model.network.finalize();


      for (const auto &[key, target] :
           {std::make_pair("initial_condition", &model.initial_values),
            std::make_pair("initial_condition_d", &model.initial_derivatives)})
        if (root.contains(key))
          for (const auto &item : root.at(key).items())
            {
              if (!item.value().is_number())
                fail(std::string(key) + ": '" + item.key() +
                     "' must be a number.");
              (*target)[item.key()] = item.value().get<double>();
            }
      {
        std::set<std::string> names;
        for (const auto &[name, index] : model.named_unknowns())
          names.insert(name);
        for (const auto *values :
             {&model.initial_values, &model.initial_derivatives})
          for (const auto &[key, value] : *values)
            if (names.count(key) == 0 && key != "pressure_all" &&
                key != "flow_all")
              warn("initial_condition names the unknown '" + key +
                   "', which the model does not have; it is ignored (as "
                   "svZeroDSolver ignores it).");
      }
      check_keys(root,
                 "input",
                 {"simulation_parameters",
                  "vessels",
                  "junctions",
                  "boundary_conditions",
                  "valves",
                  "chambers",
                  "closed_loop_blocks",
                  "external_solver_coupling_blocks",
                  "initial_condition",
                  "initial_condition_d"},
                 {"description"});
    }
  } // namespace internal



  std::unique_ptr<Model>
  parse_svzerod_json(const std::string &text, const std::string &source)
  {
    const internal::json root  = base::parse_json(text, source);
    auto                 model = std::make_unique<Model>();
    try
      {
        internal::Reader(source, *model).read(root);
      }
    catch (const internal::json::exception &e)
      {
        // Type errors deep in the tree (a string where a list belongs).
        AssertThrow(false, dealii::ExcMessage(source + ": " + e.what()));
      }
    return model;
  }



  std::unique_ptr<Model>
  read_svzerod_json(const std::string &filename)
  {
    return parse_svzerod_json(base::read_text_file(filename, "0D input file"),
                              filename);
  }
} // namespace kessel::lumped
