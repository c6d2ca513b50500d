#include <deal.II/base/exceptions.h>

#include <kessel/base/error_context.h>
#include <kessel/base/table.h>
#include <kessel/periodicity/cohort.h>
#include <kessel/periodicity/report.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <map>
#include <sstream>

namespace kessel::periodicity
{
  Analysis
  analyse_files(const std::string  &results_file,
                const OutletModels &models,
                const std::string  &models_file,
                const double        tolerance,
                const double        t_start,
                const FlowSign      sign)
  {
    const auto                 results = base::Table::read(results_file);
    const auto                &time    = results.column("time");
    std::vector<OutletHistory> outlets;
    std::string                missing;
    for (const auto &[name, model] : models.outlets)
      {
        if (results.columns.count("Q_" + name) == 0 ||
            results.columns.count("p_" + name) == 0)
          {
            missing += (missing.empty() ? "" : ", ") + name;
            continue;
          }
        outlets.push_back({name,
                           model,
                           results.column("Q_" + name),
                           results.column("p_" + name)});
      }
    AssertThrow(missing.empty(),
                dealii::ExcMessage(results_file +
                                   " has no Q_<outlet> and "
                                   "p_<outlet> columns for " +
                                   missing + " (outlets of " + models_file +
                                   ")."));
    for (const auto &o : outlets)
      for (std::size_t i = 0; i < time.size(); ++i)
        AssertThrow(std::isfinite(o.flow[i]) && std::isfinite(o.pressure[i]) &&
                      std::isfinite(time[i]),
                    dealii::ExcMessage(results_file + ": row " +
                                       std::to_string(i + 2) +
                                       " has an empty or non-numeric value."));
    double net_flow = 0.;
    for (const auto &o : outlets)
      for (const double q : o.flow)
        net_flow += q;
    const bool reverse = sign == FlowSign::into_model ||
                         (sign == FlowSign::detect && net_flow < 0.);
    if (reverse)
      for (auto &o : outlets)
        for (double &q : o.flow)
          q = -q;
    // Errors in the history (times, cycles) name the results file.
    auto analysis           = base::in_context_of(results_file, [&]() {
      return analyse(time,
                     outlets,
                     models.period,
                     tolerance,
                     std::isnan(t_start) ? time.front() : t_start);
    });
    analysis.flows_reversed = reverse;
    return analysis;
  }



  namespace
  {
    CohortModel
    analyse_model(const std::string &name,
                  const std::string &bc_file,
                  const std::string &caps_file,
                  const double       tolerance)
    {
      CohortModel row;
      row.model = name;
      try
        {
          const auto models = read_outlet_models(bc_file);
          row.category      = models.category;
          row.period        = models.period;
          AssertThrow(std::filesystem::exists(caps_file),
                      dealii::ExcMessage("no results file " + caps_file));
          row.analysis =
            analyse_files(caps_file, models, bc_file, tolerance, std::nan(""));
          row.n_samples = row.analysis.n_samples;
        }
      catch (const std::exception &e)
        {
          row.error = base::error_message(e);
          return row;
        }

      const auto  &a  = row.analysis;
      const double T  = a.period;
      row.tau_min     = std::numeric_limits<double>::infinity();
      row.tau_max     = 0.;
      const auto last = a.n_cycles - 1;
      for (const auto &o : a.outlets)
        {
          switch (o.model.type)
            {
              case OutletModel::Type::rcr:
                ++row.n_rcr;
                break;
              case OutletModel::Type::resistance:
                ++row.n_resistance;
                break;
              case OutletModel::Type::coronary:
              case OutletModel::Type::network:
              case OutletModel::Type::nonlinear_network:
                ++row.n_coronary;
                break;
            }
          if (!o.not_analysed.empty())
            {
              ++row.n_not_analysed;
              continue;
            }
          row.tau_min = std::min(row.tau_min, o.tau_over_T);
          row.tau_max = std::max(row.tau_max, o.tau_over_T);
          if (o.cycles[last].asymptotic_error >= row.max_error)
            {
              row.max_error    = o.cycles[last].asymptotic_error;
              row.worst_outlet = o.name;
            }
        }
      row.tau_mean = a.mean_tau / T;
      row.periodic = row.max_error <= tolerance;
      row.cycles_needed =
        row.periodic ? 0. : row.tau_mean * std::log(row.max_error / tolerance);
      row.cycles_from_rest = -row.tau_mean * std::log(tolerance);
      return row;
    }
  } // namespace



  std::vector<CohortModel>
  analyse_cohort(const std::string &directory,
                 const double       tolerance,
                 std::ostream      &log)
  {
    namespace fs = std::filesystem;
    AssertThrow(fs::is_directory(directory),
                dealii::ExcMessage("The cohort directory " + directory +
                                   " does not exist."));
    const std::string        suffix = "_bc.json";
    std::vector<std::string> names;
    for (const auto &entry : fs::directory_iterator(directory))
      {
        const std::string file = entry.path().filename().string();
        if (file.size() > suffix.size() &&
            file.compare(file.size() - suffix.size(), suffix.size(), suffix) ==
              0)
          names.push_back(file.substr(0, file.size() - suffix.size()));
      }
    std::sort(names.begin(), names.end());
    AssertThrow(!names.empty(),
                dealii::ExcMessage(directory +
                                   " holds no <model>_bc.json files."));
    std::vector<CohortModel> cohort;
    for (const auto &name : names)
      {
        const std::string base = directory + "/" + name;
        cohort.push_back(
          analyse_model(name, base + suffix, base + "_caps.csv", tolerance));
        const auto &r = cohort.back();
        if (!r.error.empty())
          log << name << ": not analysed: " << r.error << '\n';
      }
    return cohort;
  }



