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



  bool
  RCRParameters::has_distal_pressure_table() const
  {
    return !distal_pressure_table.is_constant();
  }



  double
  RCRParameters::distal_pressure_at(const double t) const
  {
    return has_distal_pressure_table() ? distal_pressure_table.value(t) :
                                         distal_pressure;
  }



  double
  RCRParameters::mean_distal_pressure() const
  {
    return has_distal_pressure_table() ? distal_pressure_table.time_average() :
                                         distal_pressure;
  }



  double
  RCRParameters::capacitor_step_at(const double capacitor_pressure,
                                   const double flow_start,
                                   const double flow_end,
                                   const double t0,
                                   const double h) const
  {
    if (!has_distal_pressure_table())
      return capacitor_step(capacitor_pressure, flow_start, flow_end, h);
    if (h <= 0.)
      return capacitor_pressure;
    // C dPc/dt = Q - (Pc - Pd)/Rd: Pc relaxes with tau towards the forcing
    // g = Pd + Rd Q, linear over the step.
    const double tau   = time_constant();
    const double Rd    = distal_resistance;
    const double g0    = distal_pressure_at(t0) + Rd * flow_start;
    const double g1    = distal_pressure_at(t0 + h) + Rd * flow_end;
    const double slope = (g1 - g0) / h;
    return g0 + slope * (h - tau) +
           (capacitor_pressure - g0 + slope * tau) * std::exp(-h / tau);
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
      pc = capacitor_step_at(
        pc, flow[k], flow[k + 1], times[k], times[k + 1] - times[k]);
    const double a =
      std::exp(-(times.back() - times.front()) / time_constant());
    std::vector<double> periodic(times.size());
    periodic[0] = pc / (1. - a);
    for (std::size_t k = 0; k + 1 < times.size(); ++k)
      periodic[k + 1] = capacitor_step_at(
        periodic[k], flow[k], flow[k + 1], times[k], times[k + 1] - times[k]);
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
  WindkesselBC::assemble(const double time, LocalAssembler &a) const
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
    a.residual(1, parameters.distal_pressure_at(time));
    a.linear_ydot(1, P_c, -Rd * C);
  }



  std::vector<const base::TimeSeries *>
  WindkesselBC::time_tables() const
  {
    return {&parameters.distal_pressure_table};
  }
} // namespace kessel::lumped
