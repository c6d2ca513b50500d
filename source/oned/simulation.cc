#include <deal.II/base/exceptions.h>
#include <deal.II/base/timer.h>

#include <kessel/base/atomic_file.h>
#include <kessel/base/checkpoint_file.h>
#include <kessel/coupling/linear_outlet.h>
#include <kessel/lumped/generalized_alpha.h>
#include <kessel/oned/field_output.h>
#include <kessel/oned/simulation.h>
#include <kessel/oned/system.h>
#include <kessel/periodicity/monitor.h>
#include <kessel/periodicity/report.h>

#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace kessel::oned
{
  namespace
  {
    void
    write_outlet_history(const std::string                      &filename,
                         const System                           &system,
                         const std::vector<double>              &times,
                         const std::vector<std::vector<double>> &values)
    {
      base::AtomicFile file(filename);
      auto            &out = file.stream();
      out << "time";
      for (const auto &o : system.outlets())
        out << ",Q_" << o.name << ",p_" << o.name;
      out << '\n';
      out << std::setprecision(12);
      for (std::size_t i = 0; i < times.size(); ++i)
        {
          out << times[i];
          for (const double v : values[i])
            out << ',' << v;
          out << '\n';
        }
      file.commit();
    }

    void
    write_dat_files(const std::string                         &directory,
                    const System                              &system,
                    const std::vector<dealii::Vector<double>> &saved)
    {
      const auto &model = system.model();
      for (unsigned int s = 0; s < model.segments.size(); ++s)
        for (const std::string quantity : {"flow", "area", "pressure"})
          {
            base::AtomicFile file(directory + "/" + model.name +
                                  model.segments[s].name + "_" + quantity +
                                  ".dat");
            auto            &out = file.stream();
            out << std::setprecision(12);
            for (unsigned int k = 0; k < system.n_nodes(s); ++k)
              {
                for (const auto &y : saved)
                  out << (quantity == "flow" ? y[system.index(s, k, 1)] :
                          quantity == "area" ? y[system.index(s, k, 0)] :
                                               system.pressure(y, s, k))
                      << ' ';
                out << '\n';
              }
            file.commit();
          }
    }
  } // namespace



  namespace
  {
    /// What a 1D run until periodic needs to continue after a cycle: the
    /// state, the outlet history (the monitor is rebuilt from it), the
    /// saved states of the cycle under way, the outlet models' states.
    struct Checkpoint
    {
      unsigned int                     step = 0, n_cycles = 0, newton = 0;
      std::vector<double>              y, ydot, times;
      std::vector<std::vector<double>> outlet_values, saved;
      std::vector<std::string>         outlets;

      template <class Archive>
      void
      serialize(Archive &archive, const unsigned int)
      {
        archive &step &n_cycles &newton &y &ydot &times &outlet_values &saved
          &outlets;
      }
    };

    std::vector<double>
    to_std(const dealii::Vector<double> &v)
    {
      return std::vector<double>(v.begin(), v.end());
    }

    dealii::Vector<double>
    to_dealii(const std::vector<double> &v)
    {
      return dealii::Vector<double>(v.begin(), v.end());
    }
  } // namespace



  RunSummary
  run(const Model &model, const RunOptions &options, std::ostream &log)
  {
    for (const auto &w : model.warnings)
      log << "Warning: " << w << '\n';
    System        system(model);
    lumped::State state = system.initial_state();
    const double  dt    = model.options.time_step;

    // Newton stops when the update of every unknown is below 1e-12 of it
    // (or stalls there at round-off), or the residual below a tenth of
    // SOLVEROPTIONS' tolerance: simplified Newton converges linearly, so a
    // residual at the tolerance would leave the pressures of stiff walls
    // far less accurate than svOneDSolver's fully converged steps.
    lumped::GeneralizedAlpha integrator(
      system, dt, options.rho_infinity, 0.1 * model.options.tolerance, 50);
    integrator.set_increment_tolerance(1e-12);

    // The cardiac period: that of the inlet table.
    const auto  &table = model.tables.at(model.options.inlet_table);
    const double period =
      table.size() > 1 ? table.back().first - table.front().first : 0.;
    const bool   until_periodic  = options.until_periodic_tolerance > 0.;
    unsigned int steps_per_cycle = 0;
    std::unique_ptr<periodicity::Monitor> monitor;
    if (until_periodic)
      {
        AssertThrow(period > 0.,
                    dealii::ExcMessage("Running until periodic needs a "
                                       "periodic inlet table."));
        steps_per_cycle = static_cast<unsigned int>(std::lround(period / dt));
        AssertThrow(std::abs(steps_per_cycle * dt - period) < 1e-6 * period,
                    dealii::ExcMessage(
                      "Running until periodic needs a time step that divides "
                      "the cardiac period " +
                      std::to_string(period) + " s."));
        std::vector<periodicity::Monitor::Outlet> outlets;
        for (const auto &o : system.outlets())
          if (o.periodic)
            outlets.push_back({o.name, *o.periodic});
        monitor = std::make_unique<periodicity::Monitor>(
          outlets, period, options.until_periodic_tolerance);
      }
    const unsigned int n_steps = until_periodic ?
                                   options.maximum_cycles * steps_per_cycle :
                                   model.options.max_steps;

    base::prepare_output_directory(options.output_directory);
    std::vector<double>                 times;
    std::vector<std::vector<double>>    outlet_values;
    std::vector<dealii::Vector<double>> saved;
    auto                                record = [&](const double t) {
      times.push_back(t);
      std::vector<double> v, q, p;
      for (const auto &o : system.outlets())
        {
          const unsigned int N = system.n_nodes(o.segment) - 1;
          q.push_back(state.y[system.index(o.segment, N, 1)]);
          p.push_back(system.pressure(state.y, o.segment, N));
          v.push_back(q.back());
          v.push_back(p.back());
        }
      outlet_values.push_back(v);
      if (monitor)
        {
          std::vector<double> qr, pr;
          for (std::size_t i = 0; i < system.outlets().size(); ++i)
            if (system.outlets()[i].periodic)
              {
                qr.push_back(q[i]);
                pr.push_back(p[i]);
              }
          monitor->add_sample(t, qr, pr);
        }
    };

    RunSummary   summary;
    unsigned int first = 1;
    if (options.resume)
      {
        Checkpoint        c;
        const std::string file = base::read_latest_checkpoint_file(
          options.output_directory,
          [&](const std::string &data) {
            base::deserialise(data, c);
            AssertThrow(c.y.size() == state.y.size() &&
                          c.outlets.size() == system.outlets().size(),
                        dealii::ExcMessage("a checkpoint of another model"));
          },
          log);
        state.y       = to_dealii(c.y);
        state.ydot    = to_dealii(c.ydot);
        outlet_values = c.outlet_values;
        for (const auto &s : c.saved)
          saved.push_back(to_dealii(s));
        for (std::size_t k = 0; k < c.outlets.size(); ++k)
          {
            std::istringstream in(c.outlets[k]);
            system.outlets()[k].model->load(in);
          }
        // The monitor sees the history again: its watched outlets' columns.
        for (std::size_t t = 0; t < c.times.size(); ++t)
          {
            times.push_back(c.times[t]);
            std::vector<double> qr, pr;
            for (std::size_t i = 0; i < system.outlets().size(); ++i)
              if (system.outlets()[i].periodic)
                {
                  qr.push_back(outlet_values[t][2 * i]);
                  pr.push_back(outlet_values[t][2 * i + 1]);
                }
            if (monitor)
              monitor->add_sample(c.times[t], qr, pr);
          }
        summary.n_steps                 = c.step;
        summary.n_cycles                = c.n_cycles;
        summary.total_newton_iterations = c.newton;
        first                           = c.step + 1;
        log << "Resuming from " << file << ": step " << c.step
            << ", t = " << c.times.back() << " s, cycle " << c.n_cycles
            << " done\n";
      }
    else
      {
        // A new run: an earlier run's checkpoints here would be resumed
        // instead of this one's.
        if (options.checkpoints)
          if (const unsigned int n =
                base::remove_checkpoint_files(options.output_directory))
            log << "Removed " << n << " checkpoint" << (n == 1 ? "" : "s")
                << " of an earlier run in " << options.output_directory << '\n';
        record(0.);
        saved.push_back(state.y);
      }
    // Checkpoints by wall time too: mid-cycle, the saved states of the
    // cycle under way are part of them.
    dealii::Timer since_checkpoint;
    const auto    checkpoint = [&](const unsigned int step) {
      since_checkpoint.restart();
      Checkpoint c;
      c.step          = step;
      c.n_cycles      = summary.n_cycles;
      c.newton        = summary.total_newton_iterations;
      c.y             = to_std(state.y);
      c.ydot          = to_std(state.ydot);
      c.times         = times;
      c.outlet_values = outlet_values;
      for (const auto &s : saved)
        c.saved.push_back(to_std(s));
      for (const auto &o : system.outlets())
        {
          std::ostringstream out;
          o.model->save(out);
          c.outlets.push_back(out.str());
        }
      base::write_checkpoint_file(options.output_directory,
                                  step,
                                  base::serialise(c),
                                  2);
    };
    const std::string   history = options.output_directory + "/outlets.csv";
    const dealii::Timer timer;
    const unsigned int  first_cycle =
      steps_per_cycle > 0 ? (first - 1) / steps_per_cycle : 0;
    try
      {
        for (unsigned int i = first; i <= n_steps; ++i)
          {
            summary.total_newton_iterations +=
              integrator.step(state, dt * (i - 1));
            ++summary.n_steps;
            record(dt * i);
            if (until_periodic)
              {
                if (i % model.options.steps_between_saves == 0)
                  saved.push_back(state.y);
                if (i % steps_per_cycle == 0)
                  {
                    summary.n_cycles    = i / steps_per_cycle;
                    const bool periodic = monitor->cycle_completed();
                    log << "1D "
                        << periodicity::cycle_progress(monitor->analysis(),
                                                       summary.n_cycles,
                                                       options.maximum_cycles,
                                                       timer.wall_time(),
                                                       summary.n_cycles -
                                                         first_cycle)
                        << '\n';
                    if (periodic)
                      break;
                    if (i < n_steps)
                      {
                        // Keep only the cycle that follows.
                        saved.clear();
                        saved.push_back(state.y);
                        if (options.checkpoints)
                          {
                            checkpoint(i);
                            integrator.refresh_jacobian();
                          }
                      }
                  }
              }
            else if (i % model.options.steps_between_saves == 0)
              saved.push_back(state.y);
            if (options.checkpoints && options.checkpoint_minutes > 0. &&
                i < n_steps &&
                since_checkpoint.wall_time() >=
                  60. * options.checkpoint_minutes &&
                (!until_periodic || i % steps_per_cycle != 0))
              // Without a fresh Newton matrix (unlike at cycle ends), so
              // that the run's numbers do not depend on when the clock
              // said so; a run resumed from here starts with a fresh one
              // and takes iterates that differ within the Newton tolerance.
              checkpoint(i);
          }
      }
    catch (...)
      {
        // Keep what was computed: the outlet history up to the failure.
        write_outlet_history(history, system, times, outlet_values);
        log << "wrote outlets.csv up to t = " << times.back() << " s\n";
        throw;
      }

    write_outlet_history(history, system, times, outlet_values);
    for (unsigned int s = 0; s < model.segments.size(); ++s)
      {
        SegmentSolution   solution;
        const std::size_t n = system.n_nodes(s);
        for (unsigned int k = 0; k < n; ++k)
          {
            solution.z.push_back(model.segments[s].length * k / (n - 1));
            solution.flow.push_back(state.y[system.index(s, k, 1)]);
            solution.area.push_back(state.y[system.index(s, k, 0)]);
            solution.pressure.push_back(system.pressure(state.y, s, k));
          }
        summary.final_solution.push_back(std::move(solution));
      }
    for (const auto &o : system.outlets())
      if (const auto *rcr =
            dynamic_cast<const coupling::RCROutlet *>(o.model.get()))
        summary.final_capacitor_pressures[o.name] = rcr->capacitor_pressure();
      else if (const auto *network =
                 dynamic_cast<const coupling::LinearNetworkOutlet *>(
                   o.model.get()))
        summary.final_outlet_states[o.name] =
          std::vector<double>(network->state().begin(), network->state().end());
    write_dat_files(options.output_directory, system, saved);
    if (options.write_vtu || model.output_format != "TEXT")
      {
        FieldOutput  fields(system);
        const double save_interval = dt * model.options.steps_between_saves;
        const double t0 =
          until_periodic ? (summary.n_cycles - 1) * steps_per_cycle * dt : 0.;
        std::string name = model.name;
        while (!name.empty() && name.back() == '_')
          name.pop_back();
        if (name.empty())
          name = "fields";
        for (std::size_t i = 0; i < saved.size(); ++i)
          fields.write(options.output_directory,
                       name,
                       saved[i],
                       t0 + i * save_interval);
        fields.write_pvd(options.output_directory, name);
      }
    log << "1D model " << model.name << ": " << model.segments.size()
        << " segments, " << system.n_unknowns() << " unknowns, "
        << summary.n_steps << " steps of " << dt << " s, " << std::fixed
        << std::setprecision(2)
        << static_cast<double>(summary.total_newton_iterations) /
             std::max(1u, summary.n_steps)
        << " Newton iterations per step\n"
        << std::defaultfloat;
    if (monitor)
      {
        summary.periodicity =
          std::make_unique<periodicity::Analysis>(monitor->analysis());
        periodicity::print_periodicity_report(*summary.periodicity, log);
        log << (summary.periodicity->converged ? "Periodic after " :
                                                 "Not periodic after ")
            << summary.n_cycles << " cardiac cycles\n";
        base::AtomicFile file(options.output_directory + "/periodicity.csv");
        periodicity::write_periodicity_csv(*summary.periodicity, file.stream());
        file.commit();
      }
    return summary;
  }
} // namespace kessel::oned
