#include <deal.II/base/exceptions.h>
#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>

#include <kessel/apps/lumped_run.h>
#include <kessel/base/atomic_file.h>
#include <kessel/base/checkpoint_file.h>
#include <kessel/base/run_info.h>
#include <kessel/base/table.h>
#include <kessel/lumped/output.h>
#include <kessel/lumped/simulator.h>
#include <kessel/lumped/svzerod_reader.h>
#include <kessel/periodicity/closed_loop.h>
#include <kessel/periodicity/monitor.h>
#include <kessel/periodicity/report.h>

#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

namespace kessel::apps
{
  namespace
  {
    void
    print_summary(const lumped::Model   &model,
                  const lumped::Results &results,
                  std::ostream          &log)
    {
      std::ostringstream s;
      s << "0D model: " << model.network.blocks().size() << " blocks ("
        << model.vessels.size() << " vessels, " << model.boundaries.size()
        << " boundary conditions), " << model.network.n_unknowns()
        << " unknowns\n";
      s << "  cardiac period " << model.period << " s, " << results.n_cycles
        << " cycles of "
        << model.parameters.number_of_time_pts_per_cardiac_cycle - 1
        << " steps (dt = " << results.time_step << " s)"
        << (model.parameters.steady_initial ? ", steady start" : "") << '\n';
      s << "  Newton iterations per step: at most "
        << results.max_newton_iterations << ", " << std::fixed
        << std::setprecision(2)
        << static_cast<double>(results.total_newton_iterations) /
             std::max(1u, results.n_time_steps)
        << " on average\n";
      log << s.str();
    }

    /// What a 0D run needs to continue: the simulator's snapshot and the
    /// samples its periodicity monitor saw.
    struct Checkpoint
    {
      lumped::Snapshot                 snapshot;
      std::vector<double>              times;
      std::vector<std::vector<double>> flows, pressures;
      std::vector<std::string>         outlets;

      template <class Archive>
      void
      serialize(Archive &archive, const unsigned int)
      {
        auto    &r = snapshot.results;
        auto    &c = snapshot.cycle;
        archive &snapshot.step &snapshot.state.y &snapshot.state.ydot &r
          .times &r.y &r.ydot &r.n_time_steps &r.total_newton_iterations &r
          .max_newton_iterations &c.times &c.y &c.ydot &snapshot
          .counter &times &flows &pressures            &outlets;
      }
    };

