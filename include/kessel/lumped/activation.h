#ifndef KESSEL_LUMPED_ACTIVATION_H
#define KESSEL_LUMPED_ACTIVATION_H

#include <map>
#include <string>
#include <vector>

namespace kessel::lumped
{
  /**
   * The activation a(t) in [0, 1] of a heart chamber over the cardiac cycle,
   * as svZeroDSolver's chambers take it (`activation_function` with `type`
   * half_cosine, piecewise_cosine, two_hill, wrapping_cosine, fourier). The
   * formulas are svZeroDSolver's, so that its closed-loop cases are
   * reproduced to its tolerance: half_cosine (t_active, t_twitch in s),
   * piecewise_cosine (contract_start, relax_start, contract_duration,
   * relax_duration in s), two_hill (t_shift, tau_1, tau_2 in s, exponents
   * m1, m2; normalised to a maximum of 1 on a 1e-5 s grid),
   * wrapping_cosine (Tsa as a fraction of T, tpwave as T/tpwave) and the
   * 25-mode Fourier series of the ClosedLoopHeartAndPulmonary ventricle
   * (normalised to [0, 1]).
   */
  class Activation
  {
  public:
    /// Throws with @p where in the message on an unknown type or a missing
    /// or unknown parameter. @p period: the cardiac period T in s.
    Activation(const std::string                   &type,
               const std::map<std::string, double> &parameters,
               const double                         period,
               const std::string                   &where);

    /// a(t) at time @p time in s.
    double
    operator()(const double time) const;

    /// The parameter names a type takes (empty if the type is unknown).
    static std::vector<std::string>
    parameter_names(const std::string &type);

    /// The ClosedLoopHeartAndPulmonary ventricle's Fourier series at the
    /// time in the cycle @p t_in_cycle (not normalised).
    static double
    ventricle_fourier_series(const double t_in_cycle, const double period);

    /// The ClosedLoopHeartAndPulmonary atrium's wrapping cosine.
    static double
    wrapping_cosine(const double t_in_cycle,
                    const double period,
                    const double Tsa,
                    const double tpwave);

  private:
    std::string                   type;
    std::map<std::string, double> p;
    double                        period;
    double                        scale = 1., offset = 0.;
  };
} // namespace kessel::lumped

#endif
