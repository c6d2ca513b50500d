#ifndef KESSEL_INITIAL_RIGID_SPLIT_H
#define KESSEL_INITIAL_RIGID_SPLIT_H

#include <kessel/base/time_series.h>
#include <kessel/lumped/linear_outlet.h>
#include <kessel/network/vessel_network.h>

#include <map>
#include <string>
#include <vector>

namespace kessel::initial
{
  /// The result of rigid_outlet_oscillations().
  struct RigidSplit
  {
    /// One closed cycle from t = 0: n + 1 times (s), the last one period on.
    std::vector<double> times;
    /// Each outlet's flow minus its mean (cm^3/s) at those times.
    std::map<std::string, std::vector<double>> oscillations;
    /// With outlet means: each segment's flow at t = 0 (cm^3/s), its mean
    /// the sum of the means of the outlets below it.
    std::vector<double> start_flows;
    /// With outlet means: each segment's pressure (dyn/cm^2) at t = 0 at
    /// its inlet and at its outlet node. At an outlet, the outlet's
    /// periodic pressure under its expected flow (the mean plus the
    /// oscillation); up a segment, plus its inertial drop L dQ/dt, dQ/dt
    /// the slope over the step before the cycle's end (phase 0 of a
    /// periodic run is a cycle's end, where an inflow table's slope jumps
    /// and may even hold a jump of its own, if its last value is not its
    /// first; the Fourier series' derivative would give neither side); at a
    /// junction, the mean-flow weighted mean of the inlet pressures of the
    /// segments leaving it (the outlets' means differ by the 3D model's
    /// losses, which the rigid network does not have).
    std::vector<double> start_inlet_pressures, start_outlet_pressures;
  };

  /**
   * How a rigid-walled model splits the oscillating part of the inflow
   * among its outlets: the vessel network's segments as rigid tubes of
   * inertance L = rho int dx/A each, the outlets' own impedances at their
   * ends; at each harmonic omega of the inflow a segment's input impedance
   * is i omega L plus the parallel impedance of what hangs below it, and
   * the flow divides in proportion to the admittances. The mean is not
   * taken from here: the 3D model's steady split has its junction and
   * curvature losses.
   *
   * Why: a rigid 3D model is incompressible, so its outlet flows follow the
   * inflow at once, with the inertia of the branches and the outlets'
   * impedances deciding the split; a compliant 1D model stores volume and
   * delays and reflects waves. The phase-0 charge of an outlet capacitor
   * weights the flow's harmonics by 1/(1 + i omega tau), so with tau/T
   * about 1 the waveform, not only the mean, sets it. No resistance: at
   * the Womersley numbers of large arteries (5-15) the oscillating flow is
   * inertia dominated, and the segments' Poiseuille resistance (the steady
   * flow's) made the first cycle worse on all three models measured
   * (doc/initial.md: SimVascular demo aorta after cycle 1 1.58 % with
   * it, 1.10 % without, 2.08 % with the 1D waveform).
   *
   * @p inflow is positive into the model (cm^3/s, periodic); @p outlets are
   * the outlets' linear systems by cap name, every outlet of @p network
   * among them; @p n_samples the samples per cycle; @p outlet_means, if
   * given, the outlets' mean flows (cm^3/s) for RigidSplit::start_flows
   * and the start pressures; @p slope_step the step (s) of the start
   * pressures' dQ/dt (the run's time step; 0: one sample interval).
   */
  RigidSplit
  rigid_outlet_oscillations(
    const network::VesselNetwork                      &network,
    const base::TimeSeries                            &inflow,
    const std::map<std::string, lumped::LinearOutlet> &outlets,
    unsigned int                                       n_samples    = 512,
    const std::map<std::string, double>               *outlet_means = nullptr,
    double                                             slope_step   = 0.);
} // namespace kessel::initial

#endif
