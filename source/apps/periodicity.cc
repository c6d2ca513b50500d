#include <deal.II/base/exceptions.h>

#include <kessel/apps/commands.h>
#include <kessel/apps/periodicity.h>
#include <kessel/base/atomic_file.h>
#include <kessel/periodicity/cohort.h>
#include <kessel/periodicity/outlet_models.h>
#include <kessel/periodicity/report.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <sstream>

#ifndef KESSEL_SOURCE_DIR
#  define KESSEL_SOURCE_DIR "."
#endif

namespace kessel::apps
{
  namespace
  {
    using periodicity::format_number;

    const char *usage =
      "usage: kessel periodicity RESULTS.csv BC.json [--tolerance 0.01] "
      "[--output DIR] [--plot] [--start T0] [--flow-sign out|in|auto]\n"
      "       kessel periodicity --cohort DIR [--tolerance 0.01] "
      "[--output DIR] [--plot]\n";
  } // namespace



  namespace
  {
    int
    cohort_command(const Arguments &a, std::ostream &log)
    {
      AssertThrow(a.positional.empty(), dealii::ExcMessage(usage));
      const double      tolerance = a.number("--tolerance", 0.01);
      const std::string output    = a.get("--output", ".");
      const auto        cohort =
        periodicity::analyse_cohort(a.get("--cohort"), tolerance, log);
      std::filesystem::create_directories(output);
      {
        base::AtomicFile file(output + "/cohort.csv");
        periodicity::write_cohort_csv(cohort, file.stream());
        file.commit();
      }
      {
        base::AtomicFile file(output + "/cohort_outlets.csv");
        periodicity::write_cohort_outlets_csv(cohort, file.stream());
        file.commit();
      }
      periodicity::print_cohort_summary(cohort, tolerance, log);
      log << "wrote cohort.csv and cohort_outlets.csv\n";
      if (a.has("--plot"))
        {
          const std::string script =
            std::string(KESSEL_SOURCE_DIR) + "/contrib/plot_cohort.py";
          const std::string command = "/usr/bin/python3 '" + script + "' '" +
                                      output + "' " + format_number(tolerance);
          AssertThrow(std::system(command.c_str()) == 0,
                      dealii::ExcMessage("Plotting failed: " + command +
                                         " (needs python3-matplotlib)."));
          log << "wrote cohort_time_constants.png, cohort_errors.png and "
                 "cohort_cycles.png\n";
        }
      return 0;
    }
  } // namespace



  int
  periodicity_command(const std::vector<std::string> &arguments,
                      std::ostream                   &log)
  {
    const Arguments a = parse_arguments(arguments, "periodicity");
    if (a.has("--cohort"))
      return cohort_command(a, log);
    const auto &files = a.positional;
    AssertThrow(files.size() == 2, dealii::ExcMessage(usage));
    const double      tolerance = a.number("--tolerance", 0.01);
    const std::string output    = a.get("--output", ".");
    const bool        plot      = a.has("--plot");
    const double      t_start   = a.number("--start", std::nan(""));

    const std::string sign_name = a.get("--flow-sign", "auto");
    AssertThrow(sign_name == "auto" || sign_name == "out" || sign_name == "in",
                dealii::ExcMessage("--flow-sign is out, in or auto, not '" +
                                   sign_name + "'."));
    const auto sign = sign_name == "out" ? periodicity::FlowSign::out_of_model :
                      sign_name == "in"  ? periodicity::FlowSign::into_model :
                                           periodicity::FlowSign::detect;
    const auto models   = periodicity::read_outlet_models(files[1]);
    const auto analysis = periodicity::analyse_files(
      files[0], models, files[1], tolerance, t_start, sign);

    std::filesystem::create_directories(output);
    {
      base::AtomicFile file(output + "/periodicity.csv");
      periodicity::write_periodicity_csv(analysis, file.stream());
      file.commit();
    }
    {
      // The last cycle against its periodic state, for plots.
      base::AtomicFile file(output + "/periodic_pressure.csv");
      auto            &out = file.stream();
      out << "time";
      for (const auto &o : analysis.outlets)
        out << ",p_" << o.name << ",p_" << o.name << "_periodic";
      out << '\n';
      const auto &t = analysis.outlets.front().last_cycle_times;
      for (std::size_t i = 0; i < t.size(); ++i)
        {
          out << format_number(t[i], 12);
          for (const auto &o : analysis.outlets)
            out << ',' << format_number(o.last_cycle_pressure[i], 12) << ','
                << format_number(o.last_cycle_periodic_pressure[i], 12);
          out << '\n';
        }
      file.commit();
    }
    periodicity::print_periodicity_report(analysis, log);
    log << "wrote periodicity.csv and periodic_pressure.csv\n";

    if (plot)
      {
        const std::string script =
          std::string(KESSEL_SOURCE_DIR) + "/contrib/plot_periodicity.py";
        const std::string command =
          "/usr/bin/python3 '" + script + "' '" + output + "'";
        AssertThrow(std::system(command.c_str()) == 0,
                    dealii::ExcMessage("Plotting failed: " + command +
                                       " (needs python3-matplotlib)."));
        log << "wrote periodicity_errors.png and periodic_pressure.png\n";
      }
    return 0;
  }
} // namespace kessel::apps
