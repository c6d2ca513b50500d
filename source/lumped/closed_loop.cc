#include <deal.II/base/exceptions.h>

#include <kessel/lumped/activation.h>
#include <kessel/lumped/closed_loop.h>

#include <algorithm>
#include <cmath>

namespace kessel::lumped
{
  namespace
  {
    constexpr unsigned int P_in = 0, Q_in = 1, P_out = 2, Q_out = 3;
  }



  ClosedLoopRCR::ClosedLoopRCR(const std::string &name,
                               const double       Rp,
                               const double       C,
                               const double       Rd)
    : Block(name, "ClosedLoopRCR")
    , Rp(Rp)
    , C(C)
    , Rd(Rd)
  {}



  unsigned int
  ClosedLoopRCR::n_internal_variables() const
  {
    return 1;
  }



  std::vector<std::string>
  ClosedLoopRCR::internal_variable_names() const
  {
    return {"P_c"};
  }



  void
  ClosedLoopRCR::assemble(const double, LocalAssembler &a) const
  {
    constexpr unsigned int P_c = 4;
    a.linear_y(0, Q_in, -1.);
    a.linear_y(0, Q_out, 1.);
    if (!steady)
      a.linear_ydot(0, P_c, C);
    a.linear_y(1, P_in, 1.);
    a.linear_y(1, Q_in, -Rp);
    a.linear_y(1, P_c, -1.);
    a.linear_y(2, P_out, -1.);
    a.linear_y(2, Q_out, -Rd);
    a.linear_y(2, P_c, 1.);
  }



  ClosedLoopCoronary::ClosedLoopCoronary(const std::string &name,
                                         const bool         left,
                                         const Parameters  &parameters,
                                         const std::string &heart,
                                         const double       im)
    : Block(name, left ? "ClosedLoopCoronaryLeft" : "ClosedLoopCoronaryRight")
    , left(left)
    , parameters(parameters)
    , heart(heart)
    , im(im)
  {}



  unsigned int
  ClosedLoopCoronary::n_internal_variables() const
  {
    return 1;
  }



  std::vector<std::string>
  ClosedLoopCoronary::internal_variable_names() const
  {
    return {"volume_im"};
  }



  std::vector<std::pair<std::string, unsigned int>>
  ClosedLoopCoronary::foreign_variables() const
  {
    return {
      {heart,
       left ? ClosedLoopHeartPulmonary::P_LV : ClosedLoopHeartPulmonary::P_RV}};
  }



  void
  ClosedLoopCoronary::assemble(const double, LocalAssembler &a) const
  {
    constexpr unsigned int V_im = 4, P_v = 5;
    const auto            &p = parameters;
    a.linear_ydot(0, P_in, -p.Ram * p.Ca);
    a.linear_ydot(0, Q_in, p.Ram * p.Ra * p.Ca);
    a.linear_y(0, P_in, -1.);
    a.linear_y(0, Q_in, p.Ra + p.Ram);
    a.linear_y(0, P_out, 1.);
    a.linear_y(0, Q_out, p.Rv);
    a.linear_ydot(1, P_in, -p.Ca);
    a.linear_ydot(1, Q_in, p.Ca * p.Ra);
    a.linear_ydot(1, V_im, -1.);
    a.linear_y(1, Q_in, 1.);
    a.linear_y(1, Q_out, -1.);
    a.linear_y(2, P_out, p.Cim);
    a.linear_y(2, Q_out, p.Cim * p.Rv);
    a.linear_y(2, V_im, -1.);
    // svZeroDSolver leaves the ventricular pressure's derivative out of its
    // Newton matrix; so does Kessel, whose run iterates as svZeroDSolver's
    // (Block::switches()) and must take the same path through the valve
    // switches.
    a.residual(2, -p.Cim * im * a.y(P_v));
  }



  const std::array<std::string, 27> ClosedLoopHeartPulmonary::parameter_names =
    {{"Tsa",    "tpwave", "Erv_s",   "Elv_s",   "iml",     "imr",    "Lra_v",
      "Rra_v",  "Lrv_a",  "Rrv_a",   "Lla_v",   "Rla_v",   "Llv_a",  "Rlv_ao",
      "Vrv_u",  "Vlv_u",  "Rpd",     "Cp",      "Cpa",     "Kxp_ra", "Kxv_ra",
      "Kxp_la", "Kxv_la", "Emax_ra", "Emax_la", "Vaso_ra", "Vaso_la"}};



  ClosedLoopHeartPulmonary::ClosedLoopHeartPulmonary(
    const std::string           &name,
    const std::array<double, 27> parameters,
    const double                 period)
    : Block(name, "ClosedLoopHeartAndPulmonary")
    , parameters(parameters)
    , period(period)
  {
    valves.fill(1.);
  }



  double
  ClosedLoopHeartPulmonary::parameter(const std::string &key) const
  {
    const auto it =
      std::find(parameter_names.begin(), parameter_names.end(), key);
    Assert(it != parameter_names.end(), dealii::ExcInternalError());
    return parameters[it - parameter_names.begin()];
  }



  unsigned int
  ClosedLoopHeartPulmonary::n_internal_variables() const
  {
    return 12;
  }



  std::vector<std::string>
  ClosedLoopHeartPulmonary::internal_variable_names() const
  {
    return {"V_RA",
            "Q_RA",
            "P_RV",
            "V_RV",
            "Q_RV",
            "P_pul",
            "P_LA",
            "V_LA",
            "Q_LA",
            "P_LV",
            "V_LV",
            "Q_LV"};
  }



  bool
  ClosedLoopHeartPulmonary::switches() const
  {
    return true;
  }



