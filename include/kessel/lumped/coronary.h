#ifndef KESSEL_LUMPED_CORONARY_H
#define KESSEL_LUMPED_CORONARY_H

#include <kessel/base/time_series.h>
#include <kessel/lumped/boundary_conditions.h>

#include <optional>

namespace kessel::lumped
{
  /**
   * The open-loop coronary outlet (Kim et al. 2010; svZeroDSolver's
   * CORONARY): P_in -[Ra]- Ca to ground -[Ram]- Cim to Pim(t) -[Rv]- Pv.
   * Resistances in dyn s/cm^5, capacitances in cm^5/dyn, pressures in
   * dyn/cm^2. The internal variable is the volume V_im of Cim (cm^3). As in
   * svZeroDSolver, the intramyocardial pressure enters relative to its value
   * Pim_0 at the start of the transient run, and the Cim pressure relative to
   * the start state (initialize()), and dPim/dt is not used.
   */
  class CoronaryBC : public BoundaryCondition
  {
  public:
    struct Parameters
    {
      double           Ra = 0., Ram = 0., Rv = 0., Ca = 0., Cim = 0., Pv = 0.;
      base::TimeSeries Pim;

      /**
       * svZeroDSolver's CORONARY_VAR_RES: the microvascular resistance
       * varies over the cycle, sqrt(Ram) = sqrt(min) + (sqrt(max) -
       * sqrt(min)) e(t) with e rising as a half cosine over T_vc (s) from
       * the cycle's start and falling over T_vr (s). Ram then is unused.
       */
      struct VariableResistance
      {
        double minimum = 0., maximum = 0., T_vc = 0., T_vr = 0.;
      };
      std::optional<VariableResistance> variable_Ram;

      /// Ram at @p time (s) of a cycle of @p period (s), in dyn s/cm^5.
      double
      Ram_at(const double time, const double period) const;
    };

    CoronaryBC(const std::string &name, const Parameters &parameters);

    unsigned int
    n_internal_variables() const override;

    std::vector<std::string>
    internal_variable_names() const override;

    void
    initialize(const double               time,
               const std::vector<double> &local_y,
               const std::vector<double> &local_ydot) override;

    void
    assemble(const double time, LocalAssembler &a) const override;

    std::vector<const base::TimeSeries *>
    time_tables() const override;

    void
    set_cardiac_period(const double period) override;

    const Parameters parameters;

  private:
    double Pim_0   = 0.;
    double P_Cim_0 = 0.;
    double period  = 1.;
  };
} // namespace kessel::lumped

#endif
