#ifndef KESSEL_LUMPED_CLOSED_LOOP_H
#define KESSEL_LUMPED_CLOSED_LOOP_H

#include <kessel/lumped/block.h>

#include <array>

namespace kessel::lumped
{
  /**
   * svZeroDSolver's ClosedLoopRCR: an RCR whose distal end is a connection
   * (to the heart's inlet junction in a closed loop) instead of a fixed
   * pressure: C dP_c/dt = Q_in - Q_out, P_in - P_c = Rp Q_in,
   * P_c - P_out = Rd Q_out. Rp, Rd in dyn s/cm^5, C in cm^5/dyn; the
   * capacitor is off in the steady start.
   */
  class ClosedLoopRCR : public Block
  {
  public:
    ClosedLoopRCR(const std::string &name,
                  const double       Rp,
                  const double       C,
                  const double       Rd);

    unsigned int
    n_internal_variables() const override;

    std::vector<std::string>
    internal_variable_names() const override;

    void
    assemble(const double time, LocalAssembler &a) const override;

    const double Rp, C, Rd;
  };



  /**
   * svZeroDSolver's ClosedLoopCoronaryLeft/Right: a coronary bed
   * (Ra, Ram, Rv in dyn s/cm^5, Ca, Cim in cm^5/dyn) between the aorta and
   * the heart's inlet junction whose intramyocardial pressure is
   * `im` times the left (or right) ventricular pressure of the
   * ClosedLoopHeartAndPulmonary block (`iml`, `imr`).
   */
  class ClosedLoopCoronary : public Block
  {
  public:
    struct Parameters
    {
      double Ra = 0., Ram = 0., Rv = 0., Ca = 0., Cim = 0.;
    };

    ClosedLoopCoronary(const std::string &name,
                       const bool         left,
                       const Parameters  &parameters,
                       const std::string &heart,
                       const double       im);

    unsigned int
    n_internal_variables() const override;

    std::vector<std::string>
    internal_variable_names() const override;

    std::vector<std::pair<std::string, unsigned int>>
    foreign_variables() const override;

    void
    assemble(const double time, LocalAssembler &a) const override;

    const bool        left;
    const Parameters  parameters;
    const std::string heart;
    const double      im;
  };



  /**
   * svZeroDSolver's ClosedLoopHeartAndPulmonary: right atrium and
   * ventricle, pulmonary bed, left atrium and ventricle between the venous
   * return (inlet) and the aorta (outlet). Atria: wrapping-cosine
   * activation with exponential passive pressure; ventricles: the 25-mode
   * Fourier elastance scaled by Erv_s, Elv_s; four valves that close when
   * the pressure and the flow through them turn (their flows are then set
   * to zero after every Newton solve, as svZeroDSolver does). The
   * parameters are svZeroDSolver's, in its order and CGS units.
   */
  class ClosedLoopHeartPulmonary : public Block
  {
  public:
    /// svZeroDSolver's parameter names, in its order.
    static const std::array<std::string, 27> parameter_names;

    ClosedLoopHeartPulmonary(const std::string           &name,
                             const std::array<double, 27> parameters,
                             const double                 period);

    /// A parameter by its svZeroDSolver name.
    double
    parameter(const std::string &key) const;

    unsigned int
    n_internal_variables() const override;

    std::vector<std::string>
    internal_variable_names() const override;

    void
    assemble(const double time, LocalAssembler &a) const override;

    bool
    switches() const override;

    void
    post_solve(dealii::Vector<double> &y) const override;

    /// Local indices of the ventricular pressures (foreign variables of
    /// the closed-loop coronaries).
    static constexpr unsigned int P_LV = 13, P_RV = 6;

    const std::array<double, 27> parameters;
    const double                 period;

  private:
    /// Valve states of the last assembly (1 open, 0 closed) by local
    /// variable index of the valve's flow.
    mutable std::array<double, 16> valves;
  };
} // namespace kessel::lumped

#endif
