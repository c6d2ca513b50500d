#ifndef KESSEL_LUMPED_VALVE_H
#define KESSEL_LUMPED_VALVE_H

#include <kessel/lumped/block.h>

namespace kessel::lumped
{
  /**
   * A smooth diode (svZeroDSolver's ValveTanh): resistance
   * R = Rmin + (Rmax - Rmin) (1 + tanh(k (P_out - P_in))) / 2, low for
   * forward flow and high for backflow; P_in - P_out = R Q, Q_in = Q_out.
   * Rmin, Rmax in dyn s/cm^5, steepness k in cm^2/dyn.
   */
  class ValveTanh : public Block
  {
  public:
    ValveTanh(const std::string &name,
              const double       minimum_resistance,
              const double       maximum_resistance,
              const double       steepness);

    void
    assemble(const double time, LocalAssembler &a) const override;

    const double minimum_resistance, maximum_resistance, steepness;
  };
} // namespace kessel::lumped

#endif
