#ifndef KESSEL_LUMPED_BLOOD_VESSEL_H
#define KESSEL_LUMPED_BLOOD_VESSEL_H

#include <kessel/lumped/block.h>

namespace kessel::lumped
{
  /**
   * svZeroDSolver's BloodVessel: P_in -[R]-[S|Q_in|]- c -[L]- P_out with the
   * capacitor C from the node c to ground, so that
   * @f[ P_{in} - P_{out} - (R + S|Q_{in}|) Q_{in} - L \dot Q_{out} = 0,\quad
   *     Q_{in} - Q_{out} - C \tfrac{d}{dt}(P_{in} - R Q_{in} - S|Q_{in}|Q_{in})
   *     = 0. @f]
   * R in dyn s/cm^5, C in cm^5/dyn, L in dyn s^2/cm^5, S (stenosis
   * coefficient) in dyn s^2/cm^8.
   */
  class BloodVessel : public Block
  {
  public:
    BloodVessel(const std::string &name,
                const double       resistance,
                const double       capacitance,
                const double       inductance,
                const double       stenosis_coefficient);

    void
    assemble(const double time, LocalAssembler &a) const override;

    const double resistance, capacitance, inductance, stenosis_coefficient;
  };



  /**
   * svZeroDSolver's BloodVesselCRL: the capacitor at the inlet, then R, S
   * and L: P_in - P_out - (R + S|Q_out|) Q_out - L dQ_out/dt = 0 and
   * Q_in - Q_out - C dP_in/dt = 0. Same units as BloodVessel.
   */
  class BloodVesselCRL : public Block
  {
  public:
    BloodVesselCRL(const std::string &name,
                   const double       resistance,
                   const double       capacitance,
                   const double       inductance,
                   const double       stenosis_coefficient);

    void
    assemble(const double time, LocalAssembler &a) const override;

    const double resistance, capacitance, inductance, stenosis_coefficient;
  };



  /**
   * svZeroDSolver's BloodVesselRC (the pulmonary bed of the decomposed
   * closed loop): Cp dP_in/dt + (P_in - P_out) / Rpd - Q_in = 0,
   * Q_in = Q_out; Rpd in dyn s/cm^5, Cp in cm^5/dyn.
   */
  class BloodVesselRC : public Block
  {
  public:
    BloodVesselRC(const std::string &name,
                  const double       resistance,
                  const double       capacitance);

    void
    assemble(const double time, LocalAssembler &a) const override;

    const double resistance, capacitance;
  };
} // namespace kessel::lumped

#endif
