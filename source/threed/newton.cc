// One time step of the 3D solver: generalised-alpha with Newton on the
// coupled velocity-pressure system, the caps' tractions implicit through
// their rank-k term (NavierStokes::attempt_step; the retries of a failed step
// are in step_recovery.cc).
#include <deal.II/base/timer.h>
#include <deal.II/lac/solver_control.h>

#include <kessel/base/error_context.h>
#include <kessel/threed/navier_stokes.h>

#include "navier_stokes_data.h"

#include <cmath>
#include <sstream>

namespace kessel::threed
{
  namespace
  {
    double
    safe_ratio(const double a, const double b)
    {
      return b > 0. ? a / b : 0.;
    }
  } // namespace



  void
  NavierStokes::compute_levels(BlockVector &rate_new, const double dt)
  {
    const auto &p                        = d->parameters;
    const auto [alpha_m, alpha_f, gamma] = p.levels();
    // u_t at n+1 from the generalised-alpha update, then the intermediate
    // levels the residual is evaluated at.
    rate_new = d->solution;
    rate_new -= d->old_solution;
    rate_new.sadd(1. / (gamma * dt), -(1. - gamma) / gamma, d->old_rate);
    BlockVector level(d->old_solution);
    level.sadd(1. - alpha_f, alpha_f, d->solution);
    d->evaluation = level;
    d->current    = d->solution;
    level         = d->old_rate;
    level.sadd(1. - alpha_m, alpha_m, rate_new);
    d->rate = level;
    compute_wall_level(dt);
  }