  void
  ClosedLoopHeartPulmonary::assemble(const double time, LocalAssembler &a) const
  {
    // Local variables: 0 P_RA (inlet), 1 Q_in, 2 P_ao (outlet), 3 Q_out,
    // then the internal ones in svZeroDSolver's order.
    constexpr unsigned int P_RA = 0, V_RA = 4, Q_RA = 5, V_RV = 7, Q_RV = 8,
                           P_pul = 9, P_LA = 10, V_LA = 11, Q_LA = 12,
                           V_LV = 14, Q_LV = 15;
    auto par = [this](const char *key) { return parameter(key); };

    const double t = std::fmod(time, period);
    const double AA =
      Activation::wrapping_cosine(t, period, par("Tsa"), par("tpwave"));
    const double E   = Activation::ventricle_fourier_series(t, period);
    const double Elv = E * par("Elv_s"), Erv = E * par("Erv_s");

    // Atrial passive pressure-volume laws.
    const double e_ra = std::exp((a.y(V_RA) - par("Vaso_ra")) * par("Kxv_ra"));
    const double e_la = std::exp((a.y(V_LA) - par("Vaso_la")) * par("Kxv_la"));
    const double psi_ra = par("Kxp_ra") * (e_ra - 1.);
    const double psi_la = par("Kxp_la") * (e_la - 1.);

    // Valve positions at this iterate.
    valves.fill(1.);
    auto closed = [&](const unsigned int p_up,
                      const unsigned int p_down,
                      const unsigned int q) {
      if (a.y(p_up) <= a.y(p_down) && a.y(q) <= 0.)
        valves[q] = 0.;
    };
    closed(P_RA, P_RV, Q_RA);
    closed(P_RV, P_pul, Q_RV);
    closed(P_LA, P_LV, Q_LA);
    closed(P_LV, P_out, Q_LV);

    // Right atrium.
    a.linear_y(0, P_RA, 1.);
    a.linear_y(0, V_RA, -AA * par("Emax_ra"));
    a.residual(0, AA * par("Emax_ra") * par("Vaso_ra") + psi_ra * (AA - 1.));
    a.d_dy(0, V_RA, par("Kxp_ra") * par("Kxv_ra") * e_ra * (AA - 1.));
    // Aortic capacitance.
    a.linear_ydot(1, P_out, par("Cpa"));
    a.linear_y(1, Q_out, 1.);
    a.linear_y(1, Q_LV, -valves[Q_LV]);
    // Right atrial volume.
    a.linear_ydot(2, V_RA, 1.);
    a.linear_y(2, Q_in, -1.);
    a.linear_y(2, Q_RA, valves[Q_RA]);
    // Tricuspid valve.
    a.linear_ydot(3, Q_RA, par("Lra_v"));
    a.linear_y(3, P_RA, -1.);
    a.linear_y(3, P_RV, 1.);
    a.linear_y(3, Q_RA, par("Rra_v") * valves[Q_RA]);
    // Right ventricle.
    a.linear_y(4, P_RV, 1.);
    a.linear_y(4, V_RV, -Erv);
    a.residual(4, Erv * par("Vrv_u"));
    a.linear_ydot(5, V_RV, 1.);
    a.linear_y(5, Q_RA, -valves[Q_RA]);
    a.linear_y(5, Q_RV, valves[Q_RV]);
    // Pulmonary valve.
    a.linear_ydot(6, Q_RV, par("Lrv_a"));
    a.linear_y(6, P_RV, -1.);
    a.linear_y(6, P_pul, 1.);
    a.linear_y(6, Q_RV, par("Rrv_a") * valves[Q_RV]);
    // Pulmonary bed.
    a.linear_ydot(7, P_pul, par("Cp"));
    a.linear_y(7, P_pul, 1. / par("Rpd"));
    a.linear_y(7, P_LA, -1. / par("Rpd"));
    a.linear_y(7, Q_RV, -valves[Q_RV]);
    // Left atrium.
    a.linear_y(8, P_LA, 1.);
    a.linear_y(8, V_LA, -AA * par("Emax_la"));
    a.residual(8, AA * par("Emax_la") * par("Vaso_la") + psi_la * (AA - 1.));
    a.d_dy(8, V_LA, par("Kxp_la") * par("Kxv_la") * e_la * (AA - 1.));
    a.linear_ydot(9, V_LA, 1.);
    a.linear_y(9, Q_RV, -valves[Q_RV]);
    a.linear_y(9, Q_LA, valves[Q_LA]);
    // Mitral valve.
    a.linear_ydot(10, Q_LA, par("Lla_v"));
    a.linear_y(10, P_LA, -1.);
    a.linear_y(10, P_LV, 1.);
    a.linear_y(10, Q_LA, par("Rla_v") * valves[Q_LA]);
    // Left ventricle.
    a.linear_y(11, P_LV, 1.);
    a.linear_y(11, V_LV, -Elv);
    a.residual(11, Elv * par("Vlv_u"));
    a.linear_ydot(12, V_LV, 1.);
    a.linear_y(12, Q_LA, -valves[Q_LA]);
    a.linear_y(12, Q_LV, valves[Q_LV]);
    // Aortic valve.
    a.linear_ydot(13, Q_LV, par("Llv_a"));
    a.linear_y(13, P_out, 1.);
    a.linear_y(13, P_LV, -1.);
    a.linear_y(13, Q_LV, par("Rlv_ao") * valves[Q_LV]);
  }



  void
  ClosedLoopHeartPulmonary::post_solve(dealii::Vector<double> &y) const
  {
    for (unsigned int i = 0; i < valves.size(); ++i)
      if (valves[i] < 0.5)
        y[variables[i]] = 0.;
  }
} // namespace kessel::lumped
