#ifndef KESSEL_APPS_PERIODIC_WATCH_H
#define KESSEL_APPS_PERIODIC_WATCH_H

#include <kessel/apps/threed_history.h>
#include <kessel/coupling/outlet_model.h>
#include <kessel/initial/outlet_shooting.h>
#include <kessel/network/vessel_network.h>
#include <kessel/periodicity/monitor.h>

#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace kessel::apps
{
  /**
   * What a 3D run until periodic does besides stepping: a periodicity
   * monitor on the outlets it can analyse (RCR, coronary, LPN), consulted
   * after every cycle on every rank so that all stop alike; the
   * surrogate-Newton step on those outlets' states (initial::OutletShooting)
   * if asked; and the history rows of the last cycle, written as the
   * periodic result. Kept apart from the run so that the run's loop reads
   * as steps, records and checkpoints, and so that nothing here needs the
   * mesh.
   */
  class PeriodicWatch
  {
  public:
    /// The settings of a run until periodic.
    struct Settings
    {
      double       period = 1., time_step = 0.01, tolerance = 0.01;
      unsigned int maximum_cycles = 20;
      /// none or surrogate-newton.
      std::string acceleration = "none";
      /// The 3D wall's compliance dV/dp (cm^5/dyn; 0: rigid): it stores
      /// volume in front of the outlets, the centre of their star network.
      double wall_compliance = 0.;
    };

    /**
     * Watches the outlets among @p caps (the solver's order) whose
     * condition in @p conditions can be analysed; @p models are the
     * outlet models the run steps, by cap name. Throws if the period is
     * not a whole number of time steps. Prints the outlet system's slowest
     * time constant and the cycles it predicts from rest to @p log.
     */
    PeriodicWatch(const Settings                  &settings,
                  const std::vector<std::string>  &caps,
                  const network::OutletConditions &conditions,
                  const std::map<std::string, coupling::OutletModel *> &models,
                  std::ostream                                         &log);

    unsigned int
    steps_per_cycle() const
    {
      return steps;
    }

    /**
     * A deformable wall (Settings::wall_compliance > 0) as a state of the
     * surrogate-Newton step: its pressure P_0 = @p volume() / C_w (the
     * volume it holds, cm^3; collective) is the centre of the outlets'
     * star, and the step moves it by @p shift(dP_0) (dyn/cm^2). Call
     * before start_cycle().
     */
    void
    couple_wall(std::function<double()>     volume,
                std::function<void(double)> shift);

    /// Takes the watched outlets' states as the start of the current
    /// cycle (after the initial condition), or @p saved (a checkpoint's)
    /// where it fits them.
    void
    start_cycle(const std::vector<double> &saved = {});

    /// The start of the current cycle, for a checkpoint.
    const std::vector<double> &
    cycle_start() const
    {
      return start;
    }

    /// One history row (time, Q and p per cap, ...): a sample for the
    /// monitor.
    void
    add_row(const std::vector<double> &row);

    /// At the end of a cycle (@p cycle of the run, @p cycles_here of them
    /// in this invocation, @p seconds of solving so far): analyses it,
    /// prints the progress line and report, and returns true if periodic.
    bool
    cycle_completed(unsigned int  cycle,
                    unsigned int  cycles_here,
                    double        seconds,
                    std::ostream &log);

    /**
     * One surrogate-Newton step on the watched outlets' states (if
     * asked and possible): sets them and returns, per cap, the shift of
     * its pressure at a fixed flow; empty if there is no step. The
     * surrogate is the star network of the outlets with branches fitted to
     * the cycle just run (initial::StarNetwork), or without branches if
     * that cycle's samples are not all at hand.
     */
    std::vector<double>
    accelerate(std::ostream &log);

    const periodicity::Analysis &
    analysis() const
    {
      return monitor->analysis();
    }

    /// periodicity.csv and periodic_cycle.csv (the last complete cycle of
    /// @p history, both ends, one row per time: where an outlet-state jump
    /// left two rows at one time, the second) in @p directory; says on
    /// @p log whether the run became periodic. Rank 0.
    void
    write_results(const std::string   &directory,
                  const ThreeDHistory &history,
                  bool                 periodic,
                  std::ostream        &log) const;

  private:
    /// The watched outlets' states, stacked.
    std::vector<double>
    outlet_states() const;

    const Settings                         settings;
    unsigned int                           steps = 0;
    std::vector<unsigned int>              watched; // cap indices
    std::optional<periodicity::Monitor>    monitor; // set in the constructor
    std::size_t                            n_caps = 0;
    std::optional<initial::OutletShooting> shooting;
    std::vector<coupling::OutletModel *>   shot; // per watched outlet
    std::vector<double>                    start;
    /// The watched outlets' linear systems, for the fitted star network.
    std::vector<lumped::LinearOutlet> networks;
    /// The wall's volume and its shift (couple_wall()).
    std::function<double()>     wall_volume;
    std::function<void(double)> shift_wall;
    /// The current cycle's samples (time, watched cap flows), one per
    /// time, at most a cycle's.
    std::vector<std::pair<double, std::vector<double>>> cycle;
  };
} // namespace kessel::apps

#endif
