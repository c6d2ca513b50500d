#include <kessel/lumped/boundary_conditions.h>

namespace kessel::lumped
{
  double
  BoundaryCondition::evaluate(const base::TimeSeries &table,
                              const double            time) const
  {
    return steady ? table.sample_mean() : table.value(time);
  }



  FlowBC::FlowBC(const std::string &name, const base::TimeSeries &flow)
    : BoundaryCondition(name, "FLOW")
    , flow(flow)
  {}



  void
  FlowBC::assemble(const double time, LocalAssembler &a) const
  {
    a.linear_y(0, Q, 1.);
    a.residual(0, -evaluate(flow, time));
  }



  PressureBC::PressureBC(const std::string      &name,
                         const base::TimeSeries &pressure)
    : BoundaryCondition(name, "PRESSURE")
    , pressure(pressure)
  {}



  void
  PressureBC::assemble(const double time, LocalAssembler &a) const
  {
    a.linear_y(0, P, 1.);
    a.residual(0, -evaluate(pressure, time));
  }



  ResistanceBC::ResistanceBC(const std::string      &name,
                             const base::TimeSeries &resistance,
                             const base::TimeSeries &distal_pressure)
    : BoundaryCondition(name, "RESISTANCE")
    , resistance(resistance)
    , distal_pressure(distal_pressure)
  {}



  void
  ResistanceBC::assemble(const double time, LocalAssembler &a) const
  {
    a.linear_y(0, P, 1.);
    a.linear_y(0, Q, -evaluate(resistance, time));
    a.residual(0, -evaluate(distal_pressure, time));
  }



  std::vector<const base::TimeSeries *>
  FlowBC::time_tables() const
  {
    return {&flow};
  }



  std::vector<const base::TimeSeries *>
  PressureBC::time_tables() const
  {
    return {&pressure};
  }



  std::vector<const base::TimeSeries *>
  ResistanceBC::time_tables() const
  {
    return {&resistance, &distal_pressure};
  }
} // namespace kessel::lumped
