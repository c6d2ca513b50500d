#ifndef KESSEL_LUMPED_WINDKESSEL_H
#define KESSEL_LUMPED_WINDKESSEL_H

#include <kessel/base/time_series.h>
#include <kessel/lumped/boundary_conditions.h>

#include <string>
#include <vector>

namespace kessel::lumped
{
  /**
   * The three-element Windkessel (RCR): proximal resistance Rp and distal
   * resistance Rd in dyn s/cm^5, capacitance C in cm^5/dyn, distal pressure
   * Pd in dyn/cm^2:
   * @f[ P = P_c + R_p Q,\qquad C \dot P_c = Q - (P_c - P_d)/R_d. @f]
   * This is the one place the RCR equations live: the 0D block below, the
   * exact step used by the periodicity estimate and by 1D/3D outlets, and
   * the exact limit cycle all use it.
   */
  struct RCRParameters
  {
    double proximal_resistance = 0.;
    double capacitance         = 0.;
    double distal_resistance   = 0.;
    double distal_pressure     = 0.;
    /**
     * A time-dependent distal pressure Pd(t) in dyn/cm^2 (SimVascular's
     * rcrt.dat tables): periodic over the table's span, linear between its
     * samples. A constant table (the default) means the constant
     * distal_pressure above.
     */
    base::TimeSeries distal_pressure_table;

    /// tau = Rd C in s.
    double
    time_constant() const;

    /**
     * Exact capacitor pressure after a step of length h for a flow that is
     * linear in time from @p flow_start to @p flow_end (slope s):
     * P_c(h) = Pd + Rd Q_0 + Rd s (h - tau)
     *          + (P_c(0) - Pd - Rd Q_0 + Rd s tau) e^{-h/tau}.
     */
    double
    capacitor_step(const double capacitor_pressure,
                   const double flow_start,
                   const double flow_end,
                   const double h) const;

    /// True if Pd varies in time (distal_pressure_table is a table).
    bool
    has_distal_pressure_table() const;

    /// Pd at time @p t (dyn/cm^2).
    double
    distal_pressure_at(const double t) const;

    /// Time average of Pd over its table's period (dyn/cm^2).
    double
    mean_distal_pressure() const;

    /**
     * The step of capacitor_step() from time @p t0 when Pd varies: Pd is
     * taken linear over the step between Pd(t0) and Pd(t0 + h), like the
     * flow, so the step stays exact for piecewise-linear data on the step
     * grid. The same as capacitor_step() for a constant Pd.
     */
    double
    capacitor_step_at(const double capacitor_pressure,
                      const double flow_start,
                      const double flow_end,
                      const double t0,
                      const double h) const;

    /**
     * The capacitor pressure at the samples @p times of a periodic flow
     * (piecewise linear between samples, one period from times.front() to
     * times.back(), flow.front() == flow.back() expected) on its limit
     * cycle. The one-period map P_c(T) = a P_c(0) + b is affine with
     * a = e^{-T/tau}; the fixed point P_c(0) = b / (1 - a) is the periodic
     * start, so no many-cycle integration is needed. A Pd(t) table is
     * evaluated at the (absolute) sample times; it must then share the
     * flow's period.
     */
    std::vector<double>
    periodic_capacitor_pressure(const std::vector<double> &times,
                                const std::vector<double> &flow) const;

    /// Throws with a message naming @p name if a value is missing or not
    /// physical (Rp < 0, C <= 0, Rd <= 0).
    void
    check(const std::string &name) const;
  };



  /// The RCR as a 0D boundary block, with the capacitor pressure as its
  /// internal variable. In steady mode C = 0 (svZeroDSolver).
  class WindkesselBC : public BoundaryCondition
  {
  public:
    WindkesselBC(const std::string &name, const RCRParameters &parameters);

    unsigned int
    n_internal_variables() const override;

    std::vector<std::string>
    internal_variable_names() const override;

    void
    assemble(const double time, LocalAssembler &a) const override;

    std::vector<const base::TimeSeries *>
    time_tables() const override;

    const RCRParameters parameters;
  };
} // namespace kessel::lumped

#endif
