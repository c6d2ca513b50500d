#ifndef KESSEL_LUMPED_JUNCTIONS_H
#define KESSEL_LUMPED_JUNCTIONS_H

#include <kessel/lumped/block.h>

#include <vector>

namespace kessel::lumped
{
  /**
   * NORMAL_JUNCTION: mass conservation (sum of inflows = sum of outflows)
   * and one static pressure at every connection (each equals the first
   * inlet's pressure).
   */
  class Junction : public Block
  {
  public:
    explicit Junction(const std::string &name);

    void
    assemble(const double time, LocalAssembler &a) const override;
  };



  /**
   * resistive_junction: a common internal pressure P_c with one resistance
   * per connection (R_i in dyn s/cm^5): P_in,i - R_i Q_in,i = P_c at inlets,
   * P_c - R_j Q_out,j = P_out,j at outlets, and mass conservation.
   */
  class ResistiveJunction : public Block
  {
  public:
    ResistiveJunction(const std::string         &name,
                      const std::vector<double> &resistances);

    unsigned int
    n_internal_variables() const override;

    std::vector<std::string>
    internal_variable_names() const override;

    void
    assemble(const double time, LocalAssembler &a) const override;

  private:
    std::vector<double> resistances;
  };



  /**
   * BloodVesselJunction: one inlet, N outlets, each outlet branch with its
   * own resistance R_i, inductance L_i and stenosis coefficient S_i:
   * P_in - P_out,i - (R_i + S_i|Q_out,i|) Q_out,i - L_i dQ_out,i/dt = 0,
   * plus mass conservation. Units as in BloodVessel.
   */
  class BloodVesselJunction : public Block
  {
  public:
    BloodVesselJunction(const std::string         &name,
                        const std::vector<double> &resistances,
                        const std::vector<double> &inductances,
                        const std::vector<double> &stenosis_coefficients);

    void
    assemble(const double time, LocalAssembler &a) const override;

  private:
    std::vector<double> resistances, inductances, stenosis_coefficients;
  };
} // namespace kessel::lumped

#endif
