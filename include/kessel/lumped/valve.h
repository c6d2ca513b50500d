#ifndef KESSEL_LUMPED_VALVE_H
#define KESSEL_LUMPED_VALVE_H

#include <kessel/lumped/block.h>

namespace kessel::lumped
{
  /**
   * A smooth diode (svZeroDSolver's ValveTanh): resistance
   * R = Rmin + (Rmax - Rmin) (1 + tanh(k (P_out - P_in))) / 2, low for
   * forward flow and high for backflow; P_in - P_out = R Q, Q_in = Q_out.
   * Rmin, Rmax in dyn s/cm^5, steepness k in cm^2/dyn. Its internal
   * unknown valve_status = (1 + tanh(k (P_out - P_in))) / 2 (0 open, 1
   * closed) is svZeroDSolver's, for output.
   */
  class ValveTanh : public Block
  {
  public:
    ValveTanh(const std::string &name,
              const double       minimum_resistance,
              const double       maximum_resistance,
              const double       steepness);

    unsigned int
    n_internal_variables() const override;

    std::vector<std::string>
    internal_variable_names() const override;

    void
    assemble(const double time, LocalAssembler &a) const override;

    const double minimum_resistance, maximum_resistance, steepness;
  };



  /**
   * svZeroDSolver's PiecewiseValve: P_in - P_out = R Q, Q_in = Q_out with
   * R = Rmin (dyn s/cm^5) while P_out < P_in and Rmax otherwise. The switch
   * is not differentiated (as in svZeroDSolver), so the run iterates as
   * svZeroDSolver does (Block::switches()).
   */
  class PiecewiseValve : public Block
  {
  public:
    PiecewiseValve(const std::string &name,
                   const double       minimum_resistance,
                   const double       maximum_resistance);

    void
    assemble(const double time, LocalAssembler &a) const override;

    bool
    switches() const override;

    const double minimum_resistance, maximum_resistance;
  };
} // namespace kessel::lumped

#endif
