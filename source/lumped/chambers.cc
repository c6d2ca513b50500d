#include <deal.II/base/numbers.h>

#include <kessel/lumped/chambers.h>

#include <algorithm>
#include <cmath>

namespace kessel::lumped
{
  namespace
  {
    constexpr unsigned int P_in = 0, Q_in = 1, P_out = 2, Q_out = 3;
  }



  ChamberElastanceInductor::ChamberElastanceInductor(
    const std::string &name,
    const Parameters  &parameters,
    const Activation  &activation)
    : Block(name,
            parameters.exponential ? "ChamberElastanceInductorExponential" :
                                     "ChamberElastanceInductor")
    , parameters(parameters)
    , activation(activation)
  {}



  unsigned int
  ChamberElastanceInductor::n_internal_variables() const
  {
    return 1;
  }



  std::vector<std::string>
  ChamberElastanceInductor::internal_variable_names() const
  {
    return {"Vc"};
  }



  void
  ChamberElastanceInductor::assemble(const double time, LocalAssembler &a) const
  {
    constexpr unsigned int V = 4;
    const auto            &p = parameters;
    const double           s = activation(time);
    a.linear_y(0, P_in, 1.);
    if (p.exponential)
      {
        const double e   = std::exp(p.Kxv * (a.y(V) - p.Vaso));
        const double psi = p.Kxp * (e - 1.);
        a.linear_y(0, V, -s * p.Emax);
        a.residual(0, s * p.Emax * p.Vaso + psi * (s - 1.));
        a.d_dy(0, V, p.Kxp * p.Kxv * e * (s - 1.));
      }
    else
      {
        const double E      = (p.Emax - p.Emin) * s + p.Emin;
        const double V_rest = (1. - s) * (p.Vrd - p.Vrs) + p.Vrs;
        a.linear_y(0, V, -E);
        a.residual(0, E * V_rest);
      }
    a.linear_y(1, P_in, 1.);
    a.linear_y(1, P_out, -1.);
    a.linear_ydot(1, Q_out, -p.inductance);
    a.linear_y(2, Q_in, 1.);
    a.linear_y(2, Q_out, -1.);
    a.linear_ydot(2, V, -1.);
  }



  LinearElastanceChamber::LinearElastanceChamber(const std::string &name,
                                                 const double       Emax,
                                                 const double       Epass,
                                                 const double       Vrest,
                                                 const Activation  &activation)
    : Block(name, "LinearElastanceChamber")
    , Emax(Emax)
    , Epass(Epass)
    , Vrest(Vrest)
    , activation(activation)
  {}



  unsigned int
  LinearElastanceChamber::n_internal_variables() const
  {
    return 1;
  }



  std::vector<std::string>
  LinearElastanceChamber::internal_variable_names() const
  {
    return {"Vc"};
  }



  void
  LinearElastanceChamber::assemble(const double time, LocalAssembler &a) const
  {
    constexpr unsigned int V = 4;
    const double           E = Epass + Emax * activation(time);
    a.linear_y(0, P_in, 1.);
    a.linear_y(0, V, -E);
    a.residual(0, E * Vrest);
    a.linear_y(1, P_in, 1.);
    a.linear_y(1, P_out, -1.);
    a.linear_y(2, Q_in, 1.);
    a.linear_y(2, Q_out, -1.);
    a.linear_ydot(2, V, -1.);
  }



  ChamberSphere::ChamberSphere(const std::string &name,
                               const Parameters  &parameters)
    : Block(name, "ChamberSphere")
    , parameters(parameters)
  {}



  void
  ChamberSphere::set_cardiac_period(const double T)
  {
    period = T;
  }



  unsigned int
  ChamberSphere::n_internal_variables() const
  {
    return 5;
  }



  std::vector<std::string>
  ChamberSphere::internal_variable_names() const
  {
    return {"radius", "velo", "stress", "tau", "volume"};
  }



  void
  ChamberSphere::assemble(const double time, LocalAssembler &a) const
  {
    constexpr unsigned int radius = 4, velo = 5, stress = 6, tau = 7,
                           volume = 8;
    constexpr double pi           = dealii::numbers::PI;
    const auto      &p            = parameters;

    const double t        = std::fmod(time, period);
    const double S_plus   = 0.5 * (1. + std::tanh((t - p.tsys) / p.steepness));
    const double S_minus  = 0.5 * (1. - std::tanh((t - p.tdias) / p.steepness));
    const double f        = S_plus * S_minus;
    const double act_t    = p.alpha_max * f + p.alpha_min * (1. - f);
    const double act      = std::abs(act_t);
    const double act_plus = std::max(act_t, 0.);

    const double r    = a.y(radius);
    const double rdot = a.ydot(radius);
    const double R    = r + p.radius0;
    const double r0   = p.radius0;
    const double Pout = a.y(P_out);
    const double sig  = a.y(stress);

    // Momentum of the wall.
    a.linear_ydot(0, velo, p.rho * p.thick0);
    a.residual(0, R * (-Pout * R + sig * p.thick0) / (r0 * r0));
    a.d_dy(0, P_out, -R * R / (r0 * r0));
    a.d_dy(0, radius, (-2. * Pout * R + sig * p.thick0) / (r0 * r0));
    a.d_dy(0, stress, p.thick0 * R / (r0 * r0));

    // Wall stress: passive (hyperelastic, viscous) plus active.
    a.linear_y(1, stress, -1.);
    a.linear_y(1, tau, 1.);
    const double r0_12 = std::pow(r0, 12), R_12 = std::pow(R, 12);
    a.residual(1,
               2. *
                 (rdot * p.eta * (2. * r0_12 + R_12) +
                  2. * std::pow(R, 5) * (-std::pow(r0, 6) + std::pow(R, 6)) *
                    (p.W1 * r0 * r0 + p.W2 * R * R)) /
                 (r0 * r0 * std::pow(R, 11)));
    a.d_dy(1,
           radius,
           24. * p.W1 * std::pow(r0, 6) / std::pow(R, 7) +
             8. * p.W2 * r / (r0 * r0) +
             16. * p.W2 * std::pow(r0, 4) / std::pow(R, 5) + 8. * p.W2 / r0 -
             44. * rdot * p.eta * std::pow(r0, 10) / R_12 +
             2. * rdot * p.eta / (r0 * r0));
    a.d_dydot(1,
              radius,
              2. * p.eta * (2. * r0_12 + R_12) / (r0 * r0 * std::pow(R, 11)));

    // Volume rate of the sphere.
    a.linear_ydot(2, volume, -1.);
    a.residual(2, 4. * pi * a.y(velo) * R * R);
    a.d_dy(2, radius, 8. * pi * a.y(velo) * R);
    a.d_dy(2, velo, 4. * pi * R * R);

    // Active stress.
    a.linear_ydot(3, tau, 1.);
    a.linear_y(3, tau, act);
    a.residual(3, -act_plus * p.sigma_max);

    // Kinematics, mass and pressure balances.
    a.linear_ydot(4, radius, 1.);
    a.linear_y(4, velo, -1.);
    a.linear_y(5, Q_in, 1.);
    a.linear_y(5, Q_out, -1.);
    a.linear_ydot(5, volume, -1.);
    a.linear_y(6, P_in, 1.);
    a.linear_y(6, P_out, -1.);
  }
} // namespace kessel::lumped
