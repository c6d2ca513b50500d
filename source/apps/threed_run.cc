#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>

#include <kessel/apps/closed_loop_watch.h>
#include <kessel/apps/periodic_watch.h>
#include <kessel/apps/threed_checkpoint.h>
#include <kessel/apps/threed_history.h>
#include <kessel/apps/threed_run.h>
#include <kessel/base/atomic_file.h>
#include <kessel/base/checkpoint_file.h>
#include <kessel/base/error_context.h>
#include <kessel/base/interrupt.h>
#include <kessel/base/mpi_session.h>
#include <kessel/base/run_info.h>
#include <kessel/base/text_file.h>
#include <kessel/coupling/linear_outlet.h>
#include <kessel/coupling/lumped_network.h>
#include <kessel/coupling/lumped_outlet.h>
#include <kessel/lumped/svzerod_reader.h>
#include <kessel/network/vessel_network.h>
#include <kessel/periodicity/outlet_model.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <optional>
#include <set>
#include <sstream>

namespace kessel::apps
{
  namespace
  {
    std::shared_ptr<coupling::OutletModel>
    outlet_model(const network::OutletCondition &c, const double period)
    {
      if (c.type == "RESISTANCE")
        return std::make_shared<coupling::ResistanceOutlet>(
          base::TimeSeries(c.values[0]), c.distal_pressure());
      if (c.type == "PRESSURE")
        return std::make_shared<coupling::PressureOutlet>(
          base::TimeSeries(c.values[0]));
      if (c.type == "LPN" && !c.linear_network(period))
        // Valves, stenosis terms: the network's own 0D blocks, at rest.
        return std::make_shared<coupling::LumpedOutlet>(
          lumped::read_svzerod_json(c.lpn_file), c.lpn_inlet);
      if (c.type == "CORONARY" || c.type == "LPN")
        {
          // Stepped exactly; every state starts at rest (Q = 0).
          const auto system =
            c.type == "LPN" ?
              c.network(period) :
              periodicity::OutletModel::make_coronary(c.coronary())
                .linear_system();
          return std::make_shared<coupling::LinearNetworkOutlet>(system);
        }
      // The capacitor starts at the distal pressure at t = 0.
      const auto rcr = c.rcr();
      return std::make_shared<coupling::RCROutlet>(rcr,
                                                   rcr.distal_pressure_at(0.));
    }
  } // namespace



