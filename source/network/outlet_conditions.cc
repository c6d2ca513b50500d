#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <kessel/base/atomic_file.h>
#include <kessel/base/text_file.h>
#include <kessel/base/time_series.h>
#include <kessel/lumped/linear_network.h>
#include <kessel/lumped/svzerod_reader.h>
#include <kessel/network/outlet_conditions.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace kessel::network
{
  lumped::RCRParameters
  OutletCondition::rcr() const
  {
    AssertThrow(type == "RCR" && values.size() >= 4,
                dealii::ExcMessage(origin + ": not an RCR condition."));
    lumped::RCRParameters p;
    p.proximal_resistance = values[0];
    p.capacitance         = values[1];
    p.distal_resistance   = values[2];
    p.distal_pressure     = values[3];
    if (!pd_times.empty())
      p.distal_pressure_table = distal_pressure();
    return p;
  }



  lumped::CoronaryBC::Parameters
  OutletCondition::coronary() const
  {
    AssertThrow(type == "CORONARY" && values.size() == 6,
                dealii::ExcMessage(origin + ": not a CORONARY condition."));
    lumped::CoronaryBC::Parameters p;
    p.Ra  = values[0];
    p.Ram = values[1];
    p.Rv  = values[2];
    p.Ca  = values[3];
    p.Cim = values[4];
    p.Pv  = values[5];
    p.Pim = pim_times.size() == 1 ?
              base::TimeSeries(pim_values[0]) :
              base::TimeSeries(pim_times, pim_values, origin + " (Pim)");
    return p;
  }



  lumped::LinearOutlet
  OutletCondition::network(const double period) const
  {
    AssertThrow(type == "LPN",
                dealii::ExcMessage(origin + ": not an LPN condition."));
    return lumped::read_linear_outlet_network(lpn_file, lpn_inlet, period);
  }



  bool
  OutletCondition::linear_network(const double period) const
  {
    AssertThrow(type == "LPN",
                dealii::ExcMessage(origin + ": not an LPN condition."));
    std::shared_ptr<lumped::Model> model = lumped::read_svzerod_json(lpn_file);
    return lumped::network_nonlinearity(model,
                                        lumped::outlet_network_inlet(*model,
                                                                     lpn_inlet,
                                                                     lpn_file),
                                        period)
      .empty();
  }



  base::TimeSeries
  OutletCondition::distal_pressure() const
  {
    AssertThrow(type != "PRESSURE" && !values.empty(),
                dealii::ExcMessage(origin + ": a " + type +
                                   " condition has no distal pressure."));
    if (pd_times.empty())
      return base::TimeSeries(values.back());
    return base::TimeSeries(pd_times, pd_values, origin + " (Pd table)");
  }



  namespace
  {
    /// Number of values of a type (without the optional Pd); 0 if unknown.
    std::size_t
    n_values(const std::string &type)
    {
      return type == "RCR"        ? 3 :
             type == "RESISTANCE" ? 1 :
             type == "PRESSURE"   ? 1 :
             type == "CORONARY"   ? 5 :
                                    0;
    }

    /// Completes a condition (a missing Pd is 0) and checks its values;
    /// @p where names it in messages.
    void
    finish(OutletCondition &c, const std::string &where)
    {
      if (c.type == "LPN")
        {
          AssertThrow(c.values.empty() && !c.lpn_file.empty(),
                      dealii::ExcMessage(where + ": LPN needs an svZeroDSolver "
                                                 "JSON file [and its inlet "
                                                 "FLOW condition]."));
          AssertThrow(std::filesystem::is_regular_file(c.lpn_file),
                      dealii::ExcMessage(where + ": the LPN file " +
                                         c.lpn_file + " does not exist."));
          c.origin = where;
          return;
        }
      const std::size_t n = n_values(c.type);
      AssertThrow(n > 0,
                  dealii::ExcMessage(where +
                                     ": the type must be RCR, RESISTANCE, "
                                     "PRESSURE, CORONARY or LPN, not '" +
                                     c.type + "'."));
      AssertThrow(c.values.size() == n ||
                    (c.values.size() == n + 1 && c.type != "PRESSURE"),
                  dealii::ExcMessage(
                    where + ": " + c.type + " needs " +
                    (c.type == "RCR"        ? "Rp C Rd [Pd]" :
                     c.type == "RESISTANCE" ? "R [Pd]" :
                     c.type == "CORONARY"   ? "Ra1 Ra2 Rv1 Ca Cc "
                                              "[P_v] and Pim(t)" :
                                              "P") +
                    " (CGS), " + std::to_string(c.values.size()) +
                    " value(s) given."));
      if (c.type != "PRESSURE" && c.values.size() == n)
        c.values.push_back(c.pd_values.empty() ? 0. : c.pd_values.front());
      for (std::size_t k = 0; k < c.values.size(); ++k)
        AssertThrow(std::isfinite(c.values[k]),
                    dealii::ExcMessage(where + ": a value is not a number."));
      for (std::size_t k = 0; k < n; ++k)
        AssertThrow(c.values[k] > 0. ||
                      ((c.type == "RCR" || c.type == "CORONARY") && k == 0 &&
                       c.values[k] == 0.) ||
                      c.type == "PRESSURE",
                    dealii::ExcMessage(where +
                                       ": resistances and capacitances "
                                       "must be positive (Rp, Ra1 may be "
                                       "0)."));
      if (c.type == "CORONARY")
        {
          AssertThrow(!c.pim_times.empty() &&
                        c.pim_times.size() == c.pim_values.size(),
                      dealii::ExcMessage(where +
                                         ": the intramyocardial pressure "
                                         "Pim(t) is missing."));
          if (c.pim_times.size() > 1)
            base::TimeSeries(c.pim_times, c.pim_values, where + " (Pim)");
        }
      if (!c.pd_times.empty())
        // Throws if the table is not one (sizes, increasing times).
        base::TimeSeries(c.pd_times, c.pd_values, where + " (Pd table)");
      c.origin = where;
    }

    /// Adds @p c for @p cap; a cap named twice is an error.
    void
    add(OutletConditions      &conditions,
        const std::string     &cap,
        const OutletCondition &c)
    {
      const auto [it, added] = conditions.emplace(cap, c);
      AssertThrow(added,
                  dealii::ExcMessage(
                    "The outlet '" + cap + "' has two conditions: " +
                    it->second.origin + " and " + c.origin + "."));
    }
  } // namespace



  OutletConditions
  parse_outlet_conditions(const std::string &text, const std::string &directory)
  {
    OutletConditions conditions;
    for (const std::string &item :
         dealii::Utilities::split_string_list(text, ';'))
      {
        const auto colon = item.find(':');
        AssertThrow(colon != std::string::npos,
                    dealii::ExcMessage("Outlet conditions entry '" + item +
                                       "': expected 'cap: TYPE values'."));
        const std::string name = dealii::Utilities::trim(item.substr(0, colon));
        std::istringstream in(item.substr(colon + 1));
        OutletCondition    c;
        in >> c.type;
        const std::string where = "Outlet conditions, cap '" + name + "'";
        std::string       word;
        while (in >> word)
          if (c.type == "LPN")
            {
              // The network file (relative to the parameter file), then
              // its inlet.
              AssertThrow(c.lpn_inlet.empty(),
                          dealii::ExcMessage(where + ": LPN takes FILE.json "
                                                     "[INLET], not more."));
              if (c.lpn_file.empty())
                c.lpn_file = directory.empty() || word.front() == '/' ?
                               word :
                               directory + "/" + word;
              else
                c.lpn_inlet = word;
            }
          else if (c.type == "CORONARY" && c.values.size() == 5 &&
                   c.pim_times.empty())
            {
              // The Pim(t) table's file, relative to the parameter file.
              const auto table = base::read_time_series(
                directory.empty() || word.front() == '/' ?
                  word :
                  directory + "/" + word);
              c.pim_times  = table.times();
              c.pim_values = table.values();
            }
          else
            {
              try
                {
                  c.values.push_back(dealii::Utilities::string_to_double(word));
                }
              catch (const std::exception &)
                {
                  AssertThrow(false,
                              dealii::ExcMessage(
                                where + ": '" + word + "' is not a number" +
                                (c.type == "CORONARY" ?
                                   " (CORONARY needs Ra1 Ra2 Rv1 Ca Cc "
                                   "PIM_FILE [P_v])." :
                                   ".")));
                }
            }
        finish(c, where);
        c.source = "Outlet conditions";
        add(conditions, name, c);
      }
    return conditions;
  }



  namespace
  {
    double
    json_number(const nlohmann::json &values,
                const std::string    &key,
                const std::string    &where)
    {
      AssertThrow(values.contains(key) && values.at(key).is_number(),
                  dealii::ExcMessage(where + ": the number \"" + key +
                                     "\" is missing."));
      return values.at(key).get<double>();
    }

    /// The distal pressure of a JSON entry: "Po" or "Pd" as a number, or
    /// "Pd" as a table {"t": [...], "values": [...]}.
    void
    json_distal_pressure(const nlohmann::json &values,
                         const std::string    &where,
                         OutletCondition      &c)
    {
      if (values.contains("Pd") && values.at("Pd").is_object())
        {
          const auto &table = values.at("Pd");
          AssertThrow(table.contains("t") && table.contains("values") &&
                        table.at("t").is_array() &&
                        table.at("values").is_array(),
                      dealii::ExcMessage(where +
                                         ": \"Pd\" as a table needs \"t\" "
                                         "and \"values\" arrays."));
          for (const auto &t : table.at("t"))
            c.pd_times.push_back(t.get<double>());
          for (const auto &v : table.at("values"))
            c.pd_values.push_back(v.get<double>());
        }
      else if (values.contains("Pd"))
        c.values.push_back(json_number(values, "Pd", where));
      else if (values.contains("Po"))
        c.values.push_back(json_number(values, "Po", where));
    }
  } // namespace



  OutletConditions
  read_outlet_conditions_json(const std::string &filename)
  {
    const nlohmann::json root =
      base::parse_json(base::read_text_file(filename, "outlet conditions file"),
                       filename);
    AssertThrow(root.is_object() &&
                  (root.contains("rcr") || root.contains("resistance") ||
                   root.contains("pressure") || root.contains("coronary") ||
                   root.contains("lpn")),
                dealii::ExcMessage(
                  filename +
                  ": expected Kessel's outlet conditions layout {\"rcr\": "
                  "{cap: {Rp, C, Rd, Po}}, \"resistance\": {cap: {R, Po}}, "
                  "\"pressure\": {cap: {P}}} (as outlet_bcs.json)."));
    OutletConditions conditions;
    for (const auto &[block, type] :
         std::vector<std::pair<std::string, std::string>>{
           {"rcr", "RCR"},
           {"resistance", "RESISTANCE"},
           {"pressure", "PRESSURE"},
           {"coronary", "CORONARY"},
           {"lpn", "LPN"}})
      {
        if (!root.contains(block))
          continue;
        AssertThrow(root.at(block).is_object(),
                    dealii::ExcMessage(filename + ": \"" + block +
                                       "\" must map cap names to values."));
        for (const auto &[cap, values] : root.at(block).items())
          {
            const std::string where =
              filename + ", " + block + " outlet '" + cap + "'";
            AssertThrow(values.is_object(),
                        dealii::ExcMessage(where + ": expected an object."));
            OutletCondition c;
            c.type = type;
            if (type == "RCR")
              for (const char *key : {"Rp", "C", "Rd"})
                c.values.push_back(json_number(values, key, where));
            else if (type == "RESISTANCE")
              c.values.push_back(json_number(values, "R", where));
            else if (type == "LPN")
              {
                AssertThrow(values.contains("file") &&
                              values.at("file").is_string(),
                            dealii::ExcMessage(where + ": the network \"file\" "
                                                       "is missing."));
                c.lpn_file = values.at("file").get<std::string>();
                if (c.lpn_file.front() != '/')
                  c.lpn_file =
                    (std::filesystem::path(filename).parent_path() / c.lpn_file)
                      .string();
                if (values.contains("inlet") && values.at("inlet").is_string())
                  c.lpn_inlet = values.at("inlet").get<std::string>();
              }
            else if (type == "CORONARY")
              {
                for (const char *key : {"Ra1", "Ra2", "Rv1", "Ca", "Cc"})
                  c.values.push_back(json_number(values, key, where));
                if (values.contains("P_v"))
                  c.values.push_back(json_number(values, "P_v", where));
                AssertThrow(values.contains("t") && values.contains("Pim") &&
                              values.at("t").is_array() &&
                              values.at("Pim").is_array(),
                            dealii::ExcMessage(where + ": the arrays \"t\" and "
                                                       "\"Pim\" are missing."));
                c.pim_times  = values.at("t").get<std::vector<double>>();
                c.pim_values = values.at("Pim").get<std::vector<double>>();
              }
            else
              c.values.push_back(json_number(values, "P", where));
            if (type == "RCR" || type == "RESISTANCE")
              json_distal_pressure(values, where, c);
            finish(c, where);
            c.source = filename;
            add(conditions, cap, c);
          }
      }
    return conditions;
  }



  nlohmann::ordered_json
  outlet_conditions_json(const OutletConditions              &conditions,
                         const double                         period,
                         const std::map<std::string, double> &pc0)
  {
    nlohmann::ordered_json root;
    if (period > 0.)
      root["period_s"] = period;
    root["units"]     = "cgs: R dyn s/cm^5, C cm^5/dyn, pressures dyn/cm^2";
    root["rcr"]       = nlohmann::ordered_json::object();
    const auto distal = [](const OutletCondition  &c,
                           nlohmann::ordered_json &entry) {
      entry["Po"] = c.values.back();
      if (!c.pd_times.empty())
        entry["Pd"] = {{"t", c.pd_times}, {"values", c.pd_values}};
    };
    for (const auto &[name, c] : conditions)
      if (c.type == "RCR")
        {
          const auto             rcr   = c.rcr();
          const auto             start = pc0.find(name);
          nlohmann::ordered_json entry = {{"Rp", rcr.proximal_resistance},
                                          {"C", rcr.capacitance},
                                          {"Rd", rcr.distal_resistance}};
          distal(c, entry);
          // The capacitor starts at the distal pressure unless an initial
          // condition charged it.
          entry["Pc0"] =
            start != pc0.end() ? start->second : rcr.distal_pressure_at(0.);
          root["rcr"][name] = entry;
        }
      else if (c.type == "RESISTANCE")
        {
          nlohmann::ordered_json entry = {{"R", c.values[0]}};
          distal(c, entry);
          root["resistance"][name] = entry;
        }
      else if (c.type == "LPN")
        root["lpn"][name] = {{"file",
                              std::filesystem::absolute(c.lpn_file).string()},
                             {"inlet", c.lpn_inlet}};
      else if (c.type == "CORONARY")
        root["coronary"][name] = {{"Ra1", c.values[0]},
                                  {"Ra2", c.values[1]},
                                  {"Rv1", c.values[2]},
                                  {"Ca", c.values[3]},
                                  {"Cc", c.values[4]},
                                  {"P_v", c.values[5]},
                                  {"t", c.pim_times},
                                  {"Pim", c.pim_values}};
      else
        root["pressure"][name] = {{"P", c.values[0]}};
    return root;
  }



  OutletConditions
  read_outlet_conditions(const std::string &filenames,
                         const std::string &outlet_faces_file)
  {
    OutletConditions conditions;
    for (const std::string &file :
         dealii::Utilities::split_string_list(filenames, ','))
      {
        const std::string name = std::filesystem::path(file).filename();
        const bool        json =
          file.size() > 5 && file.substr(file.size() - 5) == ".json";
        OutletConditions read;
        if (json)
          read = read_outlet_conditions_json(file);
        else if (name.find("resistance") != std::string::npos)
          read = read_resistance_dat(file);
        else
          read = read_rcrt_dat(file, outlet_faces_file);
        for (const auto &[cap, c] : read)
          add(conditions, cap, c);
      }
    return conditions;
  }



  void
  declare_outlet_condition_entries(dealii::ParameterHandler &prm,
                                   const std::string        &description)
  {
    prm.declare_entry("Outlet conditions",
                      "",
                      dealii::Patterns::Anything(),
                      description);
    prm.declare_entry("Outlet conditions file",
                      "",
                      dealii::Patterns::Anything(),
                      "Instead of Outlet conditions: SimVascular's rcrt.dat "
                      "(with or without face names) and/or resistance.dat, "
                      "or Kessel's JSON layout (outlet_bcs.json of a "
                      "previous run), comma-separated, relative to the "
                      "parameter file; values in dyn s/cm^5, cm^5/dyn, "
                      "dyn/cm^2, a Pd(t) table of rcrt.dat in s and "
                      "dyn/cm^2.");
    prm.declare_entry("Outlet faces file",
                      "",
                      dealii::Patterns::Anything(),
                      "The face names of an rcrt.dat whose blocks name none, "
                      "one per line in block order (SimVascular's `outlets` "
                      "file); empty: the file `outlets` beside the "
                      "rcrt.dat.");
  }



  OutletConditions
  parse_outlet_condition_entries(dealii::ParameterHandler &prm,
                                 const std::string        &directory,
                                 const std::string        &subsection)
  {
    const std::string text =
      dealii::Utilities::trim(prm.get("Outlet conditions"));
    const std::string files = dealii::Utilities::trim(
      base::resolve_paths(prm.get("Outlet conditions file"), directory));
    AssertThrow(text.empty() || files.empty(),
                dealii::ExcMessage(
                  subsection +
                  ": both Outlet conditions and Outlet conditions file are "
                  "set; give the conditions in one place."));
    if (files.empty())
      return parse_outlet_conditions(text, directory);
    return read_outlet_conditions(
      files, base::resolve_path(prm.get("Outlet faces file"), directory));
  }



  void
  check_outlet_conditions(const OutletConditions         &conditions,
                          const std::vector<std::string> &outlet_caps,
                          const std::string              &model)
  {
    std::string caps, sources;
    for (const auto &cap : outlet_caps)
      caps += " " + cap;
    for (const auto &[cap, c] : conditions)
      if (sources.find(c.source) == std::string::npos)
        sources += (sources.empty() ? "" : ", ") + c.source;
    // A name the mesh lacks first: it is the likelier mistake (a typo),
    // and its message names the line.
    for (const auto &[cap, c] : conditions)
      AssertThrow(std::find(outlet_caps.begin(), outlet_caps.end(), cap) !=
                    outlet_caps.end(),
                  dealii::ExcMessage(c.origin + ": the outlet '" + cap +
                                     "' is not an outlet cap of " + model +
                                     " (outlet caps:" + caps + ")."));
    for (const auto &cap : outlet_caps)
      AssertThrow(conditions.count(cap) != 0,
                  dealii::ExcMessage(
                    "The outlet '" + cap + "' of " + model +
                    " has no outlet condition (" +
                    (sources.empty() ? "none is given" : "read: " + sources) +
                    ")."));
  }
} // namespace kessel::network
