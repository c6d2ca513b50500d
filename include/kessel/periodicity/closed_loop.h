#ifndef KESSEL_PERIODICITY_CLOSED_LOOP_H
#define KESSEL_PERIODICITY_CLOSED_LOOP_H

#include <kessel/lumped/limit_cycle.h>

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace kessel::periodicity
{
  /**
   * Periodicity of a closed loop (lumped::is_closed_loop()): no outlet has
   * a prescribed inflow, so the outlet-wise asymptotic error does not
   * apply. The periodic state is the whole loop's limit cycle, found by
   * shooting once the first cycle is done (lumped::find_limit_cycle()); each
   * cycle's distance to it (LimitCycle::distance(): pressure and volume of
   * every chamber, relative to their size over the cycle) is the error, and
   * the slowest Floquet multiplier mu predicts its decay,
   * d_n ~ d_1 |mu|^(n-1), so the cycles needed are
   * 1 + ln(tolerance / d_1) / ln|mu|, with tau/T = -1 / ln|mu|.
   */
  class ClosedLoopMonitor
  {
  public:
    ClosedLoopMonitor(lumped::Model &model, const double tolerance);

    /// Every step's state, the cycle's start (t = 0) included.
    void
    add_state(const lumped::State &state);

    /// At a cycle's end (its last state added): true once the cycle's
    /// distance is within the tolerance.
    bool
    cycle_completed(const lumped::State &state);

    /// Why the shooting at the last cycle's end failed (empty if it did
    /// not): the cycle is then not measured, and the next one shoots again.
    const std::string &
    last_failure() const
    {
      return failure;
    }

    /// The distances of the cycles so far, from the first.
    const std::vector<double> &
    distances() const;

    const std::optional<lumped::LimitCycle> &
    limit_cycle() const;

    bool
    converged() const;

    void
    print_report(std::ostream &log) const;

    /// cycle,distance (CSV, dimensionless).
    void
    write_csv(std::ostream &out) const;

  private:
    lumped::Model                                    &model;
    double                                            tolerance;
    std::vector<std::pair<std::string, unsigned int>> unknowns;
    std::vector<std::vector<double>>                  cycle_samples;
    std::optional<lumped::LimitCycle>                 cycle;
    std::vector<double>                               cycle_distances;
    std::string                                       failure;
  };
} // namespace kessel::periodicity

#endif
