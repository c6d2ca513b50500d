#include <kessel/coupling/outlet_model.h>

#include <cmath>
#include <istream>
#include <ostream>

namespace kessel::coupling
{
  void
  OutletModel::begin_step(const double time,
                          const double dt,
                          const double flow_start)
  {
    step_time       = time;
    step_size       = dt;
    step_flow_start = flow_start;
  }



  void
  OutletModel::commit(const double)
  {}



  std::vector<std::pair<std::string, double>>
  OutletModel::states() const
  {
    return {};
  }



  void
  OutletModel::save(std::ostream &) const
  {}



  void
  OutletModel::load(std::istream &)
  {}



  ResistanceOutlet::ResistanceOutlet(const base::TimeSeries &resistance,
                                     const base::TimeSeries &distal_pressure)
    : resistance(resistance)
    , distal_pressure(distal_pressure)
  {}



  double
  ResistanceOutlet::pressure(const double flow_end) const
  {
    const double t = step_time + step_size;
    return distal_pressure.value(t) + resistance.value(t) * flow_end;
  }



  double
  ResistanceOutlet::dpressure_dflow(const double) const
  {
    return resistance.value(step_time + step_size);
  }



  PressureOutlet::PressureOutlet(const base::TimeSeries &pressure)
    : prescribed(pressure)
  {}



  double
  PressureOutlet::pressure(const double) const
  {
    return prescribed.value(step_time + step_size);
  }



  double
  PressureOutlet::dpressure_dflow(const double) const
  {
    return 0.;
  }



  RCROutlet::RCROutlet(const lumped::RCRParameters &parameters,
                       const double                 capacitor_pressure)
    : parameters(parameters)
    , pc(capacitor_pressure)
  {
    parameters.check("outlet");
  }



  double
  RCROutlet::pressure(const double flow_end) const
  {
    return parameters.proximal_resistance * flow_end +
           parameters.capacitor_step_at(
             pc, step_flow_start, flow_end, step_time, step_size);
  }



  double
  RCROutlet::dpressure_dflow(const double) const
  {
    const double h   = step_size;
    const double tau = parameters.time_constant();
    return parameters.proximal_resistance +
           parameters.distal_resistance *
             (1. - (1. - std::exp(-h / tau)) * tau / h);
  }



  void
  RCROutlet::set_capacitor_pressure(const double pressure)
  {
    pc = pressure;
  }



  void
  RCROutlet::commit(const double flow_end)
  {
    pc = parameters.capacitor_step_at(
      pc, step_flow_start, flow_end, step_time, step_size);
  }



  std::vector<std::pair<std::string, double>>
  RCROutlet::states() const
  {
    return {{"Pc", pc}};
  }



  void
  RCROutlet::save(std::ostream &out) const
  {
    out.precision(17);
    out << pc << '\n';
  }



  void
  RCROutlet::load(std::istream &in)
  {
    in >> pc;
  }



  double
  RCROutlet::capacitor_pressure() const
  {
    return pc;
  }
} // namespace kessel::coupling
