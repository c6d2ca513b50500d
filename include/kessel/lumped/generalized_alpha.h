#ifndef KESSEL_LUMPED_GENERALIZED_ALPHA_H
#define KESSEL_LUMPED_GENERALIZED_ALPHA_H

#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <kessel/base/sparse_direct.h>
#include <kessel/lumped/dae_system.h>

namespace kessel::lumped
{
  /**
   * Generalised-alpha for first-order systems (Jansen, Whiting & Hulbert
   * 2000) applied to a DAESystem (the 0D network E(y) ydot + F y + c(y, t)
   * = 0, a 1D model):
   * alpha_m = (3 - rho)/(2 (1 + rho)), alpha_f = 1/(1 + rho),
   * gamma = 1/2 + alpha_m - alpha_f. All equations, algebraic ones included,
   * hold at the intermediate levels y_{n+alpha_f}, ydot_{n+alpha_m} and time
   * t_n + alpha_f dt (svZeroDSolver's choice). Newton's method with the
   * analytic Jacobian alpha_m dR/dydot + alpha_f gamma dt dR/dy and a sparse
   * direct solve (KLU) finds ydot_{n+1}; it stops when the largest
   * residual entry is below the absolute tolerance. The factorised Jacobian
   * is reused until an iteration contracts the residual by less than 10x
   * (simplified Newton, as in DAE codes such as DASSL): factorising is what
   * costs, and a network's Jacobian changes slowly.
   */
  class GeneralizedAlpha
  {
  public:
    GeneralizedAlpha(DAESystem         &system,
                     const double       time_step,
                     const double       rho_infinity,
                     const double       absolute_tolerance,
                     const unsigned int max_iterations);

    /**
     * Backward Euler in the same form (alpha_m = alpha_f = gamma = 1): L-stable
     * and free of the spurious mode that carries an inconsistent ydot_n into
     * later steps; used for the consistent start.
     */
    static GeneralizedAlpha
    backward_euler(DAESystem         &system,
                   const double       time_step,
                   const double       absolute_tolerance,
                   const unsigned int max_iterations);

    /**
     * Advances @p state from @p time to time + dt. Returns the number of
     * Newton iterations. Throws an exception naming the time and the
     * largest residual if Newton does not converge.
     */
    unsigned int
    step(State &state, const double time);

    double
    time_step() const;

    /**
     * Also accept a step when an update changes every entry of y_{n+1} by
     * less than @p tolerance relative to that entry (0, the default: never).
     * For stiff systems (nearly rigid 1D walls) whose residual cannot reach
     * the absolute tolerance in floating point.
     */
    void
    set_increment_tolerance(const double tolerance);

    /// Refactorise the Jacobian at the next step (as after construction):
    /// a run restarted from a checkpoint and the run it continues then take
    /// the same Newton iterates from there on.
    void
    refresh_jacobian();

    /// How often the Newton matrix was factorised so far.
    unsigned int
    n_factorizations() const;

  private:
    GeneralizedAlpha(DAESystem         &system,
                     const double       time_step,
                     const double       alpha_m,
                     const double       alpha_f,
                     const double       gamma,
                     const double       absolute_tolerance,
                     const unsigned int max_iterations);

    DAESystem         &system;
    const double       dt;
    const double       alpha_m;
    const double       alpha_f;
    const double       gamma;
    const double       absolute_tolerance;
    const unsigned int max_iterations;

    dealii::SparseMatrix<double> jacobian;
    bool                         factorized          = false;
    double                       increment_tolerance = 0.;
    unsigned int                 factorization_count = 0;
    base::SparseDirectKLU        direct_solver;
    dealii::Vector<double>       y_af, ydot_am, residual, y_next;
    /// The state at t_n of the step being taken (StepInfo points to it).
    State old_state;
  };
} // namespace kessel::lumped

#endif
