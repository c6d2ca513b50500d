#include <kessel/lumped/blood_vessel.h>

#include <cmath>

namespace kessel::lumped
{
  namespace
  {
    // Local variable indices of a two-connection block.
    constexpr unsigned int P_in = 0, Q_in = 1, P_out = 2, Q_out = 3;
  } // namespace



  BloodVessel::BloodVessel(const std::string &name,
                           const double       resistance,
                           const double       capacitance,
                           const double       inductance,
                           const double       stenosis_coefficient)
    : Block(name, "BloodVessel")
    , resistance(resistance)
    , capacitance(capacitance)
    , inductance(inductance)
    , stenosis_coefficient(stenosis_coefficient)
  {}



  void
  BloodVessel::assemble(const double, LocalAssembler &a) const
  {
    const double R = resistance, C = capacitance, L = inductance,
                 S = stenosis_coefficient;
    const double q = a.y(Q_in), qdot = a.ydot(Q_in);

    // Momentum: P_in - P_out - R Q_in - S |Q_in| Q_in - L dQ_out/dt = 0.
    a.linear_y(0, P_in, 1.);
    a.linear_y(0, P_out, -1.);
    a.linear_y(0, Q_in, -R);
    a.linear_ydot(0, Q_out, -L);
    a.residual(0, -S * std::abs(q) * q);
    a.d_dy(0, Q_in, -2. * S * std::abs(q));

    // Mass: Q_in - Q_out - C d/dt(P_in - R Q_in - S |Q_in| Q_in) = 0.
    a.linear_y(1, Q_in, 1.);
    a.linear_y(1, Q_out, -1.);
    a.linear_ydot(1, P_in, -C);
    a.linear_ydot(1, Q_in, C * R);
    a.residual(1, 2. * C * S * std::abs(q) * qdot);
    a.d_dy(1, Q_in, 2. * C * S * (q > 0 ? 1. : (q < 0 ? -1. : 0.)) * qdot);
    a.d_dydot(1, Q_in, 2. * C * S * std::abs(q));
  }



  BloodVesselCRL::BloodVesselCRL(const std::string &name,
                                 const double       resistance,
                                 const double       capacitance,
                                 const double       inductance,
                                 const double       stenosis_coefficient)
    : Block(name, "BloodVesselCRL")
    , resistance(resistance)
    , capacitance(capacitance)
    , inductance(inductance)
    , stenosis_coefficient(stenosis_coefficient)
  {}



  void
  BloodVesselCRL::assemble(const double, LocalAssembler &a) const
  {
    const double q = a.y(Q_out);
    a.linear_y(0, P_in, 1.);
    a.linear_y(0, P_out, -1.);
    a.linear_y(0, Q_out, -resistance);
    a.linear_ydot(0, Q_out, -inductance);
    a.residual(0, -stenosis_coefficient * std::abs(q) * q);
    a.d_dy(0, Q_out, -2. * stenosis_coefficient * std::abs(q));

    a.linear_y(1, Q_in, 1.);
    a.linear_y(1, Q_out, -1.);
    a.linear_ydot(1, P_in, -capacitance);
  }



  BloodVesselRC::BloodVesselRC(const std::string &name,
                               const double       resistance,
                               const double       capacitance)
    : Block(name, "BloodVesselRC")
    , resistance(resistance)
    , capacitance(capacitance)
  {}



  void
  BloodVesselRC::assemble(const double, LocalAssembler &a) const
  {
    constexpr unsigned int P_in = 0, Q_in = 1, P_out = 2, Q_out = 3;
    a.linear_ydot(0, P_in, capacitance);
    a.linear_y(0, P_in, 1. / resistance);
    a.linear_y(0, Q_in, -1.);
    a.linear_y(0, P_out, -1. / resistance);
    a.linear_y(1, Q_in, 1.);
    a.linear_y(1, Q_out, -1.);
  }
} // namespace kessel::lumped