  StepReport
  NavierStokes::attempt_step(const double dt)
  {
    dealii::Timer wall;
    const auto   &p     = d->parameters;
    const double  t_new = d->time + dt;

    StepReport report;
    report.step = d->step + 1;
    report.time = t_new;
    report.dt   = dt;

    // Predictor: constant velocity and pressure, the inflow at t_{n+1}.
    d->solution = d->old_solution;
    set_boundary_values(t_new);
    begin_cap_step(dt);

    BlockVector                rate_new(d->old_rate);
    dealii::FullMatrix<double> scales;
    const CouplingVectors     &couplings = d->coupling_vectors();
    auto                      &age       = d->preconditioner_age;
    bool                       built     = false;
    double momentum0 = 0., continuity0 = 0., previous_relative_residual = 1.;
    // The continuity rows scaled so that both blocks weigh alike in the
    // Krylov solver's norm (their residuals differ by orders of magnitude,
    // dyn against cm^3/s, and with large outlet pressures an unscaled
    // solve reduces the momentum residual alone and leaves continuity to
    // extra Newton iterations). The solution is unchanged.
    double continuity_scale = 1.;
    for (unsigned int it = 0;; ++it)
      {
        compute_levels(rate_new, dt);

        // Residual (and tangent) with the cap tractions P(Q) and their
        // rank-k derivative.
        // A 0D outlet model or network that cannot take the step from this
        // iterate (its Newton does not converge) fails the attempt, which
        // is retried in substeps, instead of ending the run. (Every rank
        // steps the same 0D models from the same global flows, so all ranks
        // fail alike; the finite-element assembly stays outside the try.)
        const auto assemble_or_fail = [&](const bool with_matrix) {
          assemble(with_matrix);
          try
            {
              scales = add_cap_tractions();
              return true;
            }
          catch (const std::exception &e)
            {
              report.failure =
                "a 0D model's step failed: " + base::error_message(e);
              return false;
            }
        };
        bool fresh_tangent = it == 0 || !p.reuse_tangent;
        if (!assemble_or_fail(fresh_tangent))
          break;
        report.momentum_residual   = d->rhs.block(0).l2_norm();
        report.continuity_residual = d->rhs.block(1).l2_norm();
        if (it == 0)
          {
            momentum0   = report.momentum_residual;
            continuity0 = report.continuity_residual;
            if (momentum0 > 0. && continuity0 > 0.)
              continuity_scale = momentum0 / continuity0;
          }
        report.relative_residual =
          std::max(safe_ratio(report.momentum_residual, momentum0),
                   safe_ratio(report.continuity_residual, continuity0));
        const bool small_residual =
          (it > 0 && report.relative_residual <= p.residual_tolerance) ||
          std::max(report.momentum_residual, report.continuity_residual) <=
            p.absolute_tolerance;
        if (small_residual &&
            (it == 0 || report.relative_increment <= p.increment_tolerance))
          {
            report.converged = true;
            break;
          }
        const bool finite = std::isfinite(report.momentum_residual) &&
                            std::isfinite(report.continuity_residual);
        if (it == p.max_newton_iterations || !finite)
          {
            const auto [x, r] = largest_residual();
            std::ostringstream where;
            where << "; the largest momentum residual, " << r << " dyn, is at ("
                  << x << ") cm";
            report.failure =
              (finite ? "no convergence in " + std::to_string(it) +
                          " Newton iterations" :
                        "the residual is not a finite number (NaN or Inf) "
                        "in Newton iteration " +
                          std::to_string(it)) +
              where.str();
            break;
          }
        // Modified Newton: a fresh tangent when the last iteration reduced
        // the residual less than tenfold.
        bool assembled_matrix = fresh_tangent;
        if (!fresh_tangent &&
            report.relative_residual > 0.1 * previous_relative_residual)
          {
            if (!assemble_or_fail(true))
              break;
            fresh_tangent    = true;
            assembled_matrix = true;
          }
        scale_continuity_rows(continuity_scale, assembled_matrix);
        previous_relative_residual = report.relative_residual;

        {
          dealii::TimerOutput::Scope scope(d->timer, "preconditioner");
          // Once per step (or when slower: when due), at every iteration if
          // asked, and with every refreshed tangent of modified Newton.
          if ((it == 0 && preconditioner_rebuild_due()) ||
              p.linear.every_iteration ||
              (it > 0 && p.reuse_tangent && fresh_tangent) ||
              !d->preconditioner.initialized())
            {
              build_preconditioner(continuity_scale, dt);
              built = true;
            }
          d->preconditioner.set_pressure_factor(age.continuity_scale /
                                                continuity_scale);
          d->preconditioner.set_scales(scales);
        }
        {
          dealii::TimerOutput::Scope scope(d->timer, "linear solve");
          const SystemOperator       op(d->jacobian, couplings, scales);
          try
            {
              report.linear_iterations += solve_linear_system(
                op, d->preconditioner, d->increment, d->rhs, p.linear);
            }
          catch (const dealii::SolverControl::NoConvergence &e)
            {
              report.failure = "FGMRES did not converge in " +
                               std::to_string(e.last_step) +
                               " iterations (residual " +
                               std::to_string(e.last_residual) + ")";
              break;
            }
        }
        d->zero_constraints.distribute(d->increment);
        d->solution += d->increment;
        ++report.newton_iterations;
        report.relative_increment =
          std::max(safe_ratio(d->increment.block(0).l2_norm(),
                              d->solution.block(0).l2_norm()),
                   safe_ratio(d->increment.block(1).l2_norm(),
                              d->solution.block(1).l2_norm()));
      }
    report.wall_time = wall.wall_time();
    if (!report.converged)
      {
        age.rebuild = true;
        return report;
      }
    age.last_rate =
      safe_ratio(report.linear_iterations, report.newton_iterations);
    if (built)
      age.built_rate = age.last_rate;
    ++age.steps;
    d->committed_age    = age;
    d->committed_origin = d->origin;

    report.wall_flow             = commit_wall(dt);
    d->old_rate                  = rate_new;
    d->old_solution              = d->solution;
    d->time                      = t_new;
    const auto [balance, inflow] = commit_caps();
    report.mass_balance          = balance + report.wall_flow;
    // Relative to the largest inflow so far: at an instant of zero inflow
    // the imbalance is round-off over round-off.
    d->largest_inflow = std::max(d->largest_inflow, inflow);
    report.relative_mass_balance =
      safe_ratio(std::abs(report.mass_balance), d->largest_inflow);
    return report;
  }
} // namespace kessel::threed
