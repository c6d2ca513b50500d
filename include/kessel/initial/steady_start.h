#ifndef KESSEL_INITIAL_STEADY_START_H
#define KESSEL_INITIAL_STEADY_START_H

#include <kessel/coupling/outlet_model.h>
#include <kessel/threed/inflow.h>
#include <kessel/threed/navier_stokes.h>

#include <map>
#include <memory>
#include <ostream>
#include <vector>

namespace kessel::initial
{
  /// Pseudo-time stepping to a steady 3D state (CGS).
  struct SteadyStartOptions
  {
    /// Largest pseudo time step (s); the steady state does not depend on
    /// it. The steps grow to it from the run's time step.
    double       time_step = 1.;
    unsigned int max_steps = 40;
    /// Stop when no cap flow or pressure changes by more than this fraction
    /// of its scale (largest inflow, largest cap pressure) in a step.
    double tolerance = 1e-6;
  };

  struct SteadyStart
  {
    std::vector<double> flows, pressures;
    unsigned int        steps     = 0;
    bool                converged = false;
  };

  /**
   * Runs @p solver (set up, its pulsatile conditions in place) to the steady
   * state with the inlet @p steady_inflow and the outlet models
   * @p steady_outlets (by face id; e.g. each RCR as the resistance Rp + Rd,
   * its capacitor charged), then puts back @p inflow and @p outlets and
   * restarts the clock at t = 0 with the original time step. The solver
   * keeps the steady fields; the caller charges the capacitors from the
   * returned cap flows (in cap order).
   */
  SteadyStart
  steady_start(
    threed::NavierStokes                  &solver,
    std::shared_ptr<threed::InflowProfile> steady_inflow,
    const std::map<unsigned int, std::shared_ptr<coupling::OutletModel>>
                                          &steady_outlets,
    std::shared_ptr<threed::InflowProfile> inflow,
    const std::map<unsigned int, std::shared_ptr<coupling::OutletModel>>
                             &outlets,
    unsigned int              inlet_id,
    double                    time_step,
    const SteadyStartOptions &options,
    std::ostream             &log);
} // namespace kessel::initial

#endif