    /**
     * Runs @p model; with a positive @p tolerance cycle by cycle (at most
     * @p maximum_cycles) until a periodicity::Monitor on its RCR outlets
     * says every outlet is periodic, reporting that to @p log. With a
     * @p checkpoint_directory, checkpoints go there (the newest two kept)
     * at every cycle end of a run until periodic and, in any run, whenever
     * @p checkpoint_minutes of wall time have passed since the start or the
     * last one; @p resume continues from the newest one.
     */
    lumped::Results
    run_model(lumped::Model                          &model,
              const lumped::StartDerivative           start,
              const double                            tolerance,
              const unsigned int                      maximum_cycles,
              std::ostream                           &log,
              std::unique_ptr<periodicity::Analysis> &analysis,
              const std::string                      &checkpoint_directory = "",
              const bool                              resume = false,
              const double                            checkpoint_minutes = 0.)
    {
      AssertThrow(!resume || !checkpoint_directory.empty(),
                  dealii::ExcMessage(
                    "Resume: 0D runs write checkpoints only into an output "
                    "directory (--output DIR or a parameter file)."));
      const bool until_periodic = tolerance > 0.;
      if (!until_periodic && checkpoint_directory.empty())
        return lumped::simulate(model, start);

      std::vector<periodicity::Monitor::Outlet> outlets;
      std::vector<unsigned int>                 connections;
      std::vector<std::string>                  names;
      for (const auto &b : model.boundaries)
        if (b.rcr)
          {
            outlets.push_back({b.name, *b.rcr});
            connections.push_back(b.connection);
            names.push_back(b.name);
          }
      std::optional<periodicity::Monitor> monitor;
      // A closed loop has no outlet with a prescribed inflow: its periodic
      // state is the whole loop's limit cycle.
      std::optional<periodicity::ClosedLoopMonitor> loop;
      if (until_periodic)
        {
          if (lumped::is_closed_loop(model))
            loop.emplace(model, tolerance);
          else
            monitor.emplace(outlets, model.period, tolerance);
          model.parameters.number_of_cardiac_cycles = maximum_cycles;
          model.parameters.use_cycle_to_cycle_error = false;
        }
      const auto         &net = model.network;
      std::vector<double> flows(outlets.size()), pressures(outlets.size());
      // Every sample the monitor saw, for the checkpoints.
      Checkpoint seen;
      seen.outlets   = names;
      const auto add = [&](const double               t,
                           const std::vector<double> &q,
                           const std::vector<double> &p) {
        if (!monitor)
          return;
        monitor->add_sample(t, q, p);
        if (!checkpoint_directory.empty())
          {
            seen.times.push_back(t);
            seen.flows.push_back(q);
            seen.pressures.push_back(p);
          }
      };

      std::unique_ptr<Checkpoint> resumed;
      if (resume)
        {
          resumed         = std::make_unique<Checkpoint>();
          const auto file = base::read_latest_checkpoint_file(
            checkpoint_directory,
            [&](const std::string &data) {
              base::deserialise(data, *resumed);
              AssertThrow(resumed->outlets == names &&
                            resumed->snapshot.state.y.size() ==
                              net.n_unknowns(),
                          dealii::ExcMessage("a checkpoint of another model"));
            },
            log);
          for (std::size_t k = 0; k < resumed->times.size(); ++k)
            add(resumed->times[k], resumed->flows[k], resumed->pressures[k]);
          log << "Resuming from " << file << ": step " << resumed->snapshot.step
              << ", t = "
              << resumed->snapshot.step * model.period /
                   (model.parameters.number_of_time_pts_per_cardiac_cycle - 1)
              << " s\n";
        }
      else if (!checkpoint_directory.empty())
        if (const unsigned int n =
              base::remove_checkpoint_files(checkpoint_directory))
          log << "Removed " << n << " checkpoint" << (n == 1 ? "" : "s")
              << " of an earlier run in " << checkpoint_directory << '\n';
      dealii::Timer since_checkpoint;
      const auto    checkpoint = [&](const lumped::Snapshot &snapshot) {
        since_checkpoint.restart();
        seen.snapshot = snapshot;
        base::write_checkpoint_file(checkpoint_directory,
                                    snapshot.step,
                                    base::serialise(seen),
                                    2);
      };
      // At every cycle end of a run until periodic, and by wall time.
      const auto due = [&](const bool cycle_end) {
        return (until_periodic && cycle_end) ||
               (checkpoint_minutes > 0. &&
                since_checkpoint.wall_time() >= 60. * checkpoint_minutes);
      };

      auto results = lumped::simulate(
        model,
        start,
        until_periodic ?
          std::function<bool(unsigned int, const lumped::State &)>(
            [&](unsigned int, const lumped::State &state) {
              if (!loop)
                return !monitor->cycle_completed();
              const bool periodic = loop->cycle_completed(state);
              if (!loop->last_failure().empty())
                log << "The shooting of the closed loop did not converge ("
                    << loop->last_failure()
                    << "); the cycle is not measured, the next one shoots "
                       "again\n";
              return !periodic;
            }) :
          std::function<bool(unsigned int, const lumped::State &)>(),
        [&](const double t, const lumped::State &state) {
          if (loop)
            loop->add_state(state);
          if (!monitor)
            return;
          for (std::size_t i = 0; i < connections.size(); ++i)
            {
              flows[i]     = state.y[net.flow_index(connections[i])];
              pressures[i] = state.y[net.pressure_index(connections[i])];
            }
          add(t, flows, pressures);
        },
        checkpoint_directory.empty() ?
          std::function<void(const lumped::Snapshot &)>() :
          checkpoint,
        resumed ? &resumed->snapshot : nullptr,
        due);
      if (loop)
        {
          loop->print_report(log);
          if (!checkpoint_directory.empty())
            {
              base::AtomicFile file(checkpoint_directory +
                                    "/closed_loop_periodicity.csv");
              loop->write_csv(file.stream());
              file.commit();
            }
          if (loop->converged())
            log << "Periodic after " << results.n_cycles
                << " cardiac cycles (distance to the limit cycle <= "
                << tolerance << ")\n";
          else
            log << "Not periodic after the maximum of " << maximum_cycles
                << " cardiac cycles\n";
          return results;
        }
      if (!monitor)
        return results;
      analysis = std::make_unique<periodicity::Analysis>(monitor->analysis());
      periodicity::print_periodicity_report(*analysis, log);
      if (analysis->converged)
        log << "Periodic after " << results.n_cycles << " cardiac cycles\n";
      else
        log << "Not periodic after the maximum of " << maximum_cycles
            << " cardiac cycles\n";
      return results;
    }

    std::unique_ptr<lumped::Model>
    read_model(const std::string &input)
    {
      auto model = lumped::read_svzerod_json(input);
      for (const auto &w : model->warnings)
        std::cerr << "Warning: " << w << '\n';
      return model;
    }
  } // namespace



