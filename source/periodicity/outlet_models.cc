#include <deal.II/base/exceptions.h>

#include <kessel/base/error_context.h>
#include <kessel/base/text_file.h>
#include <kessel/lumped/linear_network.h>
#include <kessel/lumped/svzerod_reader.h>
#include <kessel/periodicity/outlet_models.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace kessel::periodicity
{
  OutletModels
  read_outlet_models(const std::string &filename)
  {
    using json = nlohmann::json;
    const std::string text =
      base::read_text_file(filename, "outlet model file");
    const json root = base::parse_json(text, filename);

    OutletModels models;
    if (root.contains("simulation_parameters"))
      {
        // An svZeroDSolver input: its RCR outlets and period.
        const auto model = lumped::parse_svzerod_json(text, filename);
        models.period    = model->period;
        for (const auto &b : model->boundaries)
          if (b.rcr)
            models.outlets[b.name] = *b.rcr;
        AssertThrow(!models.outlets.empty(),
                    dealii::ExcMessage(filename + " has no RCR boundary "
                                                  "condition."));
        return models;
      }

    auto number = [&](const json        &o,
                      const std::string &key,
                      const std::string &where,
                      const bool         required) {
      if (!o.contains(key))
        {
          AssertThrow(!required,
                      dealii::ExcMessage(filename + ": " + where + " needs '" +
                                         key + "'."));
          return 0.;
        }
      AssertThrow(o.at(key).is_number(),
                  dealii::ExcMessage(filename + ": " + where + ": '" + key +
                                     "' must be a number."));
      return o.at(key).get<double>();
    };
    auto block = [&](const char *key) {
      if (!root.is_object() || !root.contains(key))
        return json::object();
      AssertThrow(root.at(key).is_object(),
                  dealii::ExcMessage(filename + ": '" + key +
                                     "' must map outlet names to their "
                                     "parameters."));
      return root.at(key);
    };
    const json rcr = block("rcr"), resistance = block("resistance"),
               coronary = block("coronary"), lpn = block("lpn");
    AssertThrow(!rcr.empty() || !resistance.empty() || !coronary.empty() ||
                  !lpn.empty(),
                dealii::ExcMessage(
                  filename + ": expected {\"period_s\": T, \"rcr\": {outlet: "
                             "{Rp, C, Rd, Po}}, \"resistance\": {outlet: {R, "
                             "Po}}, \"coronary\": {outlet: {Ra1, Ra2, Rv1, Ca, "
                             "Cc, P_v, t, Pim}}} (any of the three) or an "
                             "svZeroDSolver input."));
    models.period = number(root, "period_s", "the file", true);
    AssertThrow(models.period > 0.,
                dealii::ExcMessage(filename + ": period_s must be positive."));
    for (const char *key : {"geometry", "category"})
      if (root.contains(key) && root.at(key).is_string())
        (key[0] == 'g' ? models.geometry : models.category) =
          root.at(key).get<std::string>();
    auto add = [&](const std::string &name, const OutletModel &model) {
      AssertThrow(models.outlets.count(name) == 0,
                  dealii::ExcMessage(filename + ": outlet '" + name +
                                     "' has two boundary conditions."));
      base::in_context_of(filename, [&]() { model.check(name); });
      models.outlets[name] = model;
    };
    for (const auto &[name, values] : rcr.items())
      {
        const std::string     where = "outlet '" + name + "'";
        lumped::RCRParameters p;
        p.proximal_resistance = number(values, "Rp", where, true);
        p.capacitance         = number(values, "C", where, true);
        p.distal_resistance   = number(values, "Rd", where, true);
        if (values.contains("Pd") && values.at("Pd").is_object())
          {
            // A time-dependent distal pressure {"t": [...], "values": [...]}.
            const json &table = values.at("Pd");
            AssertThrow(table.contains("t") && table.contains("values"),
                        dealii::ExcMessage(filename + ": " + where +
                                           ": a Pd table needs \"t\" and "
                                           "\"values\"."));
            p.distal_pressure_table =
              base::TimeSeries(table.at("t").get<std::vector<double>>(),
                               table.at("values").get<std::vector<double>>(),
                               filename + ": " + where + " (Pd)");
            p.distal_pressure = p.distal_pressure_table.value(0.);
          }
        else
          p.distal_pressure = values.contains("Pd") ?
                                number(values, "Pd", where, true) :
                                number(values, "Po", where, false);
        try
          {
            p.check(name);
          }
        catch (const dealii::ExceptionBase &)
          {
            std::ostringstream m;
            m << filename << ": " << where
              << ": Rp >= 0, C > 0 and Rd > 0 are required (Rp = "
              << p.proximal_resistance << " dyn s/cm^5, C = " << p.capacitance
              << " cm^5/dyn, Rd = " << p.distal_resistance << " dyn s/cm^5).";
            AssertThrow(false, dealii::ExcMessage(m.str()));
          }
        add(name, p);
      }
    for (const auto &[name, values] : resistance.items())
      {
        const std::string where = "resistance outlet '" + name + "'";
        add(name,
            OutletModel::make_resistance(number(values, "R", where, true),
                                         number(values, "Po", where, false)));
      }
    for (const auto &[name, values] : coronary.items())
      {
        const std::string              where = "coronary outlet '" + name + "'";
        lumped::CoronaryBC::Parameters p;
        p.Ra  = number(values, "Ra1", where, true);
        p.Ram = number(values, "Ra2", where, true);
        p.Rv  = number(values, "Rv1", where, true);
        p.Ca  = number(values, "Ca", where, true);
        p.Cim = number(values, "Cc", where, true);
        p.Pv  = number(values, "P_v", where, false);
        // The intramyocardial pressure does not enter the periodic mean or
        // the time constants; it is kept when given.
        if (values.contains("Pim") && values.contains("t"))
          p.Pim = base::TimeSeries(values.at("t").get<std::vector<double>>(),
                                   values.at("Pim").get<std::vector<double>>(),
                                   filename + ": " + where + " (Pim)");
        add(name, OutletModel::make_coronary(p));
      }
    for (const auto &[name, values] : lpn.items())
      {
        // An svZeroDSolver network seen from its inlet, relative to this
        // file.
        const std::string where = "LPN outlet '" + name + "'";
        AssertThrow(values.contains("file") && values.at("file").is_string(),
                    dealii::ExcMessage(filename + ": " + where +
                                       ": the network \"file\" is missing."));
        std::string file = values.at("file").get<std::string>();
        if (file.front() != '/')
          file =
            (std::filesystem::path(filename).parent_path() / file).string();
        const std::string inlet =
          values.contains("inlet") && values.at("inlet").is_string() ?
            values.at("inlet").get<std::string>() :
            "";
        add(name, OutletModel::make_lpn(file, inlet, models.period));
      }
    return models;
  }
} // namespace kessel::periodicity
