#ifndef KESSEL_PERIODICITY_OUTLET_MODEL_H
#define KESSEL_PERIODICITY_OUTLET_MODEL_H

#include <kessel/lumped/coronary.h>
#include <kessel/lumped/linear_outlet.h>
#include <kessel/lumped/network_shooting.h>
#include <kessel/lumped/windkessel.h>

#include <memory>
#include <string>
#include <vector>

namespace kessel::periodicity
{
  /**
   * The 0D model of one outlet as the periodicity analysis sees it: driven by
   * the simulated outlet flow Q(t) (cm^3/s), it predicts the outlet pressure
   * of the periodic state. Three kinds, the boundary conditions of the
   * Vascular Model Repository's simulations:
   * - RCR: exact limit cycle for a piecewise-linear Q, tau = Rd C;
   * - resistance P = Po + R Q: periodic at once (no time constant);
   * - coronary (Kim et al. 2010, svZeroDSolver's CORONARY): two capacitors,
   *   two time constants from the eigenvalues of its flow-driven 2x2 system,
   *   its limit cycle with the intramyocardial pressure Pim(t).
   * Each is a LinearOutlet (linear_system()): one mechanism for the limit
   * cycle and the time constants. The periodic cycle means are exact in
   * closed form, since the capacitor flows of a periodic state average to
   * zero.
   */
  struct OutletModel
  {
    enum class Type
    {
      rcr,
      resistance,
      coronary,
      /// Any linear 0D network (an svZeroDSolver JSON seen from its inlet).
      network,
      /// A nonlinear one (valves, stenosis terms): its cycle by shooting
      /// (lumped::NetworkShooting), its time constants the Floquet
      /// multipliers of the last cycle.
      nonlinear_network
    };

    Type                  type = Type::rcr;
    lumped::RCRParameters rcr;
    /// Resistance outlet: R in dyn s/cm^5 and Po in dyn/cm^2.
    double                         resistance = 0., pressure = 0.;
    lumped::CoronaryBC::Parameters coronary;
    /// Type network: the network as a linear outlet, and its periodic
    /// sources' mean steady state (P = distal + R Q for a constant Q).
    std::shared_ptr<const lumped::LinearOutlet>    network;
    std::shared_ptr<const lumped::NetworkShooting> shooting;
    double network_distal_pressure = 0., network_resistance = 0.;

    OutletModel() = default;

    /// An RCR outlet (implicit: the monitors of 0D, 1D and 3D runs pass
    /// RCRs).
    OutletModel(const lumped::RCRParameters &rcr);

    static OutletModel
    make_resistance(const double R, const double Po);

    static OutletModel
    make_coronary(const lumped::CoronaryBC::Parameters &parameters);
    /// A linear network outlet whose sources are periodic with @p period
    /// (s).
    static OutletModel
    make_network(const lumped::LinearOutlet &system, const double period);

    /// The svZeroDSolver network of @p file seen from its FLOW block
    /// @p inlet, not linear: no closed-form mean, cycle or time constant.
    static OutletModel
    make_nonlinear_network(const std::string &file, const std::string &inlet);

    /// The network of @p file seen from its FLOW block @p inlet (empty:
    /// the only one): make_network() if it is linear and time-invariant,
    /// else make_nonlinear_network().
    static OutletModel
    make_lpn(const std::string &file,
             const std::string &inlet,
             const double       period);

    /// Whether the periodic cycle mean follows from the mean flow alone
    /// (linear models); otherwise it is the mean of periodic_pressure().
    bool
    is_linear() const
    {
      return type != Type::nonlinear_network;
    }

    /// "RCR", "resistance", "coronary", "LPN" or "LPN (nonlinear)".
    std::string
    type_name() const;

    /// The time constants of the flow-driven model in s, slowest first
    /// (none for a resistance).
    std::vector<double>
    time_constants() const;

    /// The slowest time constant in s (0 for a resistance): it governs the
    /// approach to the periodic state.
    double
    time_constant() const;

    /// Sum of the series resistances from the outlet to the distal pressure
    /// (dyn s/cm^5): Rp + Rd, R, Ra1 + Ra2 + Rv1.
    double
    total_resistance() const;

    /// The time-averaged distal pressure (dyn/cm^2): mean Pd, Po, P_v.
    double
    distal_pressure() const;

    /// The exact cycle mean of the periodic outlet pressure driven by a flow
    /// of cycle mean @p mean_flow: distal_pressure() + total_resistance()
    /// mean_flow (every capacitor's mean flow vanishes on a limit cycle).
    double
    periodic_mean_pressure(const double mean_flow) const;

    /// The outlet as a linear network driven by its flow: states
    /// (capacitor pressures), sources (Pd(t), Po, Pim(t), P_v).
    lumped::LinearOutlet
    linear_system() const;

    /// Whether periodic_pressure() is available (all but a coronary
    /// without Ra2, whose two capacitors are then one node and whose
    /// pressure would need dPim/dt).
    bool
    has_periodic_pressure() const;

    /// The periodic outlet pressure at the samples @p times of one closed
    /// cycle of flow @p flow (see RCRParameters::periodic_capacitor_pressure).
    std::vector<double>
    periodic_pressure(const std::vector<double> &times,
                      const std::vector<double> &flow) const;

    /// Throws with the outlet's @p name if a parameter is out of range.
    void
    check(const std::string &name) const;
  };
} // namespace kessel::periodicity

#endif
