#include <deal.II/base/exceptions.h>

#include <kessel/lumped/generalized_alpha.h>

#include <cmath>
#include <sstream>

namespace kessel::lumped
{
  GeneralizedAlpha::GeneralizedAlpha(DAESystem         &system,
                                     const double       time_step,
                                     const double       rho_infinity,
                                     const double       absolute_tolerance,
                                     const unsigned int max_iterations)
    : GeneralizedAlpha(system,
                       time_step,
                       0.5 * (3. - rho_infinity) / (1. + rho_infinity),
                       1. / (1. + rho_infinity),
                       0.5 + 0.5 * (3. - rho_infinity) / (1. + rho_infinity) -
                         1. / (1. + rho_infinity),
                       absolute_tolerance,
                       max_iterations)
  {
    AssertThrow(rho_infinity >= 0. && rho_infinity <= 1.,
                dealii::ExcMessage("rho_infinity must lie in [0, 1], not " +
                                   std::to_string(rho_infinity) + "."));
  }



  GeneralizedAlpha::GeneralizedAlpha(DAESystem         &system,
                                     const double       time_step,
                                     const double       alpha_m,
                                     const double       alpha_f,
                                     const double       gamma,
                                     const double       absolute_tolerance,
                                     const unsigned int max_iterations)
    : system(system)
    , dt(time_step)
    , alpha_m(alpha_m)
    , alpha_f(alpha_f)
    , gamma(gamma)
    , absolute_tolerance(absolute_tolerance)
    , max_iterations(max_iterations)
  {
    AssertThrow(time_step > 0.,
                dealii::ExcMessage("The time step must be positive."));
    jacobian.reinit(system.sparsity_pattern());
    direct_solver.set_structure(system.structure());
    const unsigned int n = system.n_unknowns();
    y_af.reinit(n);
    y_next.reinit(n);
    ydot_am.reinit(n);
    residual.reinit(n);
  }



  GeneralizedAlpha
  GeneralizedAlpha::backward_euler(DAESystem         &system,
                                   const double       time_step,
                                   const double       absolute_tolerance,
                                   const unsigned int max_iterations)
  {
    return GeneralizedAlpha(
      system, time_step, 1., 1., 1., absolute_tolerance, max_iterations);
  }



  double
  GeneralizedAlpha::time_step() const
  {
    return dt;
  }



  void
  GeneralizedAlpha::set_increment_tolerance(const double tolerance)
  {
    increment_tolerance = tolerance;
  }



  void
  GeneralizedAlpha::refresh_jacobian()
  {
    factorized = false;
  }



  unsigned int
  GeneralizedAlpha::n_factorizations() const
  {
    return factorization_count;
  }