  void
  LumpedRun::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Lumped");
    prm.declare_entry("Input file",
                      "",
                      dealii::Patterns::FileName(),
                      "svZeroDSolver input (JSON) of the 0D network, relative "
                      "to this parameter file. All values in CGS units "
                      "(dyn s/cm^5, cm^5/dyn, cm^3/s, dyn/cm^2, s).");
    prm.declare_entry("Number of cardiac cycles",
                      "0",
                      dealii::Patterns::Integer(0),
                      "Cycles to run; 0 keeps number_of_cardiac_cycles of the "
                      "input file.");
    prm.declare_entry("Run until periodic",
                      "false",
                      dealii::Patterns::Bool(),
                      "Run cycle by cycle until every RCR outlet's asymptotic "
                      "error (and flow cyclic error) is below the periodicity "
                      "tolerance, instead of a fixed number of cycles. A "
                      "closed loop (no prescribed inflow) runs until its "
                      "distance to the loop's limit cycle (found by shooting "
                      "after the first cycle) is below the tolerance.");
    prm.declare_entry("Periodicity tolerance",
                      "0.01",
                      dealii::Patterns::Double(0., 1.),
                      "Tolerance of the periodicity criterion (a fraction, "
                      "0.01 = 1 %).");
    prm.declare_entry("Maximum number of cardiac cycles",
                      "500",
                      dealii::Patterns::Integer(1),
                      "Upper limit on the cycles of a run until periodic.");
    prm.declare_entry("Wall time between checkpoints",
                      "30",
                      dealii::Patterns::Double(0.),
                      "Write a checkpoint into the Output directory whenever "
                      "this many minutes [min] of wall time have passed since "
                      "the start or the last one (0: never by time; a run "
                      "until periodic also writes one at every cycle end); "
                      "runs shorter than that write none. `kessel run "
                      "FILE.prm --resume` continues from the newest.");
    prm.declare_entry("Consistent start",
                      "false",
                      dealii::Patterns::Bool(),
                      "Start from a state and derivative that satisfy the DAE "
                      "at t = 0 s instead of svZeroDSolver's (zero or "
                      "steady-start) derivative; removes the start-up error "
                      "of an inconsistent start.");
    prm.leave_subsection();