  std::unique_ptr<ThreeDRun::Simulation>
  ThreeDRun::make_simulation(const MPI_Comm comm, std::ostream &log) const
  {
    auto          simulation = std::make_unique<Simulation>();
    dealii::Timer timer;
    simulation->mesh         = threed::make_flow_mesh(mesh, comm);
    simulation->mesh_seconds = timer.wall_time();
    for (const auto &warning : simulation->mesh.warnings)
      log << warning << '\n';
    if (!simulation->mesh.cache_note.empty())
      log << simulation->mesh.cache_note << '\n';
    const auto  &faces    = simulation->mesh.serial.faces;
    unsigned int inlet_id = dealii::numbers::invalid_unsigned_int;
    std::string  cap_list;
    std::map<std::string, unsigned int> cap_ids;
    for (const auto &[id, info] : faces)
      if (info.type == network::FaceType::cap)
        {
          cap_list += " " + info.name;
          cap_ids[info.name] = id;
          if (info.name == inlet_name)
            inlet_id = id;
        }
    AssertThrow(inlet_id != dealii::numbers::invalid_unsigned_int,
                dealii::ExcMessage(
                  "Navier-Stokes: the inlet '" + inlet_name +
                  "' is not a cap of the mesh (caps:" + cap_list + ")."));

    simulation->solver =
      std::make_unique<threed::NavierStokes>(simulation->mesh, flow, log);
    auto &solver         = *simulation->solver;
    simulation->inlet_id = inlet_id;

    // A closed loop: its network closes the caps mapped to it.
    std::set<unsigned int> closed;
    if (!closed_loop_file.empty())
      {
        std::vector<std::string>  blocks;
        std::vector<unsigned int> ids;
        for (const auto &[cap, block] : closed_loop_faces)
          {
            const auto c = cap_ids.find(cap);
            AssertThrow(c != cap_ids.end(),
                        dealii::ExcMessage(
                          "Navier-Stokes/Closed loop: '" + cap +
                          "' in Coupled faces is not a cap of the mesh (caps:" +
                          cap_list + ")."));
            blocks.push_back(block);
            ids.push_back(c->second);
            closed.insert(c->second);
          }
        auto model = lumped::read_svzerod_json(closed_loop_file);
        for (const auto &warning : model->warnings)
          log << "Closed loop: " << warning << '\n';
        simulation->network =
          std::make_shared<coupling::LumpedNetworkCoupling>(std::move(model),
                                                            blocks);
        solver.set_network(simulation->network, ids);
      }

    AssertThrow(!closed.count(inlet_id) || inflow_file.empty(),
                dealii::ExcMessage(
                  "Navier-Stokes: the inlet '" + inlet_name +
                  "' is a face of the Closed loop network, which drives it; "
                  "remove the Inflow File " +
                  inflow_file + "."));
    if (!closed.count(inlet_id))
      {
        const base::TimeSeries &table = inflow_table;
        // Outward-normal convention inside the solver: inflow is negative.
        std::vector<double> values = table.values();
        for (double &v : values)
          v = inflow_positive_into_model ? -v : v;
        const base::TimeSeries outward =
          table.is_constant() ?
            base::TimeSeries(values[0]) :
            base::TimeSeries(table.times(), values, inflow_file);
        const threed::FlowWaveform waveform(outward, fourier, fourier_modes);
        auto profile_function = std::make_shared<threed::InflowProfile>(
          simulation->mesh.serial,
          inlet_id,
          threed::profile_type_from_name(profile),
          waveform,
          flow.density,
          flow.viscosity);
        solver.set_inlet(inlet_id, profile_function);
        simulation->inflow = profile_function;
      }
    std::vector<std::string> outlet_caps;
    for (const auto &[id, info] : faces)
      if (info.type == network::FaceType::cap && id != inlet_id &&
          !closed.count(id))
        outlet_caps.push_back(info.name);
    network::check_outlet_conditions(outlet_conditions,
                                     outlet_caps,
                                     "the 3D mesh (inlet " + inlet_name + ")");
    for (const auto &[id, info] : faces)
      if (info.type == network::FaceType::cap && id != inlet_id &&
          !closed.count(id))
        {
          simulation->outlets[id] =
            outlet_model(outlet_conditions.at(info.name), period());
          solver.set_outlet(id, simulation->outlets[id]);
        }
    solver.setup();
    return simulation;
  }



  void
  ThreeDRun::write_outlet_bcs(const std::string                   &filename,
                              const std::map<std::string, double> &pc0) const
  {
    const nlohmann::ordered_json root =
      network::outlet_conditions_json(outlet_conditions, period(), pc0);
    base::AtomicFile file(filename);
    file.stream() << root.dump(1) << '\n';
    file.commit();
  }



