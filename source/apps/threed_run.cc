#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>

#include <kessel/apps/threed_checkpoint.h>
#include <kessel/apps/threed_run.h>
#include <kessel/base/atomic_file.h>
#include <kessel/base/checkpoint_file.h>
#include <kessel/base/error_context.h>
#include <kessel/base/interrupt.h>
#include <kessel/base/mpi_session.h>
#include <kessel/base/run_info.h>
#include <kessel/coupling/linear_outlet.h>
#include <kessel/initial/outlet_shooting.h>
#include <kessel/network/vessel_network.h>
#include <kessel/periodicity/monitor.h>
#include <kessel/periodicity/report.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <optional>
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

    /// The states of @p outlets (an RCR's capacitor pressure, every state
    /// of a linear network), stacked: what the surrogate-Newton step acts
    /// on.
    std::vector<double>
    outlet_state_vector(const std::vector<coupling::OutletModel *> &outlets)
    {
      std::vector<double> x;
      for (const auto *o : outlets)
        if (const auto *rcr = dynamic_cast<const coupling::RCROutlet *>(o))
          x.push_back(rcr->capacitor_pressure());
        else if (const auto *network =
                   dynamic_cast<const coupling::LinearNetworkOutlet *>(o))
          x.insert(x.end(), network->state().begin(), network->state().end());
      return x;
    }

    /// Sets @p outlet's states from @p x, from index @p i on (advanced past
    /// them); returns that first index and the change of the outlet
    /// pressure at a fixed flow (c.dx).
    std::pair<std::size_t, double>
    set_outlet_state(coupling::OutletModel     &outlet,
                     const std::vector<double> &x,
                     std::size_t               &i)
    {
      const std::size_t first = i;
      if (auto *rcr = dynamic_cast<coupling::RCROutlet *>(&outlet))
        {
          const double jump = x[i] - rcr->capacitor_pressure();
          rcr->set_capacitor_pressure(x[i++]);
          return {first, jump};
        }
      auto &network = dynamic_cast<coupling::LinearNetworkOutlet &>(outlet);
      dealii::Vector<double> state(network.state().size());
      double                 jump = 0.;
      for (unsigned int j = 0; j < state.size(); ++j)
        {
          state[j] = x[i++];
          jump += network.system.c[j] * (state[j] - network.state()[j]);
        }
      network.set_state(state);
      return {first, jump};
    }

    /// Entries [first, last) of a history row, after its time if first > 0
    /// (outlets.csv: time, then Q and p per cap; outlet_states.csv: time,
    /// then the outlet models' states).
    void
    write_row(std::ofstream             &out,
              const std::vector<double> &row,
              const std::size_t          first = 0,
              std::size_t                last  = 0)
    {
      if (!out.is_open())
        return;
      last = last == 0 ? row.size() : std::min(last, row.size());
      if (first > 0)
        out << row[0] << ',';
      for (std::size_t j = first; j < last; ++j)
        out << (j > first ? "," : "") << row[j];
      out << std::endl;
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
    for (const auto &[id, info] : faces)
      if (info.type == network::FaceType::cap)
        {
          cap_list += " " + info.name;
          if (info.name == inlet_name)
            inlet_id = id;
        }
    AssertThrow(inlet_id != dealii::numbers::invalid_unsigned_int,
                dealii::ExcMessage(
                  "Navier-Stokes: the inlet '" + inlet_name +
                  "' is not a cap of the mesh (caps:" + cap_list + ")."));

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
    auto                       profile_function =
      std::make_shared<threed::InflowProfile>(simulation->mesh.serial,
                                              inlet_id,
                                              threed::profile_type_from_name(
                                                profile),
                                              waveform,
                                              flow.density,
                                              flow.viscosity);

    simulation->solver =
      std::make_unique<threed::NavierStokes>(simulation->mesh, flow, log);
    auto &solver = *simulation->solver;
    solver.set_inlet(inlet_id, profile_function);
    simulation->inlet_id = inlet_id;
    simulation->inflow   = profile_function;
    std::vector<std::string> outlet_caps;
    for (const auto &[id, info] : faces)
      if (info.type == network::FaceType::cap && id != inlet_id)
        outlet_caps.push_back(info.name);
    network::check_outlet_conditions(outlet_conditions,
                                     outlet_caps,
                                     "the 3D mesh (inlet " + inlet_name + ")");
    for (const auto &[id, info] : faces)
      if (info.type == network::FaceType::cap && id != inlet_id)
        {
          simulation->outlets[id] =
            outlet_model(outlet_conditions.at(info.name),
                         inflow_table.is_constant() ? 0. :
                                                      inflow_table.period());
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
      network::outlet_conditions_json(outlet_conditions,
                                      inflow_table.period(),
                                      pc0);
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

    // Running until periodic: a periodicity monitor on the RCR caps,
    // consulted after every cycle (on every rank, so that all stop alike);
    // checked before anything is written.
    std::optional<periodicity::Monitor>    monitor;
    std::optional<initial::OutletShooting> shooting;
    // The outlets the surrogate-Newton step acts on, and their states.
    std::vector<coupling::OutletModel *> shot;
    std::vector<unsigned int>            monitored;
    unsigned int steps_per_cycle = 0, total_steps = n_steps;
    if (until_periodic)
      {
        AssertThrow(!inflow_file.empty(),
                    dealii::ExcMessage("Navier-Stokes: Run until periodic "
                                       "needs a periodic inflow File."));
        const double period = inflow_table.period();
        const double ratio  = period / flow.time_step;
        steps_per_cycle     = static_cast<unsigned int>(std::round(ratio));
        AssertThrow(steps_per_cycle > 0 &&
                      std::abs(ratio - steps_per_cycle) < 1e-6 * ratio,
                    dealii::ExcMessage(
                      "Navier-Stokes: Run until periodic needs a whole "
                      "number of time steps per cycle; the period " +
                      std::to_string(period) + " s is " +
                      std::to_string(ratio) + " time steps."));
        std::vector<periodicity::Monitor::Outlet> outlets;
        for (unsigned int k = 0; k < solver.cap_names().size(); ++k)
          {
            const auto c = outlet_conditions.find(solver.cap_names()[k]);
            if (c != outlet_conditions.end() && c->second.type == "RCR")
              {
                outlets.push_back({c->first, c->second.rcr()});
                monitored.push_back(k);
              }
            else if (c != outlet_conditions.end() && c->second.type == "LPN")
              {
                // The network the run steps (read once, with the outlets).
                const coupling::LinearNetworkOutlet *network = nullptr;
                for (const auto &[id, model] : simulation->outlets)
                  if (simulation->mesh.serial.faces.at(id).name == c->first)
                    network =
                      dynamic_cast<const coupling::LinearNetworkOutlet *>(
                        model.get());
                AssertThrow(network != nullptr, dealii::ExcInternalError());
                outlets.push_back(
                  {c->first,
                   periodicity::OutletModel::make_network(network->system,
                                                          period)});
                monitored.push_back(k);
              }
            else if (c != outlet_conditions.end() &&
                     c->second.type == "CORONARY")
              {
                outlets.push_back({c->first,
                                   periodicity::OutletModel::make_coronary(
                                     c->second.coronary())});
                monitored.push_back(k);
              }
          }
        monitor.emplace(outlets, period, periodicity_tolerance);
        total_steps = maximum_cycles * steps_per_cycle;
        std::vector<lumped::LinearOutlet> networks;
        for (const auto &o : outlets)
          networks.push_back(o.model.linear_system());
        const bool star = !outlets.empty() &&
                          std::all_of(networks.begin(),
                                      networks.end(),
                                      [](const auto &l) { return l.d > 0.; });
        if (star)
          {
            // The whole outlet system's slowest mode: the star network of
            // the watched outlets (doc/initial.md).
            const auto taus =
              initial::OutletShooting(networks, period).time_constants();
            const double tau = taus.empty() ? 0. : taus.front();
            if (tau > 0.)
              print << "Outlet system (star network of the watched outlets): "
                       "slowest time constant "
                    << std::setprecision(4) << tau << " s (tau/T "
                    << std::setprecision(3) << tau / period
                    << "); from rest about "
                    << std::ceil(-tau / period *
                                 std::log(periodicity_tolerance))
                    << " cycles to the tolerance\n"
                    << std::defaultfloat;
          }
        if (outlet_acceleration == "surrogate-newton" && !outlets.empty())
          {
            if (star)
              {
                shooting.emplace(networks, period);
                for (const unsigned int k : monitored)
                  for (const auto &[id, model] : simulation->outlets)
                    if (simulation->mesh.serial.faces.at(id).name ==
                        solver.cap_names()[k])
                      shot.push_back(model.get());
              }
            else
              print << "Warning: the surrogate-Newton outlet step needs a "
                       "series resistance (Rp, Ra1) > 0 at every watched "
                       "outlet; it is not applied\n";
          }
      }

    dealii::Timer stage;
    // A resumed run takes its state from the newest checkpoint; otherwise
    // the initial condition.
    std::optional<ThreeDCheckpoint> resumed;
    if (resume)
      resumed = load_checkpoint(*simulation, print);
    const auto          pc0 = resumed ? std::map<std::string, double>() :
                                        apply_initial_condition(*simulation, print);
    std::vector<double> cycle_start = outlet_state_vector(shot);
    if (resumed && resumed->cycle_start.size() == cycle_start.size())
      cycle_start = resumed->cycle_start;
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
    std::ofstream history;
    if (root)
      {
        history.open(output_directory + "/outlets.csv");
        AssertThrow(history,
                    dealii::ExcMessage("Cannot write " + output_directory +
                                       "/outlets.csv"));
        history << "time";
        for (const auto &name : solver.cap_names())
          history << ",Q_" << name << ",p_" << name;
        history << '\n' << std::setprecision(12);
      }
    // outlet_states.csv: the outlet models' internal states (capacitor
    // pressures) after every step, for outlets that have any; their values
    // follow Q and p in each history row.
    std::vector<std::pair<std::string, const coupling::OutletModel *>>
      state_models;
    for (const auto &name : solver.cap_names())
      for (const auto &[id, model] : simulation->outlets)
        if (simulation->mesh.serial.faces.at(id).name == name &&
            !model->states().empty())
          state_models.emplace_back(name, model.get());
    const std::size_t n_columns = 1 + 2 * solver.cap_names().size();
    std::ofstream     states_file;
    if (root && !state_models.empty())
      {
        states_file.open(output_directory + "/outlet_states.csv");
        states_file << "time";
        for (const auto &[name, model] : state_models)
          for (const auto &[state, value] : model->states())
            states_file << ',' << state << '_' << name;
        states_file << '\n' << std::setprecision(12);
      }
    std::ofstream steps; // steps.csv: every step, its substeps and retries
    if (root)
      steps = open_step_log(output_directory + "/steps.csv",
                            resumed ? resumed->solver.step : 0);
    std::vector<std::vector<double>> rows;    // the history, for the last cycle
    std::vector<std::vector<double>> written; // every row of outlets.csv
    // jump: cap pressure shifts after an outlet-state step (see below).
    const auto record = [&](const std::vector<double> &jump = {}) {
      const auto q = solver.cap_flows();
      auto       p = solver.cap_pressures();
      for (unsigned int k = 0; k < jump.size(); ++k)
        p[k] += jump[k];
      if (monitor)
        {
          std::vector<double> flows, pressures;
          for (const unsigned int k : monitored)
            {
              flows.push_back(q[k]);
              pressures.push_back(p[k]);
            }
          monitor->add_sample(solver.time(), flows, pressures);
        }
      if (!root)
        return;
      std::vector<double> row = {solver.time()};
      for (unsigned int k = 0; k < q.size(); ++k)
        {
          row.push_back(q[k]);
          row.push_back(p[k]);
        }
      for (const auto &[name, model] : state_models)
        for (const auto &[state, value] : model->states())
          row.push_back(value);
      write_row(history, row, 0, n_columns);
      write_row(states_file, row, n_columns);
      written.push_back(row);
      if (!monitor)
        return;
      if (!jump.empty())
        rows.pop_back(); // one row per time: the state after the jump
      rows.push_back(row);
    };
    if (resumed)
      {
        // The history up to the checkpoint, as the interrupted run wrote it
        // (rows it wrote after the checkpoint are written again below).
        for (const auto &row : resumed->history)
          {
            if (monitor)
              {
                std::vector<double> flows, pressures;
                for (const unsigned int k : monitored)
                  {
                    flows.push_back(row[1 + 2 * k]);
                    pressures.push_back(row[2 + 2 * k]);
                  }
                monitor->add_sample(row[0], flows, pressures);
                if (!rows.empty() && rows.back()[0] == row[0])
                  rows.pop_back();
                rows.push_back(row);
              }
            if (root)
              {
                write_row(history, row, 0, n_columns);
                write_row(states_file, row, n_columns);
              }
          }
        written = resumed->history;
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
      c.solver      = solver.save_state();
      c.history     = written;
      c.cycle_start = cycle_start;
      c.n_ranks     = dealii::Utilities::MPI::n_mpi_processes(comm);
      for (const auto &[id, model] : simulation->outlets)
        {
          std::ostringstream state;
          model->save(state);
          c.outlets[simulation->mesh.serial.faces.at(id).name] = state.str();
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
    if (monitor)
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
        if (root)
          steps << r.step << ',' << std::setprecision(12) << r.time << ','
                << r.dt << ',' << r.substeps << ',' << r.newton_iterations
                << ',' << r.linear_iterations << ',' << r.retries.size() << ','
                << std::setprecision(4) << r.wall_time << std::endl;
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
        if (monitor)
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
        if (monitor && r.step % steps_per_cycle == 0)
          {
            periodic      = monitor->cycle_completed();
            const auto &a = monitor->analysis();
            print << periodicity::cycle_progress(a,
                                                 r.step / steps_per_cycle,
                                                 maximum_cycles,
                                                 stage.wall_time(),
                                                 r.step / steps_per_cycle -
                                                   first_cycle)
                  << '\n';
            periodicity::print_periodicity_report(a, print);
            if (shooting && !periodic && n + 1 < total_steps)
              {
                // One surrogate-Newton step on the outlet states.
                const std::vector<double> end = outlet_state_vector(shot);
                cycle_start = shooting->step(cycle_start, end);
                print << "Outlet state acceleration: outlet states";
                std::vector<double> jump(solver.cap_names().size(), 0.);
                std::size_t         i = 0;
                for (unsigned int k = 0; k < shot.size(); ++k)
                  {
                    // The cap pressure moves with the output's states.
                    const auto state =
                      set_outlet_state(*shot[k], cycle_start, i);
                    jump[monitored[k]] = state.second;
                    for (std::size_t j = state.first; j < i; ++j)
                      print << ' ' << std::setprecision(6) << end[j] << " -> "
                            << cycle_start[j];
                  }
                print << " dyn/cm^2\n" << std::defaultfloat;
                // The next cycle starts from the state after the jump; its
                // cap pressures estimated as shifted by the capacitors'
                // jump (the flows follow within the first step). Recorded
                // as a second sample at this time.
                record(jump);
              }
          }
        if ((output_every > 0 && r.step % output_every == 0) ||
            n + 1 == total_steps || periodic)
          solver.write_fields(output_directory);
        interrupted = interrupt.requested(comm);
        if ((checkpoint_every > 0 && r.step % checkpoint_every == 0) ||
            (monitor && r.step % steps_per_cycle == 0 && !periodic) ||
            interrupted || (checkpoint_due() && n + 1 < total_steps))
          checkpoint();
        if (interrupted)
          {
            print << "Interrupted by a signal at step " << r.step
                  << " (t = " << r.time
                  << " s): checkpoint written; continue with `kessel run "
                     "FILE.prm --resume`.\n";
            return 3;
          }
      }
    if (monitor && root)
      {
        base::AtomicFile table(output_directory + "/periodicity.csv");
        periodicity::write_periodicity_csv(monitor->analysis(), table.stream());
        table.commit();
        // The last complete cycle (both ends) as the periodic result.
        base::AtomicFile cycle(output_directory + "/periodic_cycle.csv");
        cycle.stream() << "time";
        for (const auto &name : solver.cap_names())
          cycle.stream() << ",Q_" << name << ",p_" << name;
        cycle.stream() << '\n' << std::setprecision(12);
        const std::size_t last = (rows.size() - 1) / steps_per_cycle;
        for (std::size_t i = (last - 1) * steps_per_cycle; i < rows.size(); ++i)
          {
            for (std::size_t j = 0; j < n_columns; ++j)
              cycle.stream() << (j > 0 ? "," : "") << rows[i][j];
            cycle.stream() << '\n';
          }
        cycle.commit();
        if (periodic)
          print << "Periodic after " << (rows.size() - 1) / steps_per_cycle
                << " cardiac cycles: the last one is in periodic_cycle.csv\n";
        else
          print << "Not periodic after the maximum of " << maximum_cycles
                << " cardiac cycles (the last one is in "
                   "periodic_cycle.csv)\n";
      }
    if (statistics)
      {
        *statistics                 = Statistics();
        statistics->mesh_seconds    = simulation->mesh_seconds;
        statistics->initial_seconds = initial_seconds;
        statistics->solve_seconds   = stage.wall_time();
        statistics->steps           = solver.step();
        statistics->periodic        = periodic;
        if (monitor)
          {
            const auto &a      = monitor->analysis();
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