  unsigned int
  GeneralizedAlpha::step(State &state, const double time)
  {
    // Predictor: constant derivative, ydot_{n+1} = ydot_n and so
    // y_{n+1} = y_n + dt ydot_n (the gamma relation holds); its residual is
    // O(dt^2) for smooth solutions, which saves Newton iterations compared
    // with svZeroDSolver's y_{n+1} = y_n. The converged step is the same.
    const bool reference = system.reference_iteration();
    ydot_am              = state.ydot;
    y_af                 = state.y;
    if (reference)
      // svZeroDSolver's predictor y_{n+1} = y_n (the Newton path decides
      // on which side of a valve switch the step ends).
      ydot_am *= 1. - alpha_m / gamma;
    else
      y_af.add(alpha_f * dt, state.ydot);

    const double time_af = time + alpha_f * dt;
    old_state            = state;
    system.begin_step({time, dt, alpha_m, alpha_f, gamma, &old_state});
    const double c_y    = alpha_f * gamma * dt;
    const double c_ydot = alpha_m;

    // Simplified Newton: the factorised Jacobian is kept across iterations
    // and steps and refreshed (assembled at the current iterate and
    // factorised) only when an iteration reduces the residual by less than
    // a factor 10. Linear networks thus factorise once per run; nonlinear
    // ones (stenoses, valves) whenever their Jacobian has drifted. The
    // converged solution satisfies the same residual tolerance as with a
    // fresh Jacobian in every iteration.
    unsigned int iteration          = 0;
    double       previous_increment = 0.;
    double       previous_norm      = 0.;
    unsigned int stalls             = 0;
    while (true)
      {
        system.assemble(time_af, y_af, ydot_am, residual, nullptr, c_y, c_ydot);
        const double residual_norm = residual.linfty_norm();
        AssertThrow(std::isfinite(residual_norm),
                    dealii::ExcMessage(
                      "The 0D residual is not a finite number at t = " +
                      std::to_string(time_af) +
                      " s: check the parameters for zeros or overflow."));
        if (residual_norm < absolute_tolerance)
          break;
        // Stagnation at the residual's round-off floor just above the
        // tolerance (stiff walls scale the residual's terms up): three
        // iterations within 10x the tolerance that no longer halve it.
        stalls = iteration > 0 && residual_norm < 10. * absolute_tolerance &&
                     residual_norm > 0.5 * previous_norm ?
                   stalls + 1 :
                   0;
        if (stalls >= 3)
          break;
        if (iteration >= max_iterations)
          {
            std::ostringstream message;
            message << "Newton's method did not converge in " << max_iterations
                    << " iterations at t = " << time_af
                    << " s (largest residual " << residual_norm
                    << ", absolute tolerance " << absolute_tolerance
                    << "). Raise maximum_nonlinear_iterations, loosen "
                       "absolute_tolerance, or reduce the time step.";
            AssertThrow(false, dealii::ExcMessage(message.str()));
          }
        if (!factorized || reference ||
            (iteration > 0 && residual_norm > 0.1 * previous_norm))
          {
            system.assemble(
              time_af, y_af, ydot_am, residual, &jacobian, c_y, c_ydot);
            direct_solver.factorize(jacobian);
            factorized = true;
            ++factorization_count;
          }
        direct_solver.solve(residual); // residual := J^{-1} R
        if (reference)
          {
            // svZeroDSolver's post_solve acts on the iterate y_{n+1}
            // before the update.
            y_next = state.y;
            y_next.add(1. / alpha_f, y_af);
            y_next.add(-1. / alpha_f, state.y);
            system.post_solve(y_next);
            y_af.equ(1. - alpha_f, state.y);
            y_af.add(alpha_f, y_next);
          }
        // The unknown is ydot_{n+1}; its increment moves both levels.
        ydot_am.add(-alpha_m, residual);
        y_af.add(-c_y, residual);
        previous_norm = residual_norm;
        ++iteration;
        // Stagnation at round-off: the update of y_{n+1} is negligible
        // (stiff systems whose residual floor lies above the tolerance).
        if (increment_tolerance > 0.)
          {
            // Entry by entry, relative to the entry (floored at 1e-8 of the
            // largest, for entries near zero).
            const double floor   = 1e-8 * y_af.linfty_norm();
            double       largest = 0.;
            for (unsigned int i = 0; i < y_af.size(); ++i)
              largest = std::max(largest,
                                 gamma * dt * std::abs(residual[i]) /
                                   (std::abs(y_af[i]) + floor));
            // Converged, or stuck at round-off: tiny updates that no longer
            // shrink.
            if (largest <= increment_tolerance ||
                (largest <= 1e3 * increment_tolerance &&
                 largest >= 0.5 * previous_increment))
              break;
            previous_increment = largest;
          }
      }

    // Recover the end-of-step values from the intermediate levels.
    state.y.sadd(1. - 1. / alpha_f, 1. / alpha_f, y_af);
    state.ydot.sadd(1. - 1. / alpha_m, 1. / alpha_m, ydot_am);
    system.end_step(state, time + dt);
    return iteration;
  }
} // namespace kessel::lumped