  int
  ThreeDRun::run(std::ostream &log, Statistics *statistics) const
  {
    const auto     mpi  = base::initialise_mpi();
    const MPI_Comm comm = MPI_COMM_WORLD;
    const bool     root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
    std::ofstream  devnull;
    std::ostream  &print = root ? log : devnull;

    const std::string unit_note =
      mesh.length_unit.is_cm() || network::is_builtin_model(mesh.source) ||
          mesh.source == "hex-cylinder" ?
        std::string() :
        "Length unit of the geometry files: " + mesh.length_unit.name +
          " (converted to cm; everything else is CGS)";
    if (root)
      base::print_run_header(dealii::Utilities::MPI::n_mpi_processes(comm),
                             unit_note);
    if (!unit_note.empty())
      print << unit_note << '\n';
    // Before the mesh and the initial condition: results that cannot be
    // written are found now, not after the run.
    base::on_root(comm,
                  [&]() { base::prepare_output_directory(output_directory); });
    const auto simulation = make_simulation(comm, print);
    auto      &solver     = *simulation->solver;

    // Running until periodic: the watch on the outlets (checked before
    // anything is written).
    std::map<std::string, coupling::OutletModel *> models;
    for (const auto &[id, model] : simulation->outlets)
      models[simulation->mesh.serial.faces.at(id).name] = model.get();
    std::optional<PeriodicWatch>   watch;
    std::optional<ClosedLoopWatch> loop_watch;
    unsigned int                   total_steps = n_steps;
    AssertThrow(!simulation->network || initial_condition == "zero",
                dealii::ExcMessage(
                  "Navier-Stokes: a closed loop starts from rest (Initial "
                  "condition = zero); the " +
                  initial_condition + " start needs a prescribed inflow."));
    if (until_periodic && simulation->network)
      {
        AssertThrow(simulation->outlets.empty() && !simulation->inflow,
                    dealii::ExcMessage(
                      "Navier-Stokes: Run until periodic by the loop's "
                      "limit cycle needs every cap, the inlet included, "
                      "to be a face of the Closed loop network (the loop's "
                      "stand-in keeps its blood volume; an inflow File or "
                      "an outlet with its own model adds or drains blood)."));
        ClosedLoopWatch::Settings settings;
        settings.period         = period();
        settings.time_step      = flow.time_step;
        settings.tolerance      = periodicity_tolerance;
        settings.maximum_cycles = maximum_cycles;
        settings.acceleration   = outlet_acceleration == "surrogate-newton";
        // The network's states follow the caps' Q, p and the other outlet
        // models' states in the history rows.
        std::size_t state_column = 1 + 2 * solver.cap_names().size();
        std::vector<std::string>  blocks;
        std::vector<unsigned int> caps;
        for (const auto &[cap, block] : closed_loop_faces)
          {
            blocks.push_back(block);
            const auto &names = solver.cap_names();
            caps.push_back(std::find(names.begin(), names.end(), cap) -
                           names.begin());
          }
        for (const auto &name : solver.cap_names())
          if (const auto m = models.find(name); m != models.end())
            state_column += m->second->states().size();
        loop_watch.emplace(settings,
                           base::read_text_file(closed_loop_file,
                                                "closed-loop network"),
                           blocks,
                           caps,
                           *simulation->network,
                           state_column,
                           print);
        total_steps = maximum_cycles * loop_watch->steps_per_cycle();
      }
    else if (until_periodic)
      {
        AssertThrow(!inflow_file.empty(),
                    dealii::ExcMessage("Navier-Stokes: Run until periodic "
                                       "needs a periodic inflow File."));
        PeriodicWatch::Settings settings;
        settings.period          = inflow_table.period();
        settings.time_step       = flow.time_step;
        settings.tolerance       = periodicity_tolerance;
        settings.maximum_cycles  = maximum_cycles;
        settings.acceleration    = outlet_acceleration;
        settings.wall_compliance = solver.wall_compliance();
        watch.emplace(
          settings, solver.cap_names(), outlet_conditions, models, print);
        if (flow.wall.cmm)
          watch->couple_wall([&solver] { return solver.wall_volume_change(); },
                             [&solver](const double dp) {
                               solver.shift_wall(dp);
                             });
        total_steps = maximum_cycles * watch->steps_per_cycle();
      }
    const unsigned int steps_per_cycle = watch ? watch->steps_per_cycle() :
                                         loop_watch ?
                                                 loop_watch->steps_per_cycle() :
                                                 0;

    dealii::Timer stage;
    // A resumed run takes its state from the newest checkpoint; otherwise
    // the initial condition.
    std::optional<ThreeDCheckpoint> resumed;
    if (resume)
      resumed = load_checkpoint(*simulation, print);
    const auto pc0 = resumed ? std::map<std::string, double>() :
                               apply_initial_condition(*simulation, print);
    if (watch)
      watch->start_cycle(resumed ? resumed->cycle_start :
                                   std::vector<double>());
    const double initial_seconds = stage.wall_time();
    stage.restart();
    if (root)
      {
        std::filesystem::create_directories(output_directory);
        if (write_mesh_complete && !resumed)
          network::write_mesh_complete(simulation->mesh.serial,
                                       output_directory + "/mesh-complete");
        if (!resumed) // the original run's file holds the initial Pc
          {
            write_outlet_bcs(output_directory + "/outlet_bcs.json", pc0);
            if (const unsigned int n =
                  base::remove_checkpoint_files(output_directory))
              print << "Removed " << n << " checkpoint" << (n == 1 ? "" : "s")
                    << " of an earlier run in " << output_directory
                    << " (this run starts anew; --resume continues one)\n";
          }
        if (!used_parameters.empty())
          base::write_used_parameters(output_directory,
                                      used_parameters,
                                      parameter_file,
                                      dealii::Utilities::MPI::n_mpi_processes(
                                        comm),
                                      unit_note);
      }
    MPI_Barrier(comm);
    // outlet_states.csv: the outlet models' internal states (capacitor
    // pressures), for outlets that have any.
    ThreeDHistory::StateModels state_models;
    for (const auto &name : solver.cap_names())
      if (const auto m = models.find(name);
          m != models.end() && !m->second->states().empty())
        state_models.emplace_back(name, [model = m->second]() {
          return model->states();
        });
    // A closed loop's network: every unknown by svZeroDSolver's name.
    if (const auto network = simulation->network)
      state_models.emplace_back("",
                                [network]() { return network->named_state(); });
    ThreeDHistory history(root,
                          output_directory,
                          solver.cap_names(),
                          state_models);
    std::ofstream steps; // steps.csv: every step, its substeps and retries
    if (root)
      steps = open_step_log(output_directory + "/steps.csv",
                            resumed ? resumed->solver.step : 0);
    // jump: cap pressure shifts after an outlet-state step (see below).
    const auto record = [&](const std::vector<double> &jump = {}) {
      auto p = solver.cap_pressures();
      for (unsigned int k = 0; k < jump.size(); ++k)
        p[k] += jump[k];
      const auto row = history.make_row(solver.time(), solver.cap_flows(), p);
      history.write(row);
      if (watch)
        watch->add_row(row);
      if (loop_watch)
        loop_watch->add_row(row);
    };
    if (resumed)
      // The history up to the checkpoint, as the interrupted run wrote it
      // (rows it wrote after the checkpoint are written again below).
      for (const auto &row : resumed->history)
        {
          history.write(row);
          if (watch)
            watch->add_row(row);
          if (loop_watch)
            loop_watch->add_row(row);
        }
    else
      record();
    // Checkpoints by wall time as well, decided on rank 0 for all ranks.
    dealii::Timer since_checkpoint;
    const auto    checkpoint_due = [&]() {
      const bool due = checkpoint_minutes > 0. &&
                       since_checkpoint.wall_time() >= 60. * checkpoint_minutes;
      return dealii::Utilities::MPI::broadcast(comm, due, 0);
    };
    const auto checkpoint = [&]() {
      since_checkpoint.restart();
      dealii::Timer    writing;
      ThreeDCheckpoint c;
      c.solver  = solver.save_state();
      c.history = history.rows();
      if (watch)
        c.cycle_start = watch->cycle_start();
      c.n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
      for (const auto &[id, model] : simulation->outlets)
        {
          std::ostringstream state;
          model->save(state);
          c.outlets[simulation->mesh.serial.faces.at(id).name] = state.str();
        }
      if (simulation->network)
        {
          std::ostringstream state;
          simulation->network->save(state);
          c.outlets[closed_loop_key] = state.str();
        }
      if (root)
        try
          {
            const auto file =
              write_checkpoint(output_directory, c, checkpoints_kept);
            print << "Checkpoint: " << file << " (" << std::setprecision(3)
                  << writing.wall_time() << " s)\n";
          }
        catch (const std::exception &e)
          {
            // A full disk: the earlier checkpoints are intact (the new
            // one is written under a temporary name); the run goes on.
            print << "Checkpoint of step " << c.solver.step
                  << " FAILED: " << base::error_message(e)
                  << "; the earlier checkpoints are intact, the run "
                     "continues\n";
          }
    };
    const base::InterruptGuard interrupt;

    // Until periodic, each line says where in the run it is: cycle k of at
    // most N, step j of the cycle's M.
    if (steps_per_cycle > 0)
      print << "Running until periodic: at most " << maximum_cycles
            << " cycles of " << steps_per_cycle << " steps, tolerance "
            << periodicity_tolerance * 100. << " %\n"
            << "cycle  in cycle";
    print << "  step      time  Newton  GMRES  |R_M| (dyn)  |R_C| (cm^3/s)"
             "  mass balance  wall (s)\n";
    bool               periodic = false, interrupted = false;
    const unsigned int first_cycle =
      steps_per_cycle > 0 ? solver.step() / steps_per_cycle : 0;
    for (unsigned int n = solver.step(); n < total_steps && !periodic; ++n)
      {
        const threed::StepReport r = solver.advance();
        for (const auto &retry : r.retries)
          print << "Step " << r.step << ": " << retry << "; retried\n";
        const double wall_volume = solver.wall_volume_change(); // collective
        if (root)
          steps << r.step << ',' << std::setprecision(12) << r.time << ','
                << r.dt << ',' << r.substeps << ',' << r.newton_iterations
                << ',' << r.linear_iterations << ',' << r.retries.size() << ','
                << std::setprecision(4) << r.wall_time << ','
                << std::setprecision(6) << r.mass_balance << ',' << r.wall_flow
                << ',' << wall_volume << std::endl;
        if (!r.converged)
          {
            // The solver is back at the last good step: keep it.
            checkpoint();
            AssertThrow(
              false,
              dealii::ExcMessage(
                "Navier-Stokes: step " + std::to_string(r.step) +
                " (t = " + std::to_string(r.time) + " s) failed after " +
                std::to_string(r.retries.size()) + " attempts: " + r.failure +
                "; relative residual " + std::to_string(r.relative_residual) +
                ". The outlet history up to the previous step is "
                "in " +
                output_directory +
                "/outlets.csv and steps.csv, a checkpoint of that "
                "step beside it: `kessel run FILE.prm --resume` "
                "continues from there."));
          }
        record();
        if (steps_per_cycle > 0)
          print << std::setw(5) << (r.step - 1) / steps_per_cycle + 1
                << std::setw(6) << (r.step - 1) % steps_per_cycle + 1 << '/'
                << std::left << std::setw(4) << steps_per_cycle << std::right;
        print << std::setw(6) << r.step << std::setw(10) << std::setprecision(5)
              << r.time << std::setw(8) << r.newton_iterations << std::setw(7)
              << r.linear_iterations << std::scientific << std::setprecision(3)
              << std::setw(13) << r.momentum_residual << std::setw(16)
              << r.continuity_residual << std::setw(14)
              << r.relative_mass_balance << std::defaultfloat
              << std::setprecision(3) << std::setw(10) << r.wall_time << '\n';
        if (watch && r.step % steps_per_cycle == 0)
          {
            periodic =
              watch->cycle_completed(r.step / steps_per_cycle,
                                     r.step / steps_per_cycle - first_cycle,
                                     stage.wall_time(),
                                     print);
            if (!periodic && n + 1 < total_steps)
              {
                // One surrogate-Newton step on the outlet states. The next
                // cycle starts from the state after the jump; its cap
                // pressures estimated as shifted by the states' jump (the
                // flows follow within the first step). Recorded as a second
                // sample at this time.
                const auto jump = watch->accelerate(print);
                if (!jump.empty())
                  record(jump);
              }
          }
        if (loop_watch && r.step % steps_per_cycle == 0)
          {
            periodic = loop_watch->cycle_completed(r.step / steps_per_cycle,
                                                   *simulation->network,
                                                   print);
            if (!periodic && n + 1 < total_steps &&
                loop_watch->accelerate(*simulation->network, print))
              record();
          }
        if ((output_every > 0 && r.step % output_every == 0) ||
            n + 1 == total_steps || periodic)
          solver.write_fields(output_directory);
        interrupted = interrupt.requested(comm);
        if ((checkpoint_every > 0 && r.step % checkpoint_every == 0) ||
            (steps_per_cycle > 0 && r.step % steps_per_cycle == 0 &&
             !periodic) ||
            interrupted || (checkpoint_due() && n + 1 < total_steps))
          checkpoint();
        if (interrupted)
          {
            if (loop_watch && root)
              loop_watch->write_results(output_directory);
            print << "Interrupted by a signal at step " << r.step
                  << " (t = " << r.time
                  << " s): checkpoint written; continue with `kessel run "
                     "FILE.prm --resume`.\n";
            return 3;
          }
      }
    if (watch && root)
      watch->write_results(output_directory, history, periodic, print);
    if (loop_watch && root)
      {
        loop_watch->write_results(output_directory);
        if (!periodic)
          print << "Not periodic after " << maximum_cycles
                << " cardiac cycles (closed loop; "
                   "closed_loop_periodicity.csv)\n";
      }
    if (statistics)
      {
        *statistics                 = Statistics();
        statistics->mesh_seconds    = simulation->mesh_seconds;
        statistics->initial_seconds = initial_seconds;
        statistics->solve_seconds   = stage.wall_time();
        statistics->steps           = solver.step();
        statistics->periodic        = periodic;
        if (loop_watch)
          statistics->cycles = loop_watch->distances().size();
        if (watch)
          {
            const auto &a      = watch->analysis();
            statistics->cycles = a.n_cycles;
            for (const auto &o : a.outlets)
              statistics->outlets.push_back(o.name);
            statistics->mean_pressure.resize(a.outlets.size());
            statistics->outlet_error.resize(a.outlets.size());
            for (unsigned int n = 0; n < a.n_cycles; ++n)
              {
                double e = 0., f = 0.;
                for (unsigned int k = 0; k < a.outlets.size(); ++k)
                  {
                    const auto &c = a.outlets[k].cycles[n];
                    e             = std::max(e, c.asymptotic_error);
                    if (n > 0)
                      f = std::max(f, c.flow_cyclic_error);
                    statistics->mean_pressure[k].push_back(c.mean_pressure);
                    statistics->outlet_error[k].push_back(c.asymptotic_error);
                  }
                statistics->asymptotic_error.push_back(e);
                statistics->flow_error.push_back(n > 0 ? f : 1.);
              }
          }
      }
    print << "Results in " << output_directory
          << " (outlets.csv, solution.pvd)\n";
    solver.timer().print_summary();
    // The peak resident memory (VmHWM) of each rank: what sizing a larger
    // run on the same machine needs.
    dealii::Utilities::System::MemoryStats memory;
    dealii::Utilities::System::get_memory_stats(memory);
    const double       peak    = static_cast<double>(memory.VmHWM) / 1024.;
    const double       largest = dealii::Utilities::MPI::max(peak, comm);
    const double       total   = dealii::Utilities::MPI::sum(peak, comm);
    std::ostringstream line;
    line << "Memory: peak resident " << std::fixed << std::setprecision(0)
         << largest << " MiB on the largest of "
         << dealii::Utilities::MPI::n_mpi_processes(comm) << " rank(s), "
         << total << " MiB in all\n";
    print << line.str();
    return 0;
  }
} // namespace kessel::apps
