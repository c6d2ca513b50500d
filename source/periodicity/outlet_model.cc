#include <deal.II/base/exceptions.h>

#include <kessel/periodicity/outlet_model.h>

#include <cmath>
#include <sstream>

namespace kessel::periodicity
{
  OutletModel::OutletModel(const lumped::RCRParameters &rcr)
    : type(Type::rcr)
    , rcr(rcr)
  {}



  OutletModel
  OutletModel::make_resistance(const double R, const double Po)
  {
    OutletModel m;
    m.type       = Type::resistance;
    m.resistance = R;
    m.pressure   = Po;
    return m;
  }



  OutletModel
  OutletModel::make_coronary(const lumped::CoronaryBC::Parameters &parameters)
  {
    OutletModel m;
    m.type     = Type::coronary;
    m.coronary = parameters;
    return m;
  }



  std::string
  OutletModel::type_name() const
  {
    switch (type)
      {
        case Type::rcr:
          return "RCR";
        case Type::resistance:
          return "resistance";
        case Type::coronary:
          return "coronary";
      }
    return "";
  }



  std::vector<double>
  OutletModel::time_constants() const
  {
    switch (type)
      {
        case Type::rcr:
          return {rcr.time_constant()};
        case Type::resistance:
          return {};
        case Type::coronary:
          {
            // With Q given, the pressures P_a (on Ca) and P_im (on Cim)
            // obey C dP/dt = K P + sources, C = diag(Ca, Cim),
            // K = [[-G, G], [G, -(G + Gv)]], G = 1/Ra2, Gv = 1/Rv1: the time
            // constants are -1/lambda for the eigenvalues of C^{-1} K.
            const auto  &p  = coronary;
            const double Gv = 1. / p.Rv;
            if (p.Ram == 0.)
              return {(p.Ca + p.Cim) / Gv};
            const double G    = 1. / p.Ram;
            const double tr   = -G / p.Ca - (G + Gv) / p.Cim;
            const double det  = G * Gv / (p.Ca * p.Cim);
            const double root = std::sqrt(tr * tr - 4. * det);
            // Both roots without cancellation: tau = (-tr +- root)/(2 det).
            return {(root - tr) / (2. * det), 2. / (root - tr)};
          }
      }
    return {};
  }



  double
  OutletModel::time_constant() const
  {
    const auto tau = time_constants();
    return tau.empty() ? 0. : tau.front();
  }



  double
  OutletModel::total_resistance() const
  {
    switch (type)
      {
        case Type::rcr:
          return rcr.proximal_resistance + rcr.distal_resistance;
        case Type::resistance:
          return resistance;
        case Type::coronary:
          return coronary.Ra + coronary.Ram + coronary.Rv;
      }
    return 0.;
  }



  double
  OutletModel::distal_pressure() const
  {
    switch (type)
      {
        case Type::rcr:
          return rcr.mean_distal_pressure();
        case Type::resistance:
          return pressure;
        case Type::coronary:
          return coronary.Pv;
      }
    return 0.;
  }



  double
  OutletModel::periodic_mean_pressure(const double mean_flow) const
  {
    return distal_pressure() + total_resistance() * mean_flow;
  }



  bool
  OutletModel::has_periodic_pressure() const
  {
    return type != Type::coronary;
  }



  std::vector<double>
  OutletModel::periodic_pressure(const std::vector<double> &times,
                                 const std::vector<double> &flow) const
  {
    AssertThrow(has_periodic_pressure(),
                dealii::ExcMessage("The pointwise limit cycle of a " +
                                   type_name() + " outlet is not computed."));
    std::vector<double> p(flow.size());
    if (type == Type::resistance)
      {
        for (std::size_t i = 0; i < flow.size(); ++i)
          p[i] = pressure + resistance * flow[i];
        return p;
      }
    p = rcr.periodic_capacitor_pressure(times, flow);
    for (std::size_t i = 0; i < p.size(); ++i)
      p[i] += rcr.proximal_resistance * flow[i];
    return p;
  }



  void
  OutletModel::check(const std::string &name) const
  {
    switch (type)
      {
        case Type::rcr:
          rcr.check(name);
          return;
        case Type::resistance:
          AssertThrow(std::isfinite(resistance) && resistance >= 0. &&
                        std::isfinite(pressure),
                      dealii::ExcMessage("Resistance outlet '" + name +
                                         "': R >= 0 dyn s/cm^5 and a finite "
                                         "Po (dyn/cm^2) are required."));
          return;
        case Type::coronary:
          {
            const auto        &c = coronary;
            std::ostringstream m;
            m << "Coronary outlet '" << name
              << "': Ra1, Ra2 >= 0 and Rv1 > 0 (dyn s/cm^5), Ca, Cc > 0 "
                 "(cm^5/dyn) and a finite P_v (dyn/cm^2) are required (Ra1 = "
              << c.Ra << ", Ra2 = " << c.Ram << ", Rv1 = " << c.Rv
              << ", Ca = " << c.Ca << ", Cc = " << c.Cim << ", P_v = " << c.Pv
              << ").";
            AssertThrow(std::isfinite(c.Ra) && c.Ra >= 0. &&
                          std::isfinite(c.Ram) && c.Ram >= 0. &&
                          std::isfinite(c.Rv) && c.Rv > 0. &&
                          std::isfinite(c.Ca) && c.Ca > 0. &&
                          std::isfinite(c.Cim) && c.Cim > 0. &&
                          std::isfinite(c.Pv),
                        dealii::ExcMessage(m.str()));
            return;
          }
      }
  }
} // namespace kessel::periodicity
