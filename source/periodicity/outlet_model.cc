#include <deal.II/base/exceptions.h>

#include <kessel/lumped/linear_network.h>
#include <kessel/lumped/svzerod_reader.h>
#include <kessel/periodicity/outlet_model.h>

#include <cmath>
#include <limits>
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



  OutletModel
  OutletModel::make_network(const lumped::LinearOutlet &system,
                            const double                period)
  {
    OutletModel m;
    m.type    = Type::network;
    m.network = std::make_shared<const lumped::LinearOutlet>(system);
    // The mean of the sources over a period (linear between their kinks):
    // a linear network's periodic mean pressure is its steady pressure at
    // the mean flow and mean sources.
    std::vector<double> t = {0.};
    for (const double k : system.kinks_in(0., period))
      t.push_back(k);
    t.push_back(period);
    std::vector<double> mean(system.sources_at(0.).size(), 0.);
    for (std::size_t i = 0; i + 1 < t.size(); ++i)
      {
        const auto a = system.sources_at(t[i]), b = system.sources_at(t[i + 1]);
        for (std::size_t j = 0; j < mean.size(); ++j)
          mean[j] += 0.5 * (a[j] + b[j]) * (t[i + 1] - t[i]) / period;
      }
    const double p0 = system.output(system.steady_state(0., mean), 0., mean);
    const double p1 = system.output(system.steady_state(1., mean), 1., mean);
    m.network_distal_pressure = p0;
    m.network_resistance      = p1 - p0;
    return m;
  }



  OutletModel
  OutletModel::make_nonlinear_network(const std::string &file,
                                      const std::string &inlet)
  {
    OutletModel m;
    m.type     = Type::nonlinear_network;
    m.shooting = std::make_shared<const lumped::NetworkShooting>(file, inlet);
    return m;
  }



  OutletModel
  OutletModel::make_lpn(const std::string &file,
                        const std::string &inlet,
                        const double       period)
  {
    std::shared_ptr<lumped::Model> model = lumped::read_svzerod_json(file);
    const std::string name = lumped::outlet_network_inlet(*model, inlet, file);
    if (lumped::network_nonlinearity(model, name, period).empty())
      return make_network(
        lumped::linear_outlet_of_network(model, name, period, file), period);
    return make_nonlinear_network(file, name);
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
        case Type::network:
          return "LPN";
        case Type::nonlinear_network:
          return "LPN (nonlinear)";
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
          // The eigenvalues of the flow-driven network (linear_system());
          // without Ra2 the two capacitors are one node.
          if (coronary.Ram == 0.)
            return {(coronary.Ca + coronary.Cim) * coronary.Rv};
          return linear_system().time_constants();
        case Type::network:
          return network->time_constants();
        case Type::nonlinear_network:
          return shooting->time_constants();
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
        case Type::network:
          return network_resistance;
        case Type::nonlinear_network:
          return std::numeric_limits<double>::quiet_NaN();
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
        case Type::network:
          return network_distal_pressure;
        case Type::nonlinear_network:
          return std::numeric_limits<double>::quiet_NaN();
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
    return type != Type::coronary || coronary.Ram > 0.;
  }



  lumped::LinearOutlet
  OutletModel::linear_system() const
  {
    if (type == Type::network)
      return *network;
    AssertThrow(type != Type::nonlinear_network,
                dealii::ExcMessage("The network of " + shooting->file() +
                                   " is not linear: it has no linear system "
                                   "(time constants, exact cycle, the "
                                   "surrogate-Newton step)."));
    lumped::LinearOutlet l;
    switch (type)
      {
        case Type::rcr:
          {
            // C dPc/dt = Q - (Pc - Pd)/Rd, P = Pc + Rp Q.
            const double C = rcr.capacitance, Rd = rcr.distal_resistance;
            l.M.reinit(1, 1);
            l.S.reinit(1, 1);
            l.b.reinit(1);
            l.c.reinit(1);
            l.e.reinit(1);
            l.M(0, 0)      = -1. / (Rd * C);
            l.S(0, 0)      = 1. / (Rd * C);
            l.b[0]         = 1. / C;
            l.c[0]         = 1.;
            l.d            = rcr.proximal_resistance;
            l.state_names  = {"Pc"};
            const auto rcr = this->rcr;
            l.sources      = [rcr](const double t) {
              return std::vector<double>{rcr.distal_pressure_at(t)};
            };
            if (rcr.has_distal_pressure_table())
              l.kinks = [rcr](const double t0, const double t1) {
                return lumped::table_kinks(rcr.distal_pressure_table, t0, t1);
              };
            return l;
          }
        case Type::resistance:
          {
            l.S.reinit(0, 1);
            l.e.reinit(1);
            l.e[0]         = 1.;
            l.d            = resistance;
            const double p = pressure;
            l.sources = [p](const double) { return std::vector<double>{p}; };
            return l;
          }
        case Type::coronary:
          {
            // States P_a (on Ca) and z = P_b - Pim (across Cim):
            // Ca dP_a/dt = Q - (P_a - P_b)/Ra2,
            // Cim dz/dt = (P_a - P_b)/Ra2 - (P_b - P_v)/Rv1, P = P_a + Ra1 Q;
            // sources Pim(t) and P_v.
            const auto &p = coronary;
            AssertThrow(p.Ram > 0.,
                        dealii::ExcMessage("The limit cycle of a coronary "
                                           "outlet needs Ra2 > 0."));
            const double G = 1. / p.Ram, Gv = 1. / p.Rv;
            l.M.reinit(2, 2);
            l.S.reinit(2, 2);
            l.b.reinit(2);
            l.c.reinit(2);
            l.e.reinit(2);
            l.M(0, 0) = -G / p.Ca;
            l.M(0, 1) = G / p.Ca;
            l.M(1, 0) = G / p.Cim;
            l.M(1, 1) = -(G + Gv) / p.Cim;
            l.S(0, 0) = G / p.Ca;
            l.S(1, 0) = -(G + Gv) / p.Cim;
            l.S(1, 1) = Gv / p.Cim;
            l.b[0]    = 1. / p.Ca;
            l.c[0]    = 1.;
            l.d       = p.Ra;
            // The pressure on Ca, and across Cc (P_b - Pim).
            l.state_names    = {"P_Ca", "dP_Cc"};
            const auto   Pim = p.Pim;
            const double Pv  = p.Pv;
            l.sources        = [Pim, Pv](const double t) {
              return std::vector<double>{Pim.value(t), Pv};
            };
            l.kinks = [Pim](const double t0, const double t1) {
              return lumped::table_kinks(Pim, t0, t1);
            };
            return l;
          }
        case Type::network:
        case Type::nonlinear_network:
          break; // above
      }
    return l;
  }



  std::vector<double>
  OutletModel::periodic_pressure(const std::vector<double> &times,
                                 const std::vector<double> &flow) const
  {
    AssertThrow(has_periodic_pressure(),
                dealii::ExcMessage("The pointwise limit cycle of a " +
                                   type_name() + " outlet is not computed."));
    if (type == Type::coronary)
      return linear_system().periodic_pressure(times, flow);
    if (type == Type::network)
      return network->periodic_pressure(times, flow);
    if (type == Type::nonlinear_network)
      return shooting->periodic_cycle(times, flow).pressure;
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
        case Type::nonlinear_network:
          AssertThrow(shooting != nullptr,
                      dealii::ExcMessage("LPN outlet '" + name +
                                         "': no network."));
          return;
        case Type::network:
          AssertThrow(network != nullptr,
                      dealii::ExcMessage("LPN outlet '" + name +
                                         "': no network."));
          return;
      }
  }
} // namespace kessel::periodicity
