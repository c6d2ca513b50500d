#include <kessel/lumped/valve.h>

#include <cmath>

namespace kessel::lumped
{
  ValveTanh::ValveTanh(const std::string &name,
                       const double       minimum_resistance,
                       const double       maximum_resistance,
                       const double       steepness)
    : Block(name, "ValveTanh")
    , minimum_resistance(minimum_resistance)
    , maximum_resistance(maximum_resistance)
    , steepness(steepness)
  {}



  void
  ValveTanh::assemble(const double, LocalAssembler &a) const
  {
    constexpr unsigned int P_in = 0, Q_in = 1, P_out = 2, Q_out = 3;
    const double           dR = maximum_resistance - minimum_resistance;
    const double           q  = a.y(Q_in);
    const double           th = std::tanh(steepness * (a.y(P_out) - a.y(P_in)));
    const double           R  = minimum_resistance + 0.5 * dR * (1. + th);
    const double           dR_dPout = 0.5 * dR * steepness * (1. - th * th);

    a.linear_y(0, P_in, 1.);
    a.linear_y(0, P_out, -1.);
    a.residual(0, -R * q);
    a.d_dy(0, Q_in, -R);
    a.d_dy(0, P_out, -dR_dPout * q);
    a.d_dy(0, P_in, dR_dPout * q);

    a.linear_y(1, Q_in, 1.);
    a.linear_y(1, Q_out, -1.);

    constexpr unsigned int status = 4;
    a.linear_y(2, status, 1.);
    a.residual(2, -0.5 * (1. + th));
    a.d_dy(2, P_out, -0.5 * steepness * (1. - th * th));
    a.d_dy(2, P_in, 0.5 * steepness * (1. - th * th));
  }



  unsigned int
  ValveTanh::n_internal_variables() const
  {
    return 1;
  }



  std::vector<std::string>
  ValveTanh::internal_variable_names() const
  {
    return {"valve_status"};
  }



  PiecewiseValve::PiecewiseValve(const std::string &name,
                                 const double       minimum_resistance,
                                 const double       maximum_resistance)
    : Block(name, "PiecewiseValve")
    , minimum_resistance(minimum_resistance)
    , maximum_resistance(maximum_resistance)
  {}



  void
  PiecewiseValve::assemble(const double, LocalAssembler &a) const
  {
    constexpr unsigned int P_in = 0, Q_in = 1, P_out = 2, Q_out = 3;
    const double           R =
      a.y(P_out) < a.y(P_in) ? minimum_resistance : maximum_resistance;
    a.linear_y(0, P_in, 1.);
    a.linear_y(0, P_out, -1.);
    a.linear_y(0, Q_in, -R);
    a.linear_y(1, Q_in, 1.);
    a.linear_y(1, Q_out, -1.);
  }



  bool
  PiecewiseValve::switches() const
  {
    return true;
  }
} // namespace kessel::lumped