    prm.enter_subsection("Verification");
    prm.declare_entry("Reference file",
                      "",
                      dealii::Patterns::Anything(),
                      "Peer results to compare with (svZeroDSolver CSV or its "
                      "pandas JSON), relative to this parameter file; empty: "
                      "no comparison. Rows are matched by name and time.");
    prm.declare_entry("Columns",
                      "flow_in, flow_out, pressure_in, pressure_out",
                      dealii::Patterns::List(dealii::Patterns::Anything()),
                      "Columns to compare (flows in cm^3/s, pressures in "
                      "dyn/cm^2).");
    prm.declare_entry("Skip names",
                      "",
                      dealii::Patterns::List(dealii::Patterns::Anything()),
                      "Reference rows (by name) that are not compared, e.g. "
                      "quantities Kessel does not compute.");
    prm.declare_entry("Relative tolerance",
                      "1e-6",
                      dealii::Patterns::Double(0.),
                      "Largest accepted error per column (dimensionless), "
                      "measured by the Criterion.");
    prm.declare_entry(
      "Criterion",
      "column maximum",
      dealii::Patterns::Selection("column maximum|svZeroDSolver"),
      "How a column's error is measured: 'column maximum' is "
      "max_i |result - reference| / max_i |reference|; 'svZeroDSolver' is "
      "svZeroDSolver's own test criterion max_i |result - reference| / "
      "(1 + |reference|) (absolute and relative tolerance alike, values in "
      "CGS units).");
    prm.leave_subsection();
  }



  void
  LumpedRun::parse_parameters(dealii::ParameterHandler &prm,
                              const std::string        &base_directory)
  {
    output_directory = base::resolve_path(prm.get("Output directory"),
                                          std::filesystem::current_path());
    prm.enter_subsection("Lumped");
    input_file = base::resolve_path(prm.get("Input file"), base_directory);
    AssertThrow(!input_file.empty(),
                dealii::ExcMessage("subsection Lumped: set 'Input file' to "
                                   "an svZeroDSolver JSON file."));
    number_of_cycles         = prm.get_integer("Number of cardiac cycles");
    consistent_start         = prm.get_bool("Consistent start");
    until_periodic_tolerance = prm.get_bool("Run until periodic") ?
                                 prm.get_double("Periodicity tolerance") :
                                 0.;
    maximum_cycles     = prm.get_integer("Maximum number of cardiac cycles");
    checkpoint_minutes = prm.get_double("Wall time between checkpoints");
    prm.leave_subsection();

    prm.enter_subsection("Verification");
    reference_file =
      base::resolve_path(prm.get("Reference file"), base_directory);
    reference_columns =
      dealii::Utilities::split_string_list(prm.get("Columns"));
    reference_tolerance = prm.get_double("Relative tolerance");
    pointwise_criterion = prm.get("Criterion") == "svZeroDSolver";
    skipped_names = dealii::Utilities::split_string_list(prm.get("Skip names"));
    prm.leave_subsection();
  }



  int
  LumpedRun::run(std::ostream &log) const
  {
    base::print_run_header(1);
    auto model = read_model(input_file);
    if (number_of_cycles > 0)
      model->parameters.number_of_cardiac_cycles = number_of_cycles;
    // Read the reference before running, so that a bad reference stops the
    // run before it costs anything.
    base::Table reference;
    if (!reference_file.empty())
      reference =
        base::Table::read(reference_file).without_names(skipped_names);

    base::prepare_output_directory(output_directory);
    std::unique_ptr<periodicity::Analysis> analysis;
    const auto                             results =
      run_model(*model,
                consistent_start ? lumped::StartDerivative::consistent :
                                   lumped::StartDerivative::svzerod,
                until_periodic_tolerance,
                maximum_cycles,
                log,
                analysis,
                output_directory,
                resume,
                checkpoint_minutes);
    print_summary(*model, results, log);

    if (!used_parameters.empty())
      base::write_used_parameters(output_directory,
                                  used_parameters,
                                  parameter_file,
                                  1);
    std::ostringstream csv;
    {
      base::AtomicFile file(output_directory + "/zerod.csv");
      lumped::write_svzerod_csv(*model, results, csv);
      file.stream() << csv.str();
      file.commit();
    }
    {
      base::AtomicFile file(output_directory + "/outlets.csv");
      lumped::write_outlet_history(*model, results, file.stream());
      file.commit();
    }
    if (analysis)
      {
        base::AtomicFile file(output_directory + "/periodicity.csv");
        periodicity::write_periodicity_csv(*analysis, file.stream());
        file.commit();
      }
    log << "  wrote zerod.csv (svZeroDSolver layout), outlets.csv (outlet "
           "histories)"
        << (analysis ? ", periodicity.csv" : "") << '\n';

    if (reference_file.empty())
      return 0;
    std::istringstream in(csv.str());
    const auto         result      = base::Table::parse_csv(in, "result");
    const auto         comparisons = base::compare_tables(result,
                                                  reference,
                                                  reference_columns,
                                                  1e-6 * results.time_step);
    bool               pass        = true;
    log << "Comparison with "
        << std::filesystem::path(reference_file).filename().string() << " ("
        << reference.n_rows() << " rows):\n";
    for (const auto &c : comparisons)
      {
        const double error =
          pointwise_criterion ? c.pointwise_error : c.relative_error;
        const bool ok = error <= reference_tolerance;
        pass          = pass && ok;
        std::ostringstream e;
        e << std::scientific << std::setprecision(1) << error;
        log << "  " << std::left << std::setw(14) << c.column
            << (pointwise_criterion ? " max |difference| / (1 + |reference|) " :
                                      " max relative difference ")
            << e.str() << " <= " << reference_tolerance << ": "
            << (ok ? "PASS" : "FAIL") << '\n';
      }
    log << (pass ? "Verification passed\n" : "Verification FAILED\n");
    return pass ? 0 : 1;
  }



  int
  run_svzerod(const std::string &input,
              const std::string &output,
              std::ostream      &log,
              const double       until_periodic_tolerance,
              const unsigned int maximum_cycles,
              const std::string &output_directory,
              const bool         resume,
              const double       checkpoint_minutes)
  {
    if (!output_directory.empty())
      {
        AssertThrow(output.empty(),
                    dealii::ExcMessage("kessel run IN.json: give either "
                                       "OUT.csv or --output DIR."));
        LumpedRun run;
        run.input_file               = input;
        run.output_directory         = output_directory;
        run.until_periodic_tolerance = until_periodic_tolerance;
        run.maximum_cycles           = maximum_cycles;
        run.resume                   = resume;
        run.checkpoint_minutes       = checkpoint_minutes;
        return run.run(log);
      }
    AssertThrow(!resume,
                dealii::ExcMessage("--resume: a 0D run continues from the "
                                   "checkpoints of --output DIR."));
    auto                                   model = read_model(input);
    std::unique_ptr<periodicity::Analysis> analysis;
    // With the CSV on standard output, reports go to standard error.
    std::ostream &report  = (output.empty() || output == "-") ? std::cerr : log;
    const auto    results = run_model(*model,
                                   lumped::StartDerivative::svzerod,
                                   until_periodic_tolerance,
                                   maximum_cycles,
                                   report,
                                   analysis);
    if (output.empty() || output == "-")
      {
        lumped::write_svzerod_csv(*model, results, std::cout);
        return 0;
      }
    base::AtomicFile file(output);
    lumped::write_svzerod_csv(*model, results, file.stream());
    file.commit();
    print_summary(*model, results, log);
    log << "  wrote " << output << '\n';
    return 0;
  }
} // namespace kessel::apps
