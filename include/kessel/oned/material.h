#ifndef KESSEL_ONED_MATERIAL_H
#define KESSEL_ONED_MATERIAL_H

#include <cmath>
#include <string>

namespace kessel::oned
{
  /**
   * A vessel wall law P(S; S0) and the blood properties (CGS: rho in g/cm^3,
   * mu in g/(cm s), pressures in dyn/cm^2, areas in cm^2):
   * - Olufsen: P = Pref + (4/3)(Eh/r0)(1 - sqrt(S0/S)),
   *   Eh/r0 = k1 e^{k2 r0} + k3 (k1, k3 in dyn/cm^2, k2 in 1/cm),
   *   r0 = sqrt(S0/pi);
   * - linear (svOneDSolver LINEAR): P = Pref + (4/3) EHR (1 - sqrt(S0/S))
   *   with a constant EHR = Eh/r0 (dyn/cm^2);
   * - tube law (Boileau et al. 2015): P = Pref + beta (sqrt(S) - sqrt(S0)),
   *   beta in dyn/cm^3;
   * - membrane: the tube law of a thin linear-elastic wall free to stretch
   *   axially, as the 3D model's coupled momentum method (hoop stress p r /
   *   h, strain dr/r0): beta = sqrt(pi) E h / S0 with a constant E h
   *   (dyn/cm), so that c0 = sqrt(E h / (2 rho r0)) (Moens-Korteweg).
   * The velocity profile exponent zeta (2 for a parabola) sets the momentum
   * flux coefficient alpha = (zeta + 2)/(zeta + 1) and the viscous loss
   * N = 2 pi nu (zeta + 2).
   *
   * Evaluated through templates so that automatic differentiation gives the
   * exact Jacobian.
   */
  struct Material
  {
    enum class Law
    {
      olufsen,
      linear,
      tube_law,
      membrane
    };

    std::string name;
    Law         law                = Law::olufsen;
    double      density            = 1.06;
    double      viscosity          = 0.04;
    double      reference_pressure = 0.;
    double      profile_exponent   = 2.;
    double      k1 = 0., k2 = 0., k3 = 0.;
    /// Eh/r0 of the linear law, beta of the tube law, or E h of the
    /// membrane (dyn/cm).
    double stiffness = 0.;

    /// Eh/r0 (olufsen, linear, membrane) at reference area S0.
    double
    eh_over_r0(const double S0) const
    {
      if (law == Law::linear)
        return stiffness;
      if (law == Law::membrane)
        return stiffness / std::sqrt(S0 / M_PI);
      return k1 * std::exp(k2 * std::sqrt(S0 / M_PI)) + k3;
    }

    /// beta of the tube law and of the membrane (dyn/cm^3) at S0.
    double
    beta(const double S0) const
    {
      return law == Law::membrane ? std::sqrt(M_PI) * stiffness / S0 :
                                    stiffness;
    }

    template <typename Number>
    Number
    pressure(const Number &S, const double S0) const
    {
      using std::sqrt;
      if (law == Law::tube_law || law == Law::membrane)
        return reference_pressure + beta(S0) * (sqrt(S) - std::sqrt(S0));
      return reference_pressure +
             4. / 3. * eh_over_r0(S0) * (1. - std::sqrt(S0) / sqrt(S));
    }

    /// dP/dS at fixed S0.
    template <typename Number>
    Number
    dpressure_dS(const Number &S, const double S0) const
    {
      using std::sqrt;
      if (law == Law::tube_law || law == Law::membrane)
        return beta(S0) / (2. * sqrt(S));
      return 2. / 3. * eh_over_r0(S0) * std::sqrt(S0) / (S * sqrt(S));
    }

    /// dP/dS0 at fixed S (the source term of a tapering vessel).
    template <typename Number>
    Number
    dpressure_dS0(const Number &S, const double S0) const
    {
      using std::sqrt;
      if (law == Law::tube_law)
        return Number(-stiffness / (2. * std::sqrt(S0)));
      if (law == Law::membrane) // beta(S0) = sqrt(pi) E h / S0
        return -beta(S0) / S0 * (sqrt(S) - std::sqrt(S0)) -
               beta(S0) / (2. * std::sqrt(S0));
      const double dK_dS0 = law == Law::linear ?
                              0. :
                              k1 * k2 * std::exp(k2 * std::sqrt(S0 / M_PI)) /
                                (2. * std::sqrt(M_PI * S0));
      return 4. / 3. *
             (dK_dS0 * (1. - std::sqrt(S0) / sqrt(S)) -
              eh_over_r0(S0) / (2. * std::sqrt(S0) * sqrt(S)));
    }

    /// The area at pressure P (inverse wall law).
    double
    area(const double P, const double S0) const
    {
      if (law == Law::tube_law || law == Law::membrane)
        {
          const double r = (P - reference_pressure) / beta(S0) + std::sqrt(S0);
          return r * r;
        }
      const double x =
        1. - (P - reference_pressure) / (4. / 3. * eh_over_r0(S0));
      return S0 / (x * x);
    }

    /// Wave speed c0 = sqrt((S/rho) dP/dS) at S = S0, in cm/s.
    double
    wave_speed(const double S0) const
    {
      return std::sqrt(S0 / density * dpressure_dS(S0, S0));
    }

    double
    momentum_coefficient() const
    {
      return (profile_exponent + 2.) / (profile_exponent + 1.);
    }

    /// N in N Q / S, in cm^2/s.
    double
    viscous_loss() const
    {
      return 2. * M_PI * viscosity / density * (profile_exponent + 2.);
    }
  };
} // namespace kessel::oned

#endif
