#ifndef KESSEL_COUPLING_LINEAR_OUTLET_H
#define KESSEL_COUPLING_LINEAR_OUTLET_H

#include <kessel/coupling/outlet_model.h>
#include <kessel/lumped/linear_outlet.h>

namespace kessel::coupling
{
  /**
   * Any linear 0D outlet network (a coronary, ...) as the outlet of a 1D or
   * 3D model, stepped exactly for a flow linear over the step and sources
   * linear between their table samples (lumped::LinearOutlet::interval(),
   * as the RCROutlet is for its flow): P(Q_{n+1}) is
   * affine in Q_{n+1}, so the implicit coupling's dP/dQ is exact and
   * constant over a step.
   */
  class LinearNetworkOutlet : public OutletModel
  {
  public:
    /// @p state: the network's states at the start (capacitor pressures).
    LinearNetworkOutlet(const lumped::LinearOutlet   &system,
                        const dealii::Vector<double> &state);
    /// At rest: the steady state of Q = 0 and the sources at t = 0.
    explicit LinearNetworkOutlet(const lumped::LinearOutlet &system);

    void
    begin_step(const double time,
               const double dt,
               const double flow_start) override;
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

    const dealii::Vector<double> &
    state() const;
    /// Resets the states between steps (initial conditions).
    void
    set_state(const dealii::Vector<double> &state);

    const lumped::LinearOutlet system;

  private:
    /// The state at the step end for the flow @p flow_end.
    dealii::Vector<double>
    end_state(const double flow_end) const;

    dealii::Vector<double> x;
    /// The step's end state is base + slope Q_{n+1}.
    dealii::Vector<double> base, slope;
    std::vector<double>    s1;
  };
} // namespace kessel::coupling

#endif
