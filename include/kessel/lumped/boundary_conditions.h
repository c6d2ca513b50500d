#ifndef KESSEL_LUMPED_BOUNDARY_CONDITIONS_H
#define KESSEL_LUMPED_BOUNDARY_CONDITIONS_H

#include <kessel/base/time_series.h>
#include <kessel/lumped/block.h>

namespace kessel::lumped
{
  /**
   * A boundary block touching one connection. Its local variables are the
   * pressure and flow of that connection; the flow is positive from the
   * upstream to the downstream block (into the network at an inlet, out of
   * it at an outlet).
   */
  class BoundaryCondition : public Block
  {
  public:
    using Block::Block;

  protected:
    /// A time table at time t, or its sample mean in steady mode (the
    /// svZeroDSolver steady start).
    double
    evaluate(const base::TimeSeries &table, const double time) const;

    static constexpr unsigned int P = 0, Q = 1;
  };



  /// FLOW: prescribed flow Q(t) in cm^3/s.
  class FlowBC : public BoundaryCondition
  {
  public:
    FlowBC(const std::string &name, const base::TimeSeries &flow);

    void
    assemble(const double time, LocalAssembler &a) const override;

    std::vector<const base::TimeSeries *>
    time_tables() const override;

    const base::TimeSeries flow;
  };



  /// PRESSURE: prescribed pressure P(t) in dyn/cm^2.
  class PressureBC : public BoundaryCondition
  {
  public:
    PressureBC(const std::string &name, const base::TimeSeries &pressure);

    void
    assemble(const double time, LocalAssembler &a) const override;

    std::vector<const base::TimeSeries *>
    time_tables() const override;

    const base::TimeSeries pressure;
  };



  /// RESISTANCE: P - R Q = Pd, R in dyn s/cm^5, Pd in dyn/cm^2.
  class ResistanceBC : public BoundaryCondition
  {
  public:
    ResistanceBC(const std::string      &name,
                 const base::TimeSeries &resistance,
                 const base::TimeSeries &distal_pressure);

    void
    assemble(const double time, LocalAssembler &a) const override;

    std::vector<const base::TimeSeries *>
    time_tables() const override;

    const base::TimeSeries resistance, distal_pressure;
  };
} // namespace kessel::lumped

#endif
