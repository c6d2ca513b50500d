#include <deal.II/base/exceptions.h>

#include <kessel/lumped/simulator.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace kessel::lumped
{
  namespace
  {
    /// svZeroDSolver's initial_condition: named values, pressure_all,
    /// flow_all.
    void
    apply_initial_values(const Model                         &model,
                         const std::map<std::string, double> &values,
                         dealii::Vector<double>              &target,
                         const std::string                   &what)
    {
      const auto            names = model.named_unknowns();
      std::set<std::string> used;
      for (const auto &[name, index] : names)
        {
          auto set = [&](const std::string &key) {
            const auto it = values.find(key);
            if (it == values.end())
              return false;
            target[index] = it->second;
            used.insert(key);
            return true;
          };
          if (set(name))
            continue;
          if (name.rfind("pressure:", 0) == 0 || name.rfind("P_c:", 0) == 0)
            set("pressure_all");
          else if (name.rfind("flow:", 0) == 0)
            set("flow_all");
        }
      // Names the model does not have are ignored, as svZeroDSolver does
      // (the reader warns about them).
      (void)what;
    }
  } // namespace



  Results
  simulate(
    Model                                                  &model,
    const StartDerivative                                   start,
    const std::function<bool(unsigned int, const State &)> &cycle_callback,
    const std::function<void(double, const State &)>       &step_callback,
    const std::function<void(const Snapshot &)>            &checkpoint,
    const Snapshot                                         *resume,
    const std::function<bool(bool)>                        &checkpoint_due)
  {
    const SimulationParameters &p       = model.parameters;
    Network                    &network = model.network;
    const unsigned int          N  = p.number_of_time_pts_per_cardiac_cycle;
    const double                T  = model.period;
    const double                dt = T / (N - 1);

    Results results;
    results.time_step = dt;
    results.n_cycles  = p.number_of_cardiac_cycles;
    if (p.use_cycle_to_cycle_error)
      {
        // svZeroDSolver: cycles from the slowest RCR time constant.
        double tau_max = 0.;
        for (const auto &b : model.boundaries)
          if (b.rcr)
            tau_max = std::max(tau_max, b.rcr->time_constant());
        if (tau_max > 0.)
          results.n_cycles = static_cast<unsigned int>(std::ceil(
            -tau_max / T * std::log(p.cycle_to_cycle_percent_error / 100.)));
      }

    State state;
    state.y.reinit(network.n_unknowns());
    state.ydot.reinit(network.n_unknowns());
    apply_initial_values(model,
                         model.initial_values,
                         state.y,
                         "initial_condition");
    apply_initial_values(model,
                         model.initial_derivatives,
                         state.ydot,
                         "initial_condition_d");

    if (p.steady_initial)
      {
        network.set_steady(true);
        const double     dt_steady = T / 10.;
        GeneralizedAlpha steady(network,
                                dt_steady,
                                p.rho_infinity,
                                p.absolute_tolerance,
                                p.maximum_nonlinear_iterations);
        for (unsigned int i = 0; i < 31; ++i)
          steady.step(state, dt_steady * i);
        // Blocks that refer to the start state see the steady model's
        // parameters (svZeroDSolver keeps Pim_0 at the mean).
        network.initialize(0., state.y, state.ydot);
        network.set_steady(false);
      }
    else
      network.initialize(0., state.y, state.ydot);

    if (start == StartDerivative::consistent)
      {
        // Two backward-Euler micro-steps of h = 1e-7 T: the first makes the
        // algebraic unknowns consistent (its derivative holds their jump),
        // the second yields a consistent derivative. The start moves by
        // O(h) only.
        const double h     = 1e-7 * T;
        auto         micro = GeneralizedAlpha::backward_euler(
          network, h, p.absolute_tolerance, p.maximum_nonlinear_iterations);
        State first = state;
        micro.step(first, 0.);
        State second = first;
        micro.step(second, h);
        state.y    = first.y;
        state.ydot = second.ydot;
      }

    GeneralizedAlpha integrator(network,
                                dt,
                                p.rho_infinity,
                                p.absolute_tolerance,
                                p.maximum_nonlinear_iterations);

    // All-cycle output appends to the results; last-cycle output collects
    // the current cycle and hands it over when it is complete, so the
    // results always hold the last completed cycle, whether the run ends as
    // planned or early (cycle_callback).
    const unsigned int steps_per_cycle = N - 1;
    unsigned int       n_steps         = steps_per_cycle * results.n_cycles + 1;

    // svZeroDSolver's use_cycle_to_cycle_error without RCR outlets: after
    // the planned cycles, more cycles until the cycle means of flow and
    // pressure at every vessel cap (a vessel end with a boundary condition;
    // the inlet if both) change by at most the given fraction.
    std::vector<std::pair<unsigned int, unsigned int>> caps;
    bool                                               extend = false;
    if (p.use_cycle_to_cycle_error && results.n_cycles >= 2)
      {
        extend = true;
        for (const auto &b : model.boundaries)
          extend = extend && !b.rcr;
        for (const auto &v : model.vessels)
          for (const bool inlet : {true, false})
            {
              const unsigned int c =
                inlet ? v.inlet_connection : v.outlet_connection;
              const bool capped =
                std::any_of(model.boundaries.begin(),
                            model.boundaries.end(),
                            [&](const Model::Boundary &b) {
                              return b.connection == c && b.is_outlet != inlet;
                            });
              if (capped)
                {
                  caps.emplace_back(network.flow_index(c),
                                    network.pressure_index(c));
                  break;
                }
            }
      }
    // Without vessel caps svZeroDSolver's criterion holds at once.
    extend = extend && !caps.empty();
    std::vector<double> cap_sums(2 * caps.size()), cap_means;
    auto                add_caps = [&]() {
      for (unsigned int k = 0; k < caps.size(); ++k)
        {
          cap_sums[2 * k] += state.y[caps[k].first];
          cap_sums[2 * k + 1] += state.y[caps[k].second];
        }
    };
    Results  cycle;
    Results &target = p.output_all_cycles ? results : cycle;
    auto     store  = [&](const unsigned int i) {
      target.times.push_back(dt * i);
      target.y.push_back(state.y);
      target.ydot.push_back(state.ydot);
    };

    unsigned int counter = 0;
    unsigned int first   = 1;
    if (resume)
      {
        AssertThrow(resume->step < n_steps &&
                      resume->state.y.size() == state.y.size(),
                    dealii::ExcMessage(
                      "The checkpoint does not belong to this model and "
                      "number of cycles."));
        state                = resume->state;
        results.times        = resume->results.times;
        results.y            = resume->results.y;
        results.ydot         = resume->results.ydot;
        results.n_time_steps = resume->results.n_time_steps;
        results.total_newton_iterations =
          resume->results.total_newton_iterations;
        results.max_newton_iterations = resume->results.max_newton_iterations;
        first                         = resume->step + 1;
        // The buffers as they were at that step.
        cycle   = resume->cycle;
        counter = resume->counter;
      }
    else
      {
        store(0);
        if (step_callback)
          step_callback(0., state);
      }
    add_caps();
    for (unsigned int i = first; i < n_steps; ++i)
      {
        const unsigned int iterations = integrator.step(state, dt * (i - 1));
        results.total_newton_iterations += iterations;
        results.max_newton_iterations =
          std::max(results.max_newton_iterations, iterations);
        ++results.n_time_steps;
        if (step_callback)
          step_callback(dt * i, state);
        const bool cycle_end = (i % steps_per_cycle == 0);
        if (extend)
          {
            add_caps();
            if (cycle_end)
              {
                std::vector<double> means = cap_sums;
                for (double &m : means)
                  m /= N;
                bool converged = !cap_means.empty();
                for (unsigned int k = 0; converged && k < means.size(); ++k)
                  converged = std::abs(means[k] - cap_means[k]) <=
                              p.cycle_to_cycle_percent_error / 100. *
                                std::abs(cap_means[k]);
                if (i + 1 == n_steps && !converged)
                  {
                    AssertThrow(results.n_cycles <
                                  p.number_of_cardiac_cycles + 1000,
                                dealii::ExcMessage(
                                  "use_cycle_to_cycle_error: the cycle means "
                                  "at the vessel caps still change after "
                                  "1000 extra cycles."));
                    n_steps += steps_per_cycle;
                    ++results.n_cycles;
                  }
                cap_means = means;
                std::fill(cap_sums.begin(), cap_sums.end(), 0.);
                add_caps();
              }
          }
        if (++counter == p.output_interval ||
            (cycle_end && !p.output_all_cycles))
          {
            store(i);
            counter = 0;
          }
        if (!cycle_end)
          {
            if (checkpoint && checkpoint_due && i + 1 < n_steps &&
                checkpoint_due(false))
              {
                // No fresh Newton matrix here (as at cycle ends): the
                // run's numbers must not depend on the clock.
                checkpoint(Snapshot{i, state, results, cycle, counter});
              }
            continue;
          }
        if (!p.output_all_cycles)
          {
            // Times of the last cycle restart at 0, as in svZeroDSolver.
            const double t0 = cycle.times.front();
            results.times.clear();
            for (const double t : cycle.times)
              results.times.push_back(t - t0);
            results.y.swap(cycle.y);
            results.ydot.swap(cycle.ydot);
            cycle.times.clear();
            cycle.y.clear();
            cycle.ydot.clear();
            store(i);
            counter = 0;
          }
        if (cycle_callback && !cycle_callback(i / steps_per_cycle - 1, state))
          {
            results.n_cycles = i / steps_per_cycle;
            break;
          }
        if (checkpoint && i + 1 < n_steps &&
            (!checkpoint_due || checkpoint_due(true)))
          {
            checkpoint(Snapshot{i, state, results, cycle, counter});
            // A restarted run starts with a fresh Newton matrix: so does
            // this one, so that both take the same iterates; only where
            // every run checkpoints (the cycle ends of a run until
            // periodic), so that no run's numbers depend on the clock.
            if (!checkpoint_due || cycle_callback)
              integrator.refresh_jacobian();
          }
      }
    return results;
  }
} // namespace kessel::lumped
