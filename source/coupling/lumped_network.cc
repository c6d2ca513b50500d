#include <deal.II/base/exceptions.h>

#include <kessel/coupling/lumped_network.h>
#include <kessel/lumped/boundary_conditions.h>

#include <algorithm>
#include <cmath>


namespace kessel::coupling
{
  LumpedNetworkCoupling::LumpedNetworkCoupling(
    std::unique_ptr<lumped::Model>  model,
    const std::vector<std::string> &faces)
    : network_model(std::move(model))
  {
    auto &network = network_model->network;
    for (const std::string &face : faces)
      {
        const lumped::Block *block = network.find_block(face);
        AssertThrow(block != nullptr &&
                      dynamic_cast<const lumped::FlowBC *>(block) != nullptr,
                    dealii::ExcMessage(
                      "The 0D network has no FLOW coupling block '" + face +
                      "' for a coupled face."));
        // A block that feeds the network (an outlet face's flow in) has an
        // outlet connection; one that drains it (the heart into the inlet
        // face) an inlet connection. The connection's flow runs from
        // upstream to downstream: into the network at the former, out of
        // it (into the coupled model, against its outward normal) at the
        // latter.
        const bool         feeds = block->inlet_connections.empty();
        const unsigned int c     = feeds ? block->outlet_connections.at(0) :
                                           block->inlet_connections.at(0);
        pressure_index.push_back(network.pressure_index(c));
        sign.push_back(feeds ? 1. : -1.);
        sources.push_back(&dynamic_cast<CoupledFlow &>(
          network.replace_block(std::make_unique<CoupledFlow>(face))));
      }

    for (auto *s : sources)
      s->set_step(0., 1., 0., 0.);
    current =
      coupling_start_state(*network_model,
                           network_model->parameters.absolute_tolerance);
    step_flow_start.assign(faces.size(), 0.);
  }



  unsigned int
  LumpedNetworkCoupling::n_faces() const
  {
    return sources.size();
  }



  bool
  LumpedNetworkCoupling::feeds_model(const unsigned int i) const
  {
    return sign.at(i) < 0.;
  }



  void
  LumpedNetworkCoupling::begin_step(const double               time,
                                    const double               dt,
                                    const std::vector<double> &flow_start)
  {
    AssertThrow(flow_start.size() == sources.size(),
                dealii::ExcMessage("One flow per coupled face."));
    step_time       = time;
    step_size       = dt;
    step_flow_start = flow_start;
    if (!integrator || integrator_dt != dt)
      {
        // The network keeps (at most) its own time step: stiff blocks such
        // as the heart's tanh valves need it, the coupled model may not.
        const auto &p = network_model->parameters;
        substeps      = substeps_per_step(dt);
        integrator    = std::make_unique<lumped::GeneralizedAlpha>(
          network_model->network,
          dt / substeps,
          p.rho_infinity,
          p.absolute_tolerance,
          p.maximum_nonlinear_iterations);
        integrator_dt = dt;
      }
    // A fresh Newton matrix at every step: the trial steps of a step then
    // do not depend on the steps before, and a resumed run repeats the
    // uninterrupted one exactly.
    integrator->refresh_jacobian();
  }



  unsigned int
  LumpedNetworkCoupling::substeps_per_step(const double dt) const
  {
    const unsigned int n =
      network_model->parameters.number_of_time_pts_per_cardiac_cycle;
    const double own = n > 1 ? network_model->period / (n - 1) : dt;
    return static_cast<unsigned int>(std::max(1., std::ceil(dt / own - 1e-9)));
  }



  void
  LumpedNetworkCoupling::take_step(lumped::State             &state,
                                   const std::vector<double> &flow_end) const
  {
    for (unsigned int i = 0; i < sources.size(); ++i)
      sources[i]->set_step(step_time,
                           step_size,
                           sign[i] * step_flow_start[i],
                           sign[i] * flow_end[i]);
    for (unsigned int k = 0; k < substeps; ++k)
      integrator->step(state, step_time + k * step_size / substeps);
  }



  std::vector<double>
  LumpedNetworkCoupling::pressures(const std::vector<double> &flow_end) const
  {
    AssertThrow(flow_end.size() == sources.size(),
                dealii::ExcMessage("One flow per coupled face."));
    lumped::State s = current;
    take_step(s, flow_end);
    std::vector<double> p(sources.size());
    for (unsigned int i = 0; i < sources.size(); ++i)
      p[i] = s.y[pressure_index[i]];
    return p;
  }



  dealii::FullMatrix<double>
  LumpedNetworkCoupling::jacobian(const std::vector<double> &flow_end) const
  {
    const unsigned int         k = sources.size();
    dealii::FullMatrix<double> J(k, k);
    double                     scale = 1.;
    for (const double q : flow_end)
      scale = std::max(scale, std::abs(q));
    const double h = 1e-4 * scale;
    for (unsigned int j = 0; j < k; ++j)
      {
        std::vector<double> q = flow_end;
        q[j] += h;
        const auto plus = pressures(q);
        q[j] -= 2. * h;
        const auto minus = pressures(q);
        for (unsigned int i = 0; i < k; ++i)
          J(i, j) = (plus[i] - minus[i]) / (2. * h);
      }
    return J;
  }



  void
  LumpedNetworkCoupling::commit(const std::vector<double> &flow_end)
  {
    take_step(current, flow_end);
  }



  const lumped::State &
  LumpedNetworkCoupling::state() const
  {
    return current;
  }



  const lumped::Model &
  LumpedNetworkCoupling::model() const
  {
    return *network_model;
  }



  std::vector<std::pair<std::string, double>>
  LumpedNetworkCoupling::named_state() const
  {
    std::vector<std::pair<std::string, double>> values;
    for (const auto &[name, i] : network_model->named_unknowns())
      values.emplace_back(name, current.y[i]);
    return values;
  }



  std::map<std::string, std::pair<double, double>>
  LumpedNetworkCoupling::named_rates() const
  {
    std::map<std::string, std::pair<double, double>> values;
    for (const auto &[name, i] : network_model->named_unknowns())
      values[name] = {current.y[i], current.ydot[i]};
    return values;
  }



  void
  LumpedNetworkCoupling::set_named_state(
    const std::map<std::string, std::pair<double, double>> &values)
  {
    for (const auto &[name, i] : network_model->named_unknowns())
      if (const auto it = values.find(name); it != values.end())
        {
          current.y[i]    = it->second.first;
          current.ydot[i] = it->second.second;
        }
  }



  void
  LumpedNetworkCoupling::save(std::ostream &out) const
  {
    write_network_state(out, current);
  }



  void
  LumpedNetworkCoupling::load(std::istream &in)
  {
    read_network_state(in, current);
    integrator.reset();
  }
} // namespace kessel::coupling