  void
  write_cohort_csv(const std::vector<CohortModel> &cohort, std::ostream &out)
  {
    out << "model,category,period_s,samples,rcr_outlets,resistance_outlets,"
           "coronary_outlets,not_analysed_outlets,tau_over_T_min,"
           "tau_over_T_mean,tau_over_T_max,asymptotic_error_max,worst_outlet,"
           "periodic,cycles_needed,cycles_from_rest,error\n";
    for (const auto &r : cohort)
      {
        out << quoted(r.model) << ',' << quoted(r.category) << ','
            << format_number(r.period) << ',' << r.n_samples << ',' << r.n_rcr
            << ',' << r.n_resistance << ',' << r.n_coronary << ','
            << r.n_not_analysed << ',';
        if (r.error.empty())
          out << format_number(r.tau_min) << ',' << format_number(r.tau_mean)
              << ',' << format_number(r.tau_max) << ','
              << format_number(r.max_error) << ',' << quoted(r.worst_outlet)
              << ',' << (r.periodic ? "yes" : "no") << ','
              << format_number(r.cycles_needed) << ','
              << format_number(r.cycles_from_rest) << ",\n";
        else
          out << ",,,,,,,," << quoted(r.error) << '\n';
      }
  }



  void
  write_cohort_outlets_csv(const std::vector<CohortModel> &cohort,
                           std::ostream                   &out)
  {
    out << "model,outlet,type,tau_over_T,tau_fast_over_T,total_resistance,"
           "distal_pressure,mean_flow,mean_pressure,mean_pressure_periodic,"
           "asymptotic_error,pointwise_error,not_analysed\n";
    for (const auto &r : cohort)
      if (r.error.empty())
        for (const auto &o : r.analysis.outlets)
          {
            const auto  &m   = o.cycles.back();
            const auto   tau = o.model.time_constants();
            const double T   = r.analysis.period;
            out << quoted(r.model) << ',' << quoted(o.name) << ','
                << o.model.type_name() << ',' << format_number(o.tau_over_T)
                << ','
                << (tau.size() > 1 ? format_number(tau.back() / T) :
                                     std::string())
                << ',' << format_number(o.model.total_resistance()) << ','
                << format_number(o.model.distal_pressure()) << ','
                << format_number(m.mean_flow) << ','
                << format_number(m.mean_pressure) << ','
                << format_number(m.mean_pressure_periodic) << ','
                << format_number(m.asymptotic_error) << ','
                << format_number(m.pointwise_error) << ','
                << quoted(o.not_analysed) << '\n';
          }
  }



  void
  print_cohort_summary(const std::vector<CohortModel> &cohort,
                       const double                    tolerance,
                       std::ostream                   &out)
  {
    struct Group
    {
      unsigned int models = 0, periodic = 0;
      double tau_lo = std::numeric_limits<double>::infinity(), tau_hi = 0.,
             worst = 0.;
      std::string worst_model;
    };
    std::map<std::string, Group> groups;
    Group                        all;
    unsigned int                 failed = 0, outlets = 0, not_analysed = 0;
    std::vector<double>          from_rest;
    for (const auto &r : cohort)
      {
        if (!r.error.empty())
          {
            ++failed;
            continue;
          }
        outlets += r.analysis.outlets.size();
        not_analysed += r.n_not_analysed;
        from_rest.push_back(r.cycles_from_rest);
        for (Group *g : {&groups[r.category], &all})
          {
            ++g->models;
            g->periodic += r.periodic ? 1 : 0;
            g->tau_lo = std::min(g->tau_lo, r.tau_mean);
            g->tau_hi = std::max(g->tau_hi, r.tau_mean);
            if (r.max_error >= g->worst)
              {
                g->worst       = r.max_error;
                g->worst_model = r.model;
              }
          }
      }
    out << cohort.size() << " models (" << failed << " not analysed), "
        << outlets << " outlets (" << not_analysed
        << " not analysed); periodic: asymptotic error <= " << std::fixed
        << std::setprecision(2) << 100. * tolerance << " % at every outlet\n";
    out << std::left << std::setw(26) << "category" << std::right
        << std::setw(7) << "models" << std::setw(10) << "periodic"
        << std::setw(18) << "mean tau/T range" << std::setw(11) << "worst"
        << "  of\n";
    auto line = [&](const std::string &name, const Group &g) {
      out << std::left << std::setw(26) << name << std::right << std::setw(7)
          << g.models << std::setw(10) << g.periodic << std::setw(10)
          << std::setprecision(3) << g.tau_lo << " - " << std::setw(6)
          << g.tau_hi << std::setw(8) << std::setprecision(2) << 100. * g.worst
          << " %  " << g.worst_model << '\n';
    };
    for (const auto &[name, g] : groups)
      line(name.empty() ? "(no category)" : name, g);
    line("all", all);
    if (!from_rest.empty())
      {
        std::sort(from_rest.begin(), from_rest.end());
        const auto count = [&](const double n) {
          return std::count_if(from_rest.begin(),
                               from_rest.end(),
                               [n](const double x) { return x > n; });
        };
        out << "cycles from rest to " << std::setprecision(2)
            << 100. * tolerance << " %, -(mean tau/T) ln(tol): median "
            << std::setprecision(1) << from_rest[from_rest.size() / 2]
            << ", largest " << from_rest.back()
            << "; more than 3: " << count(3.)
            << " models, more than 5: " << count(5.)
            << ", more than 10: " << count(10.) << '\n';
      }
    out << std::defaultfloat;
  }
} // namespace kessel::periodicity
