#ifndef KESSEL_LUMPED_LIMIT_CYCLE_H
#define KESSEL_LUMPED_LIMIT_CYCLE_H

#include <kessel/lumped/dae_system.h>
#include <kessel/lumped/model.h>

#include <string>
#include <vector>

namespace kessel::lumped
{
  /**
   * True if the model prescribes no flow and no pressure anywhere (no FLOW,
   * PRESSURE, RESISTANCE, RCR or CORONARY boundary condition, nor a
   * coupling block): a closed loop, driven by its heart alone. Its periodic
   * state is a property of the whole loop, not of an outlet's time
   * constant.
   */
  bool
  is_closed_loop(const Model &model);

  /**
   * The unknowns by which a closed loop's distance to its limit cycle is
   * measured: the pressure and volume of every chamber (the
   * ClosedLoopHeartAndPulmonary's four chambers and its pulmonary and
   * aortic pressures; ChamberElastanceInductor, LinearElastanceChamber,
   * ChamberSphere), or every connection's pressure if there is no chamber.
   * Names as in svZeroDSolver's variable-based output.
   */
  std::vector<std::pair<std::string, unsigned int>>
  closed_loop_unknowns(const Model &model);

  /**
   * The limit cycle of a whole 0D model (a closed loop above all) by
   * shooting on its phase-0 state z = (y, y') with the model's own
   * generalised-alpha steps (lumped::shoot()), not by simulating many
   * cycles. The network must be initialised as the run initialised it
   * (lumped::simulate()). The Floquet multipliers of the cycle map give
   * the loop's time constant tau = -T / ln|mu| of its slowest decaying
   * mode; the conserved blood volume's multiplier 1 is not one.
   */
  struct LimitCycle
  {
    /// The periodic state at phase 0.
    State start;
    /// The monitored unknowns (closed_loop_unknowns()) at every time step
    /// of the cycle, [unknown][step], steps 0..N-1.
    std::vector<std::vector<double>>                  samples;
    std::vector<std::pair<std::string, unsigned int>> unknowns;
    unsigned int                                      iterations = 0;
    /// max|Phi(z) - z| / max|z| on y before each Newton iteration and at
    /// the end.
    std::vector<double> history;
    /// Moduli of the Floquet multipliers, largest first, the neutral ones
    /// (conserved quantities) left out.
    std::vector<double> multipliers;
    unsigned int        n_neutral = 0;
    /// The slowest decaying mode: |mu_max| and tau in s.
    double slowest_multiplier = 0., time_constant = 0.;

    /**
     * The distance of a cycle to the limit cycle: max over the monitored
     * unknowns k and the cycle's steps of |y_k - y*_k| / max_t |y*_k|.
     * @p cycle: the monitored unknowns' samples of one cycle, as samples.
     */
    double
    distance(const std::vector<std::vector<double>> &cycle) const;
  };

  /**
   * Shoots from @p guess (a state at phase 0). Throws if Newton does not
   * converge to @p tolerance (relative) in @p max_iterations. The samples
   * are of @p monitored (names and indices) if given, else of
   * closed_loop_unknowns().
   */
  LimitCycle
  find_limit_cycle(Model             &model,
                   const State       &guess,
                   const double       tolerance      = 1e-9,
                   const unsigned int max_iterations = 10,
                   const std::vector<std::pair<std::string, unsigned int>>
                     *monitored = nullptr);
} // namespace kessel::lumped

#endif
