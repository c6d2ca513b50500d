#ifndef KESSEL_APPS_CLOSED_LOOP_WATCH_H
#define KESSEL_APPS_CLOSED_LOOP_WATCH_H

#include <kessel/coupling/lumped_network.h>
#include <kessel/periodicity/closed_loop_surrogate.h>

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace kessel::apps
{
  /**
   * Run until periodic for a 3D model inside a closed loop: after every
   * cycle, the 3D model's 0D stand-in is fitted to the cycle's face
   * pressures and flows, the limit cycle of the stand-in loop is found by
   * shooting (periodicity::ClosedLoopSurrogate). The periodicity error is
   * the larger of the cycle's distance to it (pressure and volume of every
   * chamber over the cycle, relative to their size:
   * lumped::LimitCycle::distance()) and the face flows' cyclic error
   * (the stand-in's own face flows carry its fitting error and are only
   * reported).
   * The run stops at the first cycle within the tolerance. With the
   * surrogate-Newton step, the network starts the next cycle from the
   * limit cycle's phase-0 state (the loop's blood volume kept: the
   * shooting keeps the conserved quantity at its value).
   */
  class ClosedLoopWatch
  {
  public:
    struct Settings
    {
      double       period = 1., time_step = 0.01, tolerance = 0.01;
      unsigned int maximum_cycles = 20;
      bool         acceleration   = false;
    };

    /**
     * @p network_json and @p face_blocks as for the surrogate; @p face_caps
     * the caps (indices in the solver's cap order) of the faces; @p
     * state_column the first column of the network's states (in its
     * named_state() order) in the history rows.
     */
    ClosedLoopWatch(const Settings                        &settings,
                    const std::string                     &network_json,
                    const std::vector<std::string>        &face_blocks,
                    const std::vector<unsigned int>       &face_caps,
                    const coupling::LumpedNetworkCoupling &network,
                    const std::size_t                      state_column,
                    std::ostream                          &log);

    unsigned int
    steps_per_cycle() const;

    /// A history row (time, Q and p per cap, states).
    void
    add_row(const std::vector<double> &row);

    /// At the end of cycle @p cycle: true once its distance is within the
    /// tolerance. A cycle seen in part (a resumed run) is not measured.
    bool
    cycle_completed(unsigned int                           cycle,
                    const coupling::LumpedNetworkCoupling &network,
                    std::ostream                          &log);

    /// The surrogate-Newton step (if asked and a prediction exists): the
    /// network to the limit cycle's phase-0 state. True if taken.
    bool
    accelerate(coupling::LumpedNetworkCoupling &network, std::ostream &log);

    /// closed_loop_periodicity.csv in @p directory (rank 0).
    void
    write_results(const std::string &directory) const;

    /// The cycles' distances (NaN where not measured).
    const std::vector<double> &
    distances() const
    {
      return cycle_distance;
    }

  private:
    Settings                                          settings;
    periodicity::ClosedLoopSurrogate                  surrogate;
    std::vector<std::string>                          face_blocks;
    std::vector<unsigned int>                         face_caps;
    std::size_t                                       state_column;
    std::vector<std::pair<std::string, unsigned int>> network_unknowns;
    unsigned int                                      steps = 0, substeps = 1;
    std::vector<std::vector<double>>                  rows;
    std::optional<periodicity::ClosedLoopSurrogate::Prediction> prediction;
    /// Per cycle: its number, distance, tau/T, |mu|, shooting iterations
    /// and the stand-in's R (dyn s/cm^5) and L (g/cm^4) per face.
    struct Record
    {
      unsigned int cycle = 0, iterations = 0;
      double       distance = 0., tau_over_t = 0., multiplier = 0.;
      /// The criterion's parts: the chambers' distance to the limit cycle
      /// and the face flows' cyclic error (infinite for a first cycle);
      /// and the stand-in's face flows against the 3D model's.
      double chamber_distance = 0., flow_error = 0., stand_in_error = 0.;
      std::vector<double> resistance, inductance;
    };
    std::vector<Record> records;
    std::vector<double> cycle_distance;
  };
} // namespace kessel::apps

#endif
