#ifndef KESSEL_LUMPED_DAE_SYSTEM_H
#define KESSEL_LUMPED_DAE_SYSTEM_H

#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

namespace kessel::lumped
{
  /// The solution y and its time derivative ydot at one time.
  struct State
  {
    dealii::Vector<double> y;
    dealii::Vector<double> ydot;
  };

  /// What a system needs to know about the step being taken.
  struct StepInfo
  {
    /// t_n and the step size dt in s.
    double time = 0., dt = 0.;
    double alpha_m = 1., alpha_f = 1., gamma = 1.;
    /// The state at t_n; valid until the step ends.
    const State *old_state = nullptr;
  };

  /**
   * A differential-algebraic system R(y, ydot, t) = 0 as the
   * generalised-alpha integrator sees it: the 0D network, a 1D model. The
   * integrator evaluates the residual at the intermediate levels
   * y_{n+alpha_f}, ydot_{n+alpha_m}; a system may evaluate some rows at
   * t_{n+1} instead (y_{n+1} = y_n + (y_af - y_n)/alpha_f, whose derivative
   * with respect to the Newton unknown is coefficient_y / alpha_f).
   */
  class DAESystem
  {
  public:
    virtual ~DAESystem() = default;

    virtual unsigned int
    n_unknowns() const = 0;

    /// The pattern of the Newton matrix (deal.II adds the diagonal).
    const dealii::SparsityPattern &
    sparsity_pattern() const;

    /**
     * The entries the Newton matrix really has. The sparse direct solver
     * orders by these: stored zeros (such as the diagonal deal.II keeps in
     * every square pattern) would make it pivot off the diagonal and fill
     * the factors.
     */
    const dealii::DynamicSparsityPattern &
    structure() const;

    /// Called before the Newton iterations of a step.
    virtual void
    begin_step(const StepInfo &step);

    /**
     * Residual at @p time with the given y and ydot into @p residual
     * (overwritten) and, if @p jacobian is given,
     * coefficient_y dR/dy + coefficient_ydot dR/dydot into it (overwritten).
     */
    virtual void
    assemble(const double                  time,
             const dealii::Vector<double> &y,
             const dealii::Vector<double> &ydot,
             dealii::Vector<double>       &residual,
             dealii::SparseMatrix<double> *jacobian,
             const double                  coefficient_y,
             const double                  coefficient_ydot) const = 0;

    /// Called with the converged state at t_{n+1} (outlet models commit).
    virtual void
    end_step(const State &new_state, const double time);

    /**
     * True if the integrator must iterate exactly as svZeroDSolver does
     * (Block::switches()): its predictor, a fresh Newton matrix in every
     * iteration and post_solve() after each solve.
     */
    virtual bool
    reference_iteration() const;

    /// Adjusts the iterate y_{n+1} after a Newton solve (Block::post_solve).
    virtual void
    post_solve(dealii::Vector<double> &y) const;

  protected:
    /// Derived classes fill matrix_structure and then call this.
    void
    finalize_structure();

    dealii::DynamicSparsityPattern matrix_structure;

  private:
    dealii::SparsityPattern matrix_pattern;
  };
} // namespace kessel::lumped

#endif
