#include <deal.II/base/exceptions.h>

#include <kessel/coupling/linear_outlet.h>

#include <iomanip>
#include <istream>
#include <limits>
#include <ostream>

namespace kessel::coupling
{
  LinearNetworkOutlet::LinearNetworkOutlet(const lumped::LinearOutlet   &system,
                                           const dealii::Vector<double> &state)
    : system(system)
    , x(state)
  {
    AssertThrow(state.size() == system.n_states(),
                dealii::ExcMessage("LinearNetworkOutlet: wrong state size."));
  }



  LinearNetworkOutlet::LinearNetworkOutlet(const lumped::LinearOutlet &system)
    : LinearNetworkOutlet(system,
                          system.steady_state(0., system.sources_at(0.)))
  {}



  void
  LinearNetworkOutlet::begin_step(const double time,
                                  const double dt,
                                  const double flow_start)
  {
    OutletModel::begin_step(time, dt, flow_start);
    // x(t + dt) = E x + f(Q_{n+1}), f affine in Q_{n+1}: its value at
    // Q_{n+1} = 0 and its slope.
    const auto step = system.interval(time, time + dt, flow_start, 0.);
    base.reinit(x.size());
    step.E.vmult(base, x);
    base += step.f;
    slope = step.df_dq1;
    s1    = system.sources_at(time + dt);
  }



  dealii::Vector<double>
  LinearNetworkOutlet::end_state(const double flow_end) const
  {
    dealii::Vector<double> x1(base);
    x1.add(flow_end, slope);
    return x1;
  }



  double
  LinearNetworkOutlet::pressure(const double flow_end) const
  {
    return system.output(end_state(flow_end), flow_end, s1);
  }



  double
  LinearNetworkOutlet::dpressure_dflow(const double) const
  {
    return (x.size() > 0 ? system.c * slope : 0.) + system.d;
  }



  void
  LinearNetworkOutlet::commit(const double flow_end)
  {
    x = end_state(flow_end);
  }



  std::vector<std::pair<std::string, double>>
  LinearNetworkOutlet::states() const
  {
    std::vector<std::pair<std::string, double>> named;
    for (unsigned int i = 0; i < x.size(); ++i)
      named.emplace_back(i < system.state_names.size() ?
                           system.state_names[i] :
                           "x" + std::to_string(i),
                         x[i]);
    return named;
  }



  void
  LinearNetworkOutlet::save(std::ostream &out) const
  {
    out << std::setprecision(std::numeric_limits<double>::max_digits10)
        << x.size();
    for (const double v : x)
      out << ' ' << v;
    out << '\n';
  }



  void
  LinearNetworkOutlet::load(std::istream &in)
  {
    unsigned int n = 0;
    in >> n;
    AssertThrow(in && n == x.size(),
                dealii::ExcMessage("The checkpoint's outlet state does not "
                                   "belong to this outlet network."));
    for (auto &v : x)
      in >> v;
    AssertThrow(!in.fail(), dealii::ExcMessage("Bad outlet network state."));
  }



  const dealii::Vector<double> &
  LinearNetworkOutlet::state() const
  {
    return x;
  }



  void
  LinearNetworkOutlet::set_state(const dealii::Vector<double> &state)
  {
    AssertThrow(state.size() == x.size(),
                dealii::ExcMessage("LinearNetworkOutlet: wrong state size."));
    x = state;
  }
} // namespace kessel::coupling
