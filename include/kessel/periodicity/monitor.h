#ifndef KESSEL_PERIODICITY_MONITOR_H
#define KESSEL_PERIODICITY_MONITOR_H

#include <kessel/periodicity/analysis.h>

#include <string>
#include <vector>

namespace kessel::periodicity
{
  /**
   * Watches a running simulation (0D, 1D or 3D alike: it sees outlet flows
   * and pressures only) and tells after every cardiac cycle whether every
   * RCR outlet has reached its periodic state: the run-until-periodic
   * criterion of Pfaller et al. (2021).
   */
  class Monitor
  {
  public:
    struct Outlet
    {
      std::string name;
      /// RCR, resistance or coronary (any linear outlet network).
      OutletModel model;
    };

    /// Cycles start at @p t_start; @p period in s; @p tolerance a fraction.
    Monitor(const std::vector<Outlet> &outlets,
            const double               period,
            const double               tolerance,
            const double               t_start = 0.);

    /// One sample: outlet flows (cm^3/s, out of the model) and pressures
    /// (dyn/cm^2) in the order of the outlets.
    void
    add_sample(const double               time,
               const std::vector<double> &flows,
               const std::vector<double> &pressures);

    /// Analyses the history after a completed cycle; true when the last
    /// cycle is converged at every outlet.
    bool
    cycle_completed();

    /// The latest analysis (valid after cycle_completed()).
    const Analysis &
    analysis() const;

    const std::vector<double> &
    times() const;

  private:
    std::vector<OutletHistory> history;
    std::vector<double>        sample_times;
    const double               period, tolerance, t_start;
    Analysis                   latest;
  };
} // namespace kessel::periodicity

#endif
