#ifndef KESSEL_LUMPED_BLOCK_H
#define KESSEL_LUMPED_BLOCK_H

#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <kessel/base/time_series.h>

#include <string>
#include <utility>
#include <vector>

namespace kessel::lumped
{
  /**
   * Where the equations of a block go: the residual vector and the Newton
   * matrix J = c_y dR/dy + c_ydot dR/dydot of the whole network. A block
   * writes with local indices (its own equations and variables); the
   * assembler maps them to the global ones. Keeping the two coefficients here
   * lets every block state its derivatives once, independently of the time
   * integrator.
   */
  class LocalAssembler
  {
  public:
    LocalAssembler(dealii::Vector<double>          &residual,
                   dealii::SparseMatrix<double>    *jacobian,
                   const double                     coefficient_y,
                   const double                     coefficient_ydot,
                   const std::vector<unsigned int> &equations,
                   const std::vector<unsigned int> &variables,
                   const dealii::Vector<double>    &y,
                   const dealii::Vector<double>    &ydot);

    /// Local variable @p i of the block.
    double
    y(const unsigned int i) const
    {
      return global_y[variables[i]];
    }

    /// Time derivative of local variable @p i.
    double
    ydot(const unsigned int i) const
    {
      return global_ydot[variables[i]];
    }

    /// Adds @p value to the residual of local equation @p row.
    void
    residual(const unsigned int row, const double value)
    {
      global_residual[equations[row]] += value;
    }

    /// Adds dR_row/dy_col.
    void
    d_dy(const unsigned int row, const unsigned int col, const double value)
    {
      if (jacobian != nullptr)
        jacobian->add(equations[row], variables[col], coefficient_y * value);
    }

    /// Adds dR_row/dydot_col.
    void
    d_dydot(const unsigned int row, const unsigned int col, const double value)
    {
      if (jacobian != nullptr)
        jacobian->add(equations[row], variables[col], coefficient_ydot * value);
    }

    /// Adds a linear term value * y_col to the residual and its derivative.
    void
    linear_y(const unsigned int row, const unsigned int col, const double value)
    {
      residual(row, value * y(col));
      d_dy(row, col, value);
    }

    /// Adds a linear term value * ydot_col to the residual and its derivative.
    void
    linear_ydot(const unsigned int row,
                const unsigned int col,
                const double       value)
    {
      residual(row, value * ydot(col));
      d_dydot(row, col, value);
    }

  private:
    dealii::Vector<double>          &global_residual;
    dealii::SparseMatrix<double>    *jacobian;
    const double                     coefficient_y;
    const double                     coefficient_ydot;
    const std::vector<unsigned int> &equations;
    const std::vector<unsigned int> &variables;
    const dealii::Vector<double>    &global_y;
    const dealii::Vector<double>    &global_ydot;
  };



  /**
   * A 0D block: a circuit element with inlet and outlet connections (each
   * connection carries a pressure and a flow variable) and possibly internal
   * variables. Its local variables are ordered
   * [P_in0, Q_in0, ..., P_out0, Q_out0, ..., internal...], as in
   * svZeroDSolver, and it contributes as many equations as it touches
   * connections plus one per internal variable, so that a well-connected
   * network is square.
   *
   * The residual convention is R(y, ydot, t) = E ydot + F y + c(y, t) = 0.
   * Units: pressures in dyn/cm^2, flows in cm^3/s, times in s.
   */
  class Block
  {
  public:
    Block(const std::string &name, const std::string &type);
    virtual ~Block() = default;

    const std::string &
    name() const;

    /// The svZeroDSolver type name (BloodVessel, RCR, ...).
    const std::string &
    type() const;

    virtual unsigned int
    n_internal_variables() const;

    /// Names of the internal variables (for output and checkpoints).
    virtual std::vector<std::string>
    internal_variable_names() const;

    /// The time tables of the block's equations (none by default): their
    /// samples are where a linear network's forcing has kinks, at which
    /// its exact steps are split (lumped::linear_outlet_of_network()).
    virtual std::vector<const base::TimeSeries *>
    time_tables() const;

    /**
     * Adds the residual at time @p time and its derivatives. In steady mode
     * (the svZeroDSolver steady start) capacitances and inductances vanish
     * and time tables are replaced by their mean.
     */
    virtual void
    assemble(const double time, LocalAssembler &assembler) const = 0;

    /**
     * Called once with the block's local values when the transient run
     * starts (after the steady start, if any), for blocks whose equations
     * refer to the start state (CORONARY).
     */
    virtual void
    initialize(const double               time,
               const std::vector<double> &local_y,
               const std::vector<double> &local_ydot);

    /// Switch between the steady model (for the initial state) and the
    /// transient one.
    void
    set_steady(const bool steady);

    /// The cardiac period T in s, once the reader knows it (blocks whose
    /// equations follow the cycle: chambers, variable resistances).
    virtual void
    set_cardiac_period(const double period);

    /**
     * Variables of other blocks that this block's equations use, as
     * (block name, local variable index of that block): the heart's
     * ventricular pressure in a closed-loop coronary. Network::finalize
     * appends their global indices to #variables, after the block's own.
     */
    virtual std::vector<std::pair<std::string, unsigned int>>
    foreign_variables() const;

    /**
     * True for blocks whose equations switch with the state without a
     * derivative (svZeroDSolver's valve states). Which side of a switch a
     * step ends on depends on the Newton iterates, so networks with such
     * blocks iterate exactly as svZeroDSolver does (its predictor, a fresh
     * Newton matrix in every iteration, post_solve()).
     */
    virtual bool
    switches() const;

    /**
     * svZeroDSolver's post-solve adjustment of the iterate y_{n+1} (global
     * vector) after each Newton solve: closed valves' flows set to zero.
     */
    virtual void
    post_solve(dealii::Vector<double> &y) const;

    /// Global indices, set by the Network.
    std::vector<unsigned int> variables;
    std::vector<unsigned int> equations;
    std::vector<unsigned int> inlet_connections;
    std::vector<unsigned int> outlet_connections;

  protected:
    bool steady = false;

  private:
    std::string block_name;
    std::string block_type;
  };
} // namespace kessel::lumped

#endif
