#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <kessel/apps/commands.h>
#include <kessel/apps/pipeline.h>
#include <kessel/apps/pipeline_stages.h>
#include <kessel/apps/run.h>
#include <kessel/apps/threed_run.h>
#include <kessel/base/atomic_file.h>
#include <kessel/base/checkpoint_file.h>
#include <kessel/base/mpi_session.h>
#include <kessel/base/run_info.h>
#include <kessel/initial/oned_start.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <sstream>

namespace kessel::apps
{
  namespace
  {
    /// The starts `compare` runs in turn, and the other valid starts.
    const std::vector<std::string> compared_starts = {"zero",
                                                      "steady",
                                                      "1d",
                                                      "1d+stokes",
                                                      "1d+calibrated",
                                                      "zero+newton",
                                                      "steady+newton",
                                                      "1d+newton"};
    const std::vector<std::string> other_starts    = {
         "1d+stokes+calibrated",
         "1d+stokes+newton",
         "1d+calibrated+newton",
         "1d+stokes+calibrated+newton"};
  } // namespace



  void
  declare_pipeline_parameters(dealii::ParameterHandler &prm)
  {
    std::string starts;
    for (const auto *list : {&compared_starts, &other_starts})
      for (const auto &start : *list)
        starts += start + "|";
    prm.enter_subsection("Pipeline");
    prm.declare_entry(
      "Initial condition",
      "1d+calibrated",
      dealii::Patterns::Selection(starts + "compare"),
      "The 3D run's start (see Navier-Stokes / Initial "
      "condition; 1d: the mapped 1D velocity as it is, "
      "+stokes: made divergence free by the Stokes "
      "projection; +calibrated: capacitors charged for the "
      "3D model's flow from a steady 3D solve and the rigid "
      "vessel network (Pressure calibration = steady; the "
      "default: periodic by pressure after one cycle on the "
      "SimVascular demo aorta, where 1d needs three); +newton: "
      "with the surrogate-Newton outlet state acceleration), or "
      "compare: zero, steady, 1d, 1d+stokes, 1d+calibrated "
      "and zero, steady and 1d +newton in turn on the same "
      "mesh, with report/convergence.csv.");
    prm.declare_entry("Plots",
                      "true",
                      dealii::Patterns::Bool(),
                      "Write PNG plots into report/ (python3 with "
                      "matplotlib; skipped with a warning without it).");
    prm.leave_subsection();
  }



  namespace
  {
    /// 1-based count of cycles up to the first whose value is <= @p tol;
    /// -1 if none.
    int
    cycles_to(const std::vector<double> &errors, const double tol)
    {
      for (std::size_t n = 0; n < errors.size(); ++n)
        if (errors[n] <= tol)
          return n + 1;
      return -1;
    }

    std::string
    count_or_dash(const int n)
    {
      return n < 0 ? std::string("-") : std::to_string(n);
    }
  } // namespace



  namespace
  {
    struct Result
    {
      std::string           condition;
      ThreeDRun::Statistics statistics;
      double                wall = 0.;
    };

    /// What `--resume` does with one start.
    enum class ResumeAction
    {
      /// Run it from the start (no record, other parameters, outputs lost).
      anew,
      /// Finished with intact outputs: its record fills @p result.
      skip,
      /// The 3D run continues from its newest checkpoint.
      checkpoint,
      /// No 3D checkpoint yet: the 1D stage's record or checkpoint is used.
      stages
    };

    /// Decides on rank 0 from the start's stage.json, outputs and
    /// checkpoints in @p directory, says why on @p print; collective.
    ResumeAction
    resume_action(const std::string &directory,
                  const std::string &parameters,
                  Result            &result,
                  std::ostream      &print)
    {
      int action = static_cast<int>(ResumeAction::anew);
      base::on_root(MPI_COMM_WORLD, [&]() {
        std::string reason;
        const auto  record = read_stage_record(directory, reason);
        print << "=== resume: ";
        if (!record)
          print << reason << ": this start runs from the beginning ===\n";
        else if (record->parameters != parameters)
          print << "the parameters of " << directory
                << " changed since its run: it runs anew ===\n";
        else if (record->done)
          {
            const std::string changed =
              changed_stage_outputs(directory, *record);
            if (changed.empty())
              {
                action            = static_cast<int>(ResumeAction::skip);
                result.statistics = record->statistics;
                result.wall       = record->wall;
                print << directory
                      << " finished and its outputs are intact: not "
                         "recomputed ===\n";
              }
            else
              print << directory << " finished, but " << changed
                    << " since: it runs anew ===\n";
          }
        else if (base::count_readable_checkpoint_files(directory) > 0)
          {
            action = static_cast<int>(ResumeAction::checkpoint);
            print << directory
                  << " was interrupted: its 3D run continues from its "
                     "newest checkpoint ===\n";
          }
        else
          {
            action = static_cast<int>(ResumeAction::stages);
            print << directory
                  << " was interrupted before its first 3D checkpoint: "
                     "a finished or checkpointed 1D stage is reused ===\n";
          }
      });
      return static_cast<ResumeAction>(
        dealii::Utilities::MPI::broadcast(MPI_COMM_WORLD, action, 0));
    }

