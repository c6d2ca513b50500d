#include <deal.II/base/exceptions.h>

#include <kessel/lumped/windkessel.h>

#include <cmath>

namespace kessel::lumped
{
  double
  RCRParameters::time_constant() const
  {
    return distal_resistance * capacitance;
  }



  double
  RCRParameters::capacitor_step(const double capacitor_pressure,
                                const double flow_start,
                                const double flow_end,
                                const double h) const
  {
    if (h <= 0.) // a jump of the flow record: the capacitor is continuous
      return capacitor_pressure;
    const double tau   = time_constant();
    const double Rd    = distal_resistance;
    const double slope = (flow_end - flow_start) / h;
    return distal_pressure + Rd * flow_start + Rd * slope * (h - tau) +
           (capacitor_pressure - distal_pressure - Rd * flow_start +
            Rd * slope * tau) *
             std::exp(-h / tau);
  }



  std::vector<double>
  RCRParameters::periodic_capacitor_pressure(
    const std::vector<double> &times,
    const std::vector<double> &flow) const
  {
    AssertThrow(times.size() == flow.size() && times.size() >= 2,
                dealii::ExcMessage("The periodic RCR state needs at least two "
                                   "flow samples with one time each."));
    // One period from P_c(0) = 0 gives b; a = e^{-T/tau}.
    double pc = 0.;
    for (std::size_t k = 0; k + 1 < times.size(); ++k)
      pc = capacitor_step(pc, flow[k], flow[k + 1], times[k + 1] - times[k]);
    const double a =
      std::exp(-(times.back() - times.front()) / time_constant());
    std::vector<double> periodic(times.size());
    periodic[0] = pc / (1. - a);
    for (std::size_t k = 0; k + 1 < times.size(); ++k)
      periodic[k + 1] = capacitor_step(periodic[k],
                                       flow[k],
                                       flow[k + 1],
                                       times[k + 1] - times[k]);
    return periodic;
  }



  void
  RCRParameters::check(const std::string &name) const
  {
    AssertThrow(std::isfinite(proximal_resistance) && proximal_resistance >= 0.,
                dealii::ExcMessage("RCR '" + name +
                                   "': Rp must be >= 0 dyn s/cm^5."));
    AssertThrow(std::isfinite(capacitance) && capacitance > 0.,
                dealii::ExcMessage("RCR '" + name +
                                   "': C must be > 0 cm^5/dyn."));
    AssertThrow(std::isfinite(distal_resistance) && distal_resistance > 0.,
                dealii::ExcMessage("RCR '" + name +
                                   "': Rd must be > 0 dyn s/cm^5."));
    AssertThrow(std::isfinite(distal_pressure),
                dealii::ExcMessage("RCR '" + name + "': Pd is not finite."));
  }



  WindkesselBC::WindkesselBC(const std::string   &name,
                             const RCRParameters &parameters)
    : BoundaryCondition(name, "RCR")
    , parameters(parameters)
  {}



  unsigned int
  WindkesselBC::n_internal_variables() const
  {
    return 1;
  }



  std::vector<std::string>
  WindkesselBC::internal_variable_names() const
  {
    return {"pressure_c"};
  }



  void
  WindkesselBC::assemble(const double, LocalAssembler &a) const
  {
    constexpr unsigned int P_c = 2;
    const double           Rp  = parameters.proximal_resistance;
    const double           Rd  = parameters.distal_resistance;
    const double           C   = steady ? 0. : parameters.capacitance;
    // P - Rp Q - P_c = 0
    a.linear_y(0, P, 1.);
    a.linear_y(0, Q, -Rp);
    a.linear_y(0, P_c, -1.);
    // Rd Q - P_c + Pd - Rd C dP_c/dt = 0
    a.linear_y(1, Q, Rd);
    a.linear_y(1, P_c, -1.);
    a.residual(1, parameters.distal_pressure);
    a.linear_ydot(1, P_c, -Rd * C);
  }
} // namespace kessel::lumped
