#include <deal.II/base/exceptions.h>

#include <kessel/coupling/lumped_outlet.h>
#include <kessel/lumped/linear_network.h>

#include <iomanip>
#include <istream>
#include <limits>
#include <ostream>

namespace kessel::coupling
{
  CoupledFlow::CoupledFlow(const std::string &name)
    : lumped::BoundaryCondition(name, "COUPLED_FLOW")
  {}



  void
  CoupledFlow::set_step(const double time,
                        const double dt,
                        const double q_start,
                        const double q_end)
  {
    t0 = time;
    h  = dt;
    q0 = q_start;
    q1 = q_end;
  }



  void
  CoupledFlow::assemble(const double time, lumped::LocalAssembler &a) const
  {
    const double w = (time - t0) / h;
    a.linear_y(0, Q, 1.);
    a.residual(0, -((1. - w) * q0 + w * q1));
  }



  LumpedOutlet::LumpedOutlet(std::unique_ptr<lumped::Network> network,
                             CoupledFlow                     &source,
                             const unsigned int               connection,
                             const double                     rho_infinity)
    : owned(std::move(network))
    , network(owned.get())
    , source(&source)
    , connection(connection)
    , rho_infinity(rho_infinity)
  {
    state.y.reinit(this->network->n_unknowns());
    state.ydot.reinit(this->network->n_unknowns());
    this->network->initialize(0., state.y, state.ydot);
  }



  namespace
  {
    /// The outlet connection of @p model's FLOW block @p inlet (empty: the
    /// only one).
    unsigned int
    inlet_connection(const lumped::Model &model, const std::string &inlet)
    {
      const auto *block = model.network.find_block(
        lumped::outlet_network_inlet(model, inlet, "the 0D network"));
      AssertThrow(block != nullptr &&
                    dynamic_cast<const lumped::FlowBC *>(block) != nullptr &&
                    block->outlet_connections.size() == 1,
                  dealii::ExcMessage("The 0D network has no FLOW boundary "
                                     "condition '" +
                                     inlet + "' to take the outlet flow."));
      return block->outlet_connections[0];
    }
  } // namespace



  LumpedOutlet::LumpedOutlet(std::unique_ptr<lumped::Model> model_,
                             const std::string             &inlet)
    : model(std::move(model_))
    , network(&model->network)
    , connection(inlet_connection(*model, inlet))
    , rho_infinity(model->parameters.rho_infinity)
  {
    source = &dynamic_cast<CoupledFlow &>(
      network->replace_block(std::make_unique<CoupledFlow>(
        lumped::outlet_network_inlet(*model, inlet, "the 0D network"))));
    names.assign(network->n_unknowns(), "");
    for (const auto &[name, index] : model->named_unknowns())
      names[index] = name;
    source->set_step(0., 1., 0., 0.);
    state = coupling_start_state(*model, 1e-10);
  }



  lumped::State
  coupling_start_state(lumped::Model &model, const double tolerance)
  {
    lumped::Network   &network = model.network;
    const unsigned int n       = network.n_unknowns();
    lumped::State      state;
    state.y.reinit(n);
    state.ydot.reinit(n);
    for (const auto &[name, index] : model.named_unknowns())
      {
        const auto it = model.initial_values.find(name);
        if (it != model.initial_values.end())
          state.y[index] = it->second;
      }
    // At rest: as svZeroDSolver's steady start (unless the file turns it
    // off), the steady network at zero flow with its tables at their means.
    if (model.parameters.steady_initial)
      {
        network.set_steady(true);
        const double             h = model.period / 10.;
        lumped::GeneralizedAlpha steady(
          network, h, model.parameters.rho_infinity, tolerance, 30);
        for (unsigned int i = 0; i < 31; ++i)
          steady.step(state, h * i);
        network.set_steady(false);
        state.ydot = 0.;
      }
    network.initialize(0., state.y, state.ydot);
    return state;
  }



  double
  LumpedOutlet::trial(const double flow_end) const
  {
    source->set_step(step_time, step_size, step_flow_start, flow_end);
    lumped::State s = state;
    integrator->step(s, step_time);
    return s.y[network->pressure_index(connection)];
  }



  void
  LumpedOutlet::begin_step(const double time,
                           const double dt,
                           const double flow_start)
  {
    OutletModel::begin_step(time, dt, flow_start);
    if (!integrator || integrator_dt != dt)
      {
        integrator = std::make_unique<lumped::GeneralizedAlpha>(
          *network, dt, rho_infinity, 1e-10, 30);
        integrator_dt = dt;
      }
  }



  double
  LumpedOutlet::pressure(const double flow_end) const
  {
    return trial(flow_end);
  }



  double
  LumpedOutlet::dpressure_dflow(const double flow_end) const
  {
    // A central difference quotient; exact for a linear network.
    const double h = 1e-4 * std::max(1., std::abs(flow_end));
    return (trial(flow_end + h) - trial(flow_end - h)) / (2. * h);
  }



  void
  LumpedOutlet::commit(const double flow_end)
  {
    source->set_step(step_time, step_size, step_flow_start, flow_end);
    integrator->step(state, step_time);
  }



  std::vector<std::pair<std::string, double>>
  LumpedOutlet::states() const
  {
    std::vector<std::pair<std::string, double>> named;
    for (unsigned int i = 0; i < state.y.size(); ++i)
      named.emplace_back(names.empty() || names[i].empty() ?
                           "y" + std::to_string(i) :
                           names[i],
                         state.y[i]);
    return named;
  }



  void
  write_network_state(std::ostream &out, const lumped::State &state)
  {
    out << std::setprecision(std::numeric_limits<double>::max_digits10)
        << state.y.size();
    for (const double v : state.y)
      out << ' ' << v;
    for (const double v : state.ydot)
      out << ' ' << v;
    out << '\n';
  }



  void
  read_network_state(std::istream &in, lumped::State &state)
  {
    unsigned int n = 0;
    in >> n;
    AssertThrow(in && n == state.y.size(),
                dealii::ExcMessage("The checkpoint's 0D network state does "
                                   "not belong to this 0D network."));
    for (auto &v : state.y)
      in >> v;
    for (auto &v : state.ydot)
      in >> v;
    AssertThrow(!in.fail(), dealii::ExcMessage("Bad 0D network state."));
  }



  void
  LumpedOutlet::save(std::ostream &out) const
  {
    write_network_state(out, state);
  }



  void
  LumpedOutlet::load(std::istream &in)
  {
    read_network_state(in, state);
    // The same Newton iterates as the run that wrote the checkpoint.
    integrator.reset();
  }
} // namespace kessel::coupling