    int
    run_pipeline(const std::vector<std::string> &arguments, std::ostream &log);
    int
    run_map(const std::vector<std::string> &arguments, std::ostream &log);
  } // namespace



  int
  pipeline_command(const std::vector<std::string> &arguments, std::ostream &log)
  {
    AssertThrow(!arguments.empty(),
                dealii::ExcMessage("usage: kessel pipeline FILE.prm "
                                   "[--initial-condition "
                                   "zero|steady|1d[+stokes][+calibrated]"
                                   "[+newton]|compare]"));
    return base::in_context_of(arguments[0],
                               [&]() { return run_pipeline(arguments, log); });
  }



  int
  map_command(const std::vector<std::string> &arguments, std::ostream &log)
  {
    AssertThrow(arguments.size() == 1,
                dealii::ExcMessage("usage: kessel map FILE.prm"));
    return base::in_context_of(arguments[0],
                               [&]() { return run_map(arguments, log); });
  }



  namespace
  {
    int
    run_pipeline(const std::vector<std::string> &arguments, std::ostream &log)
    {
      AssertThrow(!arguments.empty(),
                  dealii::ExcMessage("usage: kessel pipeline FILE.prm "
                                     "[--initial-condition "
                                     "zero|steady|1d[+stokes][+calibrated]"
                                     "[+newton]|compare]"));
      const Arguments a = parse_arguments(arguments, "pipeline");
      AssertThrow(a.positional.size() == 1,
                  dealii::ExcMessage("usage: kessel pipeline FILE.prm "
                                     "[--initial-condition START] (kessel "
                                     "pipeline --help)"));
      const std::string        filename = a.positional[0];
      std::string              choice   = a.get("--initial-condition");
      const bool               resume   = a.has("--resume");
      dealii::ParameterHandler prm;
      read_parameter_file(filename, prm);
      prm.enter_subsection("Pipeline");
      if (choice.empty())
        choice = prm.get("Initial condition");
      const bool plots = prm.get_bool("Plots");
      prm.leave_subsection();
      AssertThrow(
        choice == "compare" ||
          std::find(compared_starts.begin(), compared_starts.end(), choice) !=
            compared_starts.end() ||
          std::find(other_starts.begin(), other_starts.end(), choice) !=
            other_starts.end(),
        dealii::ExcMessage(
          "kessel pipeline: the initial condition '" + choice +
          "' is not zero, steady, 1d (1d optionally +stokes, "
          "then optionally +calibrated; each optionally +newton) "
          "or compare."));
      AssertThrow(prm.get("Model") == "navier-stokes",
                  dealii::ExcMessage("kessel pipeline: " + filename +
                                     " must set Model = navier-stokes."));

      ThreeDRun run;
      run.parse_parameters(prm, base::directory_of(filename));
      AssertThrow(run.closed_loop_file.empty(),
                  dealii::ExcMessage(
                    "kessel pipeline: " + filename +
                    " puts the 3D model inside a closed loop (Navier-Stokes "
                    "/ Closed loop), which has no inflow for the steady and "
                    "1d starts nor outlets for the pipeline's report. Run it "
                    "with `kessel run " +
                    filename +
                    "` (Run until periodic = true, Outlet state acceleration "
                    "= surrogate-newton: periodic by the loop's limit "
                    "cycle)."));
      run.until_periodic                            = true;
      const std::string              base_directory = run.output_directory;
      const std::vector<std::string> conditions =
        choice == "compare" ? compared_starts :
                              std::vector<std::string>{choice};

      const auto mpi = base::initialise_mpi();
      const bool root =
        dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
      std::ofstream devnull;
      std::ostream &print = root ? log : devnull;

      // Its results and report must be writable before any stage runs.
      base::on_root(MPI_COMM_WORLD, [&]() {
        base::prepare_output_directory(base_directory + "/report");
      });
      std::vector<Result> results;
      dealii::Timer       total;
      for (const auto &condition : conditions)
        {
          const std::size_t index    = &condition - conditions.data();
          ThreeDRun         this_run = run;
          const std::size_t plus     = condition.find('+');
          this_run.initial_condition = condition.substr(0, plus);
          const auto has             = [&](const std::string &option) {
            return condition.find("+" + option) != std::string::npos;
          };
          this_run.outlet_acceleration =
            has("newton") ? "surrogate-newton" : "none";
          this_run.projection  = has("stokes") ? "stokes" : "none";
          this_run.calibration = has("calibrated") ? "steady" : "none";
          print << "=== kessel pipeline, start " << index + 1 << " of "
                << conditions.size() << ": 3D run from the " << condition
                << " initial condition (" << base_directory << "/" << condition
                << "); stages: mesh, "
                << (this_run.initial_condition == "1d" ?
                      std::string(this_run.calibration == "steady" ?
                                    "steady solve for the calibration, " :
                                    "") +
                        "centreline, 1D model, periodic 1D, map, " +
                        (this_run.projection == "stokes" ?
                           "Stokes projection, " :
                           "") :
                    this_run.initial_condition == "steady" ? "steady solve, " :
                                                             "")
                << "3D until periodic ===\n";
          this_run.output_directory = base_directory + "/" + condition;
          // This start's parameters as the run sees them.
          prm.enter_subsection("Navier-Stokes");
          prm.set("Run until periodic", true);
          prm.set("Outlet state acceleration", this_run.outlet_acceleration);
          prm.enter_subsection("Initial condition");
          prm.set("Type", this_run.initial_condition);
          prm.set("Projection", this_run.projection);
          prm.set("Pressure calibration", this_run.calibration);
          prm.leave_subsection();
          prm.leave_subsection();
          prm.enter_subsection("Pipeline");
          prm.set("Initial condition", condition);
          prm.leave_subsection();
          this_run.parameter_file  = filename;
          this_run.used_parameters = base::parameter_text(prm);
          // One mesh for all starts and resumes (made by the first).
          this_run.mesh.cache_file = base_directory + "/mesh/mesh.bin";
          this_run.mesh.cache_parameters =
            mesh_parameter_text(this_run.used_parameters);
          Result result;
          result.condition = condition;
          StageRecord record;
          record.condition  = condition;
          record.parameters = base::fingerprint(this_run.used_parameters);
          // --resume: what this start has done already (decided on rank 0).
          const ResumeAction action = resume ?
                                        resume_action(this_run.output_directory,
                                                      record.parameters,
                                                      result,
                                                      print) :
                                        ResumeAction::anew;
          if (action == ResumeAction::skip)
            {
              results.push_back(std::move(result));
              continue;
            }
          this_run.resume        = action == ResumeAction::checkpoint;
          this_run.resume_stages = action == ResumeAction::stages;
          base::on_root(MPI_COMM_WORLD, [&]() {
            write_stage_record(this_run.output_directory, record);
          });
          dealii::Timer timer;
          const int     code = this_run.run(print, &result.statistics);
          if (code == 3)
            {
              // SIGTERM/SIGINT: the 3D run wrote its checkpoint.
              print << "=== kessel pipeline interrupted in the " << condition
                    << " start: continue with `kessel pipeline " << filename
                    << " --resume` ===\n";
              return 3;
            }
          AssertThrow(code == 0,
                      dealii::ExcMessage("kessel pipeline: the " + condition +
                                         " run failed."));
          result.wall = timer.wall_time();
          base::on_root(MPI_COMM_WORLD, [&]() {
            record.done       = true;
            record.wall       = result.wall;
            record.statistics = result.statistics;
            write_stage_record(this_run.output_directory, record);
          });
          // The starts left, at the mean wall time of those done.
          const std::size_t left = conditions.size() - index - 1;
          print << "=== " << condition << ": "
                << (result.statistics.periodic ? "periodic" : "NOT periodic")
                << " after " << result.statistics.cycles << " cycles, "
                << std::fixed << std::setprecision(1) << result.wall
                << " s (elapsed " << total.wall_time() << " s"
                << (left == 0 ? std::string() :
                                "; " + std::to_string(left) + " start" +
                                  (left == 1 ? "" : "s") + " left, about " +
                                  std::to_string(static_cast<long>(
                                    total.wall_time() / (index + 1) * left)) +
                                  " s")
                << ") ===\n"
                << std::defaultfloat;
          results.push_back(std::move(result));
        }

      if (!root)
        return 0;
      const std::string report = base_directory + "/report";
      std::filesystem::create_directories(report);
      const double tolerance = run.periodicity_tolerance;
      {
        base::AtomicFile file(report + "/convergence.csv");
        file.stream()
          << "initial_condition,cycles_pressure,cycles_flow,wall_time_s\n";
        for (const auto &r : results)
          file.stream() << r.condition << ','
                        << cycles_to(r.statistics.asymptotic_error, tolerance)
                        << ',' << cycles_to(r.statistics.flow_error, tolerance)
                        << ',' << std::fixed << std::setprecision(2) << r.wall
                        << std::defaultfloat << '\n';
        file.commit();
      }
      {
        base::AtomicFile file(report + "/cycles.csv");
        file.stream() << "initial_condition,cycle,outlet,mean_pressure,"
                         "asymptotic_error\n"
                      << std::setprecision(10);
        for (const auto &r : results)
          for (std::size_t k = 0; k < r.statistics.outlets.size(); ++k)
            for (std::size_t n = 0; n < r.statistics.mean_pressure[k].size();
                 ++n)
              file.stream()
                << r.condition << ',' << n << ',' << r.statistics.outlets[k]
                << ',' << r.statistics.mean_pressure[k][n] << ','
                << r.statistics.outlet_error[k][n] << '\n';
        file.commit();
      }
      {
        base::AtomicFile file(report + "/stages.csv");
        file.stream() << "initial_condition,stage,wall_time_s\n"
                      << std::fixed << std::setprecision(2);
        for (const auto &r : results)
          file.stream() << r.condition << ",mesh," << r.statistics.mesh_seconds
                        << '\n'
                        << r.condition << ",initial condition,"
                        << r.statistics.initial_seconds << '\n'
                        << r.condition << ",3D until periodic,"
                        << r.statistics.solve_seconds << '\n';
        file.commit();
      }
      std::ostringstream summary;
      summary << "# Kessel pipeline: " << filename << "\n\n"
              << "Cycles to the periodic state (asymptotic error and flow "
                 "cyclic error <= "
              << tolerance * 100. << " %):\n\n"
              << "| initial condition | cycles (pressure) | cycles (flow) | "
                 "mesh (s) | initial condition (s) | 3D (s) | total (s) |\n"
              << "|---|---|---|---|---|---|---|\n"
              << std::fixed << std::setprecision(1);
      for (const auto &r : results)
        summary << "| " << r.condition << " | "
                << count_or_dash(
                     cycles_to(r.statistics.asymptotic_error, tolerance))
                << " | "
                << count_or_dash(cycles_to(r.statistics.flow_error, tolerance))
                << " | " << r.statistics.mesh_seconds << " | "
                << r.statistics.initial_seconds << " | "
                << r.statistics.solve_seconds << " | " << r.wall << " |\n";
      summary << "\nFields (ParaView): ";
      for (const auto &r : results)
        summary << "`" << r.condition << "/solution.pvd` ";
      summary << "\n";
      {
        base::AtomicFile file(report + "/summary.md");
        file.stream() << summary.str();
        file.commit();
      }
      print << summary.str();

      if (plots)
        {
          const std::string script =
            std::string(KESSEL_SOURCE_DIR) + "/contrib/plot_pipeline.py";
          const std::string command =
            "/usr/bin/python3 '" + script + "' '" + report + "'";
          if (std::system(command.c_str()) == 0)
            print << "Plots: " << report << "/asymptotic_error.png, " << report
                  << "/outlet_pressures.png\n";
          else
            print
              << "Warning: plotting failed (" << command
              << "; needs python3-matplotlib); the CSV files are complete\n";
        }
      print << "Report in " << report << " (" << std::fixed
            << std::setprecision(1) << total.wall_time() << " s in total)\n";
      return 0;
    }



