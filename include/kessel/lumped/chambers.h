#ifndef KESSEL_LUMPED_CHAMBERS_H
#define KESSEL_LUMPED_CHAMBERS_H

#include <kessel/lumped/activation.h>
#include <kessel/lumped/block.h>

namespace kessel::lumped
{
  /**
   * svZeroDSolver's ChamberElastanceInductor: a heart chamber of volume V_c
   * (cm^3) with the time-varying elastance E(t) = Emin + (Emax - Emin) a(t)
   * (dyn/cm^5) and rest volume V_r(t) = Vrs + (1 - a(t)) (Vrd - Vrs), and
   * an outflow inductance L (`Impedance`, g/cm^4):
   * P_in = E (V_c - V_r), P_in - P_out = L dQ_out/dt,
   * Q_in - Q_out = dV_c/dt.
   *
   * With @p exponential (ChamberElastanceInductorExponential, the atria of
   * the decomposed closed loop) the passive part is exponential:
   * P_in = a Emax (V_c - Vaso) + (1 - a) Kxp (exp(Kxv (V_c - Vaso)) - 1),
   * Kxp in dyn/cm^2, Kxv in 1/cm^3, Vaso in cm^3.
   */
  class ChamberElastanceInductor : public Block
  {
  public:
    struct Parameters
    {
      double inductance = 0.;
      double Emax = 0., Emin = 0., Vrd = 0., Vrs = 0.;
      bool   exponential = false;
      double Kxp = 0., Kxv = 0., Vaso = 0.;
    };

    ChamberElastanceInductor(const std::string &name,
                             const Parameters  &parameters,
                             const Activation  &activation);

    unsigned int
    n_internal_variables() const override;

    std::vector<std::string>
    internal_variable_names() const override;

    void
    assemble(const double time, LocalAssembler &a) const override;

    const Parameters parameters;
    const Activation activation;
  };



  /**
   * svZeroDSolver's LinearElastanceChamber: P_in = (Epass + Emax a(t))
   * (V_c - Vrest), P_in = P_out, Q_in - Q_out = dV_c/dt. Elastances in
   * dyn/cm^5, Vrest in cm^3.
   */
  class LinearElastanceChamber : public Block
  {
  public:
    LinearElastanceChamber(const std::string &name,
                           const double       Emax,
                           const double       Epass,
                           const double       Vrest,
                           const Activation  &activation);

    unsigned int
    n_internal_variables() const override;

    std::vector<std::string>
    internal_variable_names() const override;

    void
    assemble(const double time, LocalAssembler &a) const override;

    const double     Emax, Epass, Vrest;
    const Activation activation;
  };



  /**
   * svZeroDSolver's ChamberSphere: a spherical chamber with a thin
   * hyperelastic wall (Mooney-Rivlin W1, W2 in dyn/cm^2, viscosity eta in
   * dyn s/cm^2), wall density rho (g/cm^3), thickness thick0 and radius
   * radius0 (cm) at rest, and active stress tau (dyn/cm^2) driven towards
   * sigma_max by the activation
   * alpha(t) = alpha_max f + alpha_min (1 - f), f = S+(t - tsys) S-(t - tdias)
   * with tanh steps of width `steepness` (s). Internal unknowns: radius
   * change (cm), wall velocity (cm/s), wall stress, active stress
   * (dyn/cm^2) and volume (cm^3).
   */
  class ChamberSphere : public Block
  {
  public:
    struct Parameters
    {
      double rho = 0., thick0 = 0., radius0 = 0., W1 = 0., W2 = 0., eta = 0.;
      double sigma_max = 0., alpha_max = 0., alpha_min = 0.;
      double tsys = 0., tdias = 0., steepness = 0.;
    };

    explicit ChamberSphere(const std::string &name,
                           const Parameters  &parameters);

    unsigned int
    n_internal_variables() const override;

    std::vector<std::string>
    internal_variable_names() const override;

    void
    assemble(const double time, LocalAssembler &a) const override;

    void
    set_cardiac_period(const double period) override;

    const Parameters parameters;

  private:
    double period = 1.;
  };
} // namespace kessel::lumped

#endif
