#ifndef KESSEL_COUPLING_OUTLET_MODEL_H
#define KESSEL_COUPLING_OUTLET_MODEL_H

#include <kessel/base/time_series.h>
#include <kessel/lumped/windkessel.h>

#include <iosfwd>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace kessel::coupling
{
  /**
   * The one interface through which the 1D and 3D solvers see a 0D outlet
   * model: over a step t_n -> t_n + dt, the outlet pressure is a function
   * P(Q_{n+1}) of the flow at the step end (cm^3/s out of the model ->
   * dyn/cm^2), with derivative dP/dQ for the implicit coupling. The internal
   * state advances only when the step converged (commit), so Newton
   * iterations and rejected steps leave it untouched.
   */
  class OutletModel
  {
  public:
    virtual ~OutletModel() = default;

    /// Starts a step from t_n (s) of length dt (s); @p flow_start is Q_n.
    virtual void
    begin_step(const double time, const double dt, const double flow_start);

    /// P(Q_{n+1}) for the current step.
    virtual double
    pressure(const double flow_end) const = 0;

    /// dP/dQ_{n+1} for the current step.
    virtual double
    dpressure_dflow(const double flow_end) const = 0;

    /// Accepts the step with its final flow.
    virtual void
    commit(const double flow_end);

    /// The internal states by name (capacitor pressures in dyn/cm^2), for
    /// outlet_states.csv; none for a resistance or a prescribed pressure.
    virtual std::vector<std::pair<std::string, double>>
    states() const;

    /// Internal state (capacitor pressure, ...) for checkpoints and output.
    virtual void
    save(std::ostream &out) const;
    virtual void
    load(std::istream &in);

  protected:
    double step_time = 0., step_size = 0., step_flow_start = 0.;
  };



  /// P = Pd + R Q (R in dyn s/cm^5, Pd in dyn/cm^2; both may vary in time).
  class ResistanceOutlet : public OutletModel
  {
  public:
    ResistanceOutlet(const base::TimeSeries &resistance,
                     const base::TimeSeries &distal_pressure);
    double
    pressure(const double flow_end) const override;
    double
    dpressure_dflow(const double flow_end) const override;

  private:
    base::TimeSeries resistance, distal_pressure;
  };



  /// A prescribed pressure P(t) (dyn/cm^2).
  class PressureOutlet : public OutletModel
  {
  public:
    explicit PressureOutlet(const base::TimeSeries &pressure);
    double
    pressure(const double flow_end) const override;
    double
    dpressure_dflow(const double flow_end) const override;

  private:
    base::TimeSeries prescribed;
  };



  /**
   * The RCR, stepped exactly for a flow linear over the step
   * (lumped::RCRParameters::capacitor_step): P(Q_{n+1}) = Rp Q_{n+1} +
   * P_c(t_{n+1}), which is affine in Q_{n+1} with
   * dP/dQ = Rp + Rd (1 - (1 - e^{-h/tau}) tau / h).
   */
  class RCROutlet : public OutletModel
  {
  public:
    RCROutlet(const lumped::RCRParameters &parameters,
              const double                 capacitor_pressure);
    double
    pressure(const double flow_end) const override;
    double
    dpressure_dflow(const double flow_end) const override;
    void
    commit(const double flow_end) override;
    std::vector<std::pair<std::string, double>>
    states() const override;
    void
    save(std::ostream &out) const override;
    void
    load(std::istream &in) override;

    double
    capacitor_pressure() const;

    /// Resets the capacitor pressure (dyn/cm^2) between steps: initial
    /// conditions and the outlet-state acceleration of periodic runs.
    void
    set_capacitor_pressure(double pressure);

    const lumped::RCRParameters parameters;

  private:
    double pc;
  };
} // namespace kessel::coupling

#endif