    int
    run_map(const std::vector<std::string> &arguments, std::ostream &log)
    {
      AssertThrow(arguments.size() == 1,
                  dealii::ExcMessage("usage: kessel map FILE.prm"));
      dealii::ParameterHandler prm;
      read_parameter_file(arguments[0], prm);
      ThreeDRun run;
      run.parse_parameters(prm, base::directory_of(arguments[0]));
      const auto mpi = base::initialise_mpi();
      AssertThrow(dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_SELF) == 1,
                  dealii::ExcMessage("kessel map runs on one rank."));
      dealii::Timer timer;
      const auto    mesh = threed::make_flow_mesh(run.mesh, MPI_COMM_SELF);
      for (const auto &warning : mesh.warnings)
        log << warning << '\n';
      log << "Mesh: " << mesh.serial.n_cells() << " cells, "
          << mesh.serial.points.size() << " nodes (" << std::fixed
          << std::setprecision(2) << timer.wall_time() << " s)\n"
          << std::defaultfloat;
      const auto start =
        initial::compute_oned_start(mesh.serial,
                                    run.initial_centerline(log, &mesh.serial),
                                    run.oned_start_options(mesh.serial),
                                    log);
      log << "Capacitor pressures from the 1D outlets (dyn/cm^2):";
      for (const auto &[name, p] : start.capacitor_pressures)
        log << ' ' << name << ' ' << p;
      log << "\nWritten: " << run.output_directory << "/initial/map.vtu\n";
      return 0;
    }
  } // namespace
} // namespace kessel::apps
