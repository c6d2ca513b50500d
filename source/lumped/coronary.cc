#include <deal.II/base/numbers.h>

#include <kessel/lumped/coronary.h>

#include <cmath>

namespace kessel::lumped
{
  double
  CoronaryBC::Parameters::Ram_at(const double time, const double period) const
  {
    if (!variable_Ram)
      return Ram;
    const auto      &v  = *variable_Ram;
    const double     t  = std::fmod(time, period);
    constexpr double pi = dealii::numbers::PI;
    const double     e  = t <= v.T_vc ?
                            0.5 * (1. - std::cos(pi * t / v.T_vc)) :
                            (t <= v.T_vc + v.T_vr ?
                               0.5 * (1. + std::cos(pi * (t - v.T_vc) / v.T_vr)) :
                               0.);
    const double     root =
      std::sqrt(v.minimum) + (std::sqrt(v.maximum) - std::sqrt(v.minimum)) * e;
    return root * root;
  }



  CoronaryBC::CoronaryBC(const std::string &name, const Parameters &parameters)
    : BoundaryCondition(name, "CORONARY")
    , parameters(parameters)
  {}



  unsigned int
  CoronaryBC::n_internal_variables() const
  {
    return 1;
  }



  std::vector<std::string>
  CoronaryBC::internal_variable_names() const
  {
    return {"volume_im"};
  }



  void
  CoronaryBC::initialize(const double               time,
                         const std::vector<double> &local_y,
                         const std::vector<double> &local_ydot)
  {
    const auto  &p     = parameters;
    const double P_Ca  = local_y[P] - p.Ra * local_y[Q];
    const double dP_Ca = local_ydot[P] - p.Ra * local_ydot[Q];
    const double Q_am  = local_y[Q] - p.Ca * dP_Ca;
    P_Cim_0            = P_Ca - p.Ram_at(0., period) * Q_am;
    Pim_0              = evaluate(p.Pim, time);
  }



  void
  CoronaryBC::assemble(const double time, LocalAssembler &a) const
  {
    constexpr unsigned int V_im = 2;
    const auto            &p    = parameters;
    if (steady)
      {
        a.linear_y(0, V_im, 1.);
        a.linear_y(1, P, -1.);
        a.linear_y(1, Q, p.Ra + p.Ram_at(0., period) + p.Rv);
        a.residual(1, p.Pv);
        return;
      }
    const double Pim = evaluate(p.Pim, time);
    const double Ram = p.Ram_at(time, period);
    a.linear_y(0, Q, p.Cim * p.Rv);
    a.linear_y(0, V_im, -1.);
    a.linear_ydot(0, P, -p.Ca * p.Cim * p.Rv);
    a.linear_ydot(0, Q, p.Ra * p.Ca * p.Cim * p.Rv);
    a.linear_ydot(0, V_im, -p.Cim * p.Rv);
    a.residual(0, p.Cim * (-Pim + p.Pv + Pim_0 - P_Cim_0));

    a.linear_y(1, P, p.Cim * p.Rv);
    a.linear_y(1, Q, -p.Cim * p.Rv * p.Ra);
    a.linear_y(1, V_im, -(p.Rv + Ram));
    a.linear_ydot(1, V_im, -p.Cim * p.Rv * Ram);
    a.residual(1,
               Ram * p.Cim * p.Pv -
                 p.Cim * (p.Rv + Ram) * (Pim + P_Cim_0 - Pim_0));
  }



  void
  CoronaryBC::set_cardiac_period(const double T)
  {
    period = T;
  }



  std::vector<const base::TimeSeries *>
  CoronaryBC::time_tables() const
  {
    return {&parameters.Pim};
  }
} // namespace kessel::lumped
