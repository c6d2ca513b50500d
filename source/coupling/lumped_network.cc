#include <deal.II/base/exceptions.h>

#include <kessel/coupling/lumped_network.h>
#include <kessel/lumped/boundary_conditions.h>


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
        const auto &p = network_model->parameters;
        integrator    = std::make_unique<lumped::GeneralizedAlpha>(
          network_model->network,
          dt,
          p.rho_infinity,
          p.absolute_tolerance,
          p.maximum_nonlinear_iterations);
        integrator_dt = dt;
      }
  }



  std::vector<double>
  LumpedNetworkCoupling::pressures(const std::vector<double> &flow_end) const
  {
    AssertThrow(flow_end.size() == sources.size(),
                dealii::ExcMessage("One flow per coupled face."));
    for (unsigned int i = 0; i < sources.size(); ++i)
      sources[i]->set_step(step_time,
                           step_size,
                           sign[i] * step_flow_start[i],
                           sign[i] * flow_end[i]);
    lumped::State s = current;
    integrator->step(s, step_time);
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
    for (unsigned int i = 0; i < sources.size(); ++i)
      sources[i]->set_step(step_time,
                           step_size,
                           sign[i] * step_flow_start[i],
                           sign[i] * flow_end[i]);
    integrator->step(current, step_time);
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
