#ifndef KESSEL_LUMPED_SIMULATOR_H
#define KESSEL_LUMPED_SIMULATOR_H

#include <deal.II/lac/vector.h>

#include <kessel/lumped/generalized_alpha.h>
#include <kessel/lumped/model.h>

#include <functional>
#include <vector>

namespace kessel::lumped
{
  /// The stored states of a run and what it cost.
  struct Results
  {
    /// Output times in s (restarting at 0 for last-cycle output).
    std::vector<double>                 times;
    std::vector<dealii::Vector<double>> y, ydot;

    unsigned int n_cycles                = 0;
    unsigned int n_time_steps            = 0;
    unsigned int total_newton_iterations = 0;
    unsigned int max_newton_iterations   = 0;
    double       time_step               = 0.;
  };

  /**
   * Where a run stands at the end of a cycle: what it needs to continue
   * (checkpoint and restart of runs until periodic) with the same iterates.
   */
  struct Snapshot
  {
    /// Steps taken so far.
    unsigned int step = 0;
    State        state;
    /// What the run had stored (all cycles, or the last completed one).
    Results results;
    /// With last-cycle output, the stored states of the cycle under way;
    /// and the steps since the last stored one.
    Results      cycle;
    unsigned int counter = 0;
  };

  /// How the transient run starts.
  enum class StartDerivative
  {
    /// As svZeroDSolver: ydot from the steady start, or zero.
    svzerod,
    /**
     * A consistent start: the algebraic unknowns and ydot are made to
     * satisfy the DAE at t = 0 by two backward-Euler micro-steps of
     * 1e-8 T, which removes the start-up error of an inconsistent ydot = 0
     * (a few percent in the first step of an RCR from rest).
     */
    consistent
  };

  /**
   * Runs a Model the way svZeroDSolver does: optional steady start (31
   * steps of T/10 with RCR capacitors off and tables at their sample
   * means), then number_of_cardiac_cycles cycles of N - 1 steps
   * dt = T / (N - 1), storing all cycles or the last one.
   *
   * @p cycle_callback, if given, is called after every completed cycle with
   * the cycle index (0-based) and the current state; returning false stops
   * the run after that cycle (used for run-until-periodic).
   * @p step_callback, if given, sees the start state and the state after
   * every step with its time.
   * @p checkpoint, if given, receives a Snapshot at the end of every cycle
   * after which the run goes on; with @p checkpoint_due, after every step
   * (the argument: whether it ends a cycle) at which that returns true
   * instead (checkpoints by wall time). With @p resume, the run starts as usual
   * (steady start, blocks' start state), then continues from the snapshot;
   * the step callback does not see the steps the snapshot holds.
   */
  Results
  simulate(
    Model                &model,
    const StartDerivative start = StartDerivative::svzerod,
    const std::function<bool(unsigned int, const State &)> &cycle_callback = {},
    const std::function<void(double, const State &)>       &step_callback  = {},
    const std::function<void(const Snapshot &)>            &checkpoint     = {},
    const Snapshot                                         *resume = nullptr,
    const std::function<bool(bool)> &checkpoint_due                = {});
} // namespace kessel::lumped

#endif
