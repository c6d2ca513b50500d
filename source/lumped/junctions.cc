#include <deal.II/base/exceptions.h>

#include <kessel/lumped/junctions.h>

#include <cmath>

namespace kessel::lumped
{
  Junction::Junction(const std::string &name)
    : Block(name, "NORMAL_JUNCTION")
  {}



  void
  Junction::assemble(const double, LocalAssembler &a) const
  {
    const unsigned int n_in  = inlet_connections.size();
    const unsigned int n_all = n_in + outlet_connections.size();
    // Local variables: [P_0, Q_0, P_1, Q_1, ...], inlets first.
    for (unsigned int i = 1; i < n_all; ++i)
      {
        a.linear_y(i - 1, 0, 1.);
        a.linear_y(i - 1, 2 * i, -1.);
      }
    for (unsigned int i = 0; i < n_all; ++i)
      a.linear_y(n_all - 1, 2 * i + 1, i < n_in ? 1. : -1.);
  }



  ResistiveJunction::ResistiveJunction(const std::string         &name,
                                       const std::vector<double> &resistances)
    : Block(name, "resistive_junction")
    , resistances(resistances)
  {}



  unsigned int
  ResistiveJunction::n_internal_variables() const
  {
    return 1;
  }



  std::vector<std::string>
  ResistiveJunction::internal_variable_names() const
  {
    return {"pressure_c"};
  }



  void
  ResistiveJunction::assemble(const double, LocalAssembler &a) const
  {
    const unsigned int n_in  = inlet_connections.size();
    const unsigned int n_all = n_in + outlet_connections.size();
    AssertThrow(resistances.size() == n_all || resistances.size() == 1,
                dealii::ExcMessage("resistive_junction '" + name() +
                                   "' needs one R per connection (" +
                                   std::to_string(n_all) + ") or a single R."));
    const unsigned int P_c = 2 * n_all;
    for (unsigned int i = 0; i < n_all; ++i)
      {
        const double R =
          resistances.size() == 1 ? resistances[0] : resistances[i];
        const double sign = i < n_in ? 1. : -1.;
        a.linear_y(i, 2 * i, sign);
        a.linear_y(i, 2 * i + 1, -R);
        a.linear_y(i, P_c, -sign);
        a.linear_y(n_all, 2 * i + 1, sign);
      }
  }



  BloodVesselJunction::BloodVesselJunction(
    const std::string         &name,
    const std::vector<double> &resistances,
    const std::vector<double> &inductances,
    const std::vector<double> &stenosis_coefficients)
    : Block(name, "BloodVesselJunction")
    , resistances(resistances)
    , inductances(inductances)
    , stenosis_coefficients(stenosis_coefficients)
  {}



  void
  BloodVesselJunction::assemble(const double, LocalAssembler &a) const
  {
    const unsigned int n_out = outlet_connections.size();
    AssertThrow(inlet_connections.size() == 1,
                dealii::ExcMessage("BloodVesselJunction '" + name() +
                                   "' must have exactly one inlet vessel."));
    AssertThrow(resistances.size() == n_out && inductances.size() == n_out &&
                  stenosis_coefficients.size() == n_out,
                dealii::ExcMessage(
                  "BloodVesselJunction '" + name() + "' has " +
                  std::to_string(n_out) +
                  " outlets: R_poiseuille, L and stenosis_coefficient need "
                  "one value each per outlet."));
    a.linear_y(0, 1, 1.);
    for (unsigned int i = 0; i < n_out; ++i)
      {
        const unsigned int P = 2 + 2 * i, Q = 3 + 2 * i;
        const double       q = a.y(Q);
        a.linear_y(0, Q, -1.);
        a.linear_y(i + 1, 0, 1.);
        a.linear_y(i + 1, P, -1.);
        a.linear_y(i + 1, Q, -resistances[i]);
        a.linear_ydot(i + 1, Q, -inductances[i]);
        a.residual(i + 1, -stenosis_coefficients[i] * std::abs(q) * q);
        a.d_dy(i + 1, Q, -2. * stenosis_coefficients[i] * std::abs(q));
      }
  }
} // namespace kessel::lumped
