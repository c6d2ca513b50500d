// A time step of the 3D solver that survives a failed attempt: the step is
// taken again from the last good state with smaller substeps, then with the
// exact Newton tangent and a tighter linear tolerance, so that a long run
// does not stop at one hard step (an impulsive inflow, a sliver, a stiff
// outlet). The state before the step is kept in memory for that.
#include <kessel/threed/navier_stokes.h>

#include "navier_stokes_data.h"

#include <sstream>

namespace kessel::threed
{
  namespace
  {
    /// How many good steps keep the reduced substeps before the full step
    /// is tried again.
    constexpr unsigned int steps_at_reduced_length = 3;

    std::string
    describe(const StepReport &r, const unsigned int substeps)
    {
      std::ostringstream s;
      s << "attempt in " << substeps << " substep" << (substeps == 1 ? "" : "s")
        << " of " << r.dt << " s failed at t = " << r.time
        << " s: " << r.failure;
      return s.str();
    }
  } // namespace



  StepReport
  NavierStokes::advance()
  {
    auto        &p       = d->parameters;
    const double dt      = p.time_step;
    const double t_start = d->time;

    // The committed state, for retries (a failed attempt commits nothing,
    // but the first substeps of an attempt may succeed before a later one
    // fails).
    struct Saved
    {
      BlockVector              solution, rate, displacement;
      double                   time = 0., largest_inflow = 0.;
      std::vector<std::string> outlets;
      // What a checkpoint of the step before saves of the preconditioner
      // kept over steps (substeps that succeed commit their own).
      Data::PreconditionerAge                           age;
      std::shared_ptr<const Data::PreconditionerOrigin> origin;
    };
    std::unique_ptr<Saved> saved;
    const auto             save = [&]() {
      saved                 = std::make_unique<Saved>();
      saved->solution       = d->old_solution;
      saved->rate           = d->old_rate;
      saved->displacement   = d->displacement;
      saved->time           = d->time;
      saved->largest_inflow = d->largest_inflow;
      saved->age            = d->committed_age;
      saved->origin         = d->committed_origin;
      for (const auto &cap : d->caps)
        if (cap.outlet)
          {
            std::ostringstream out;
            cap.outlet->save(out);
            saved->outlets.push_back(out.str());
          }
      if (d->network)
        {
          std::ostringstream out;
          d->network->save(out);
          saved->outlets.push_back(out.str());
        }
    };
    const auto restore = [&]() {
      d->old_solution     = saved->solution;
      d->solution         = saved->solution;
      d->old_rate         = saved->rate;
      d->displacement     = saved->displacement;
      d->time             = saved->time;
      d->largest_inflow   = saved->largest_inflow;
      d->committed_age    = saved->age;
      d->committed_origin = saved->origin;
      unsigned int k      = 0;
      for (auto &cap : d->caps)
        if (cap.outlet)
          {
            std::istringstream in(saved->outlets[k++]);
            cap.outlet->load(in);
          }
      if (d->network)
        {
          std::istringstream in(saved->outlets[k++]);
          d->network->load(in);
        }
    };

    // The step as @p n substeps; the report of the whole step.
    StepReport total;
    const auto take = [&](const unsigned int n) {
      StepReport step;
      for (unsigned int k = 0; k < n; ++k)
        {
          StepReport r = attempt_step(dt / n);
          if (k + 1 == n) // the last substep ends exactly at t + dt
            r.time = t_start + dt;
          if (p.fail_step == d->step + 1 && total.retries.empty() &&
              r.converged)
            {
              r.converged = false;
              r.failure   = "failed on purpose (Fail first attempt of step)";
            }
          step.newton_iterations += r.newton_iterations;
          step.linear_iterations += r.linear_iterations;
          step.wall_time += r.wall_time;
          const auto iterations =
            std::make_pair(step.newton_iterations, step.linear_iterations);
          const double wall = step.wall_time;
          step              = r;
          std::tie(step.newton_iterations, step.linear_iterations) = iterations;
          step.wall_time                                           = wall;
          if (!r.converged)
            break;
        }
      return step;
    };

    // Copies of two vectors: cheap beside a step.
    save();
    const unsigned int most = 1u << p.step_retries;
    unsigned int       n    = std::min(d->substeps, most);
    StepReport         r;
    for (;;)
      {
        const bool last_resort = n > most;
        const auto tangent     = p.reuse_tangent;
        const auto tolerance   = p.linear.tolerance;
        if (last_resort)
          {
            // The exact tangent and a tighter linear solve, in the
            // smallest substeps.
            n                  = most;
            p.reuse_tangent    = false;
            p.linear.tolerance = 0.1 * tolerance;
          }
        // The assembly reads the step length from the parameters.
        p.time_step        = dt / n;
        r                  = take(n);
        p.time_step        = dt;
        p.reuse_tangent    = tangent;
        p.linear.tolerance = tolerance;
        total.newton_iterations += r.newton_iterations;
        total.linear_iterations += r.linear_iterations;
        total.wall_time += r.wall_time;
        if (r.converged)
          break;
        total.retries.push_back(describe(r, n) + (last_resort ?
                                                    " (exact tangent, linear "
                                                    "tolerance / 10)" :
                                                    ""));
        restore();
        if (last_resort || p.step_retries == 0)
          break;
        n *= 2;
      }

    // Fewer substeps again after a few good steps.
    if (r.converged)
      {
        d->substeps = n;
        if (!total.retries.empty())
          d->good_steps = 0;
        else if (n > 1 && ++d->good_steps >= steps_at_reduced_length)
          {
            d->substeps   = 1;
            d->good_steps = 0;
          }
        // The step's end exactly, not the substeps' rounded sum.
        d->time = t_start + dt;
        ++d->step;
      }
    r.step              = d->step + (r.converged ? 0 : 1);
    r.dt                = dt;
    r.substeps          = n;
    r.retries           = total.retries;
    r.newton_iterations = total.newton_iterations;
    r.linear_iterations = total.linear_iterations;
    r.wall_time         = total.wall_time;
    if (!r.converged)
      r.time = t_start + dt;
    return r;
  }
} // namespace kessel::threed
