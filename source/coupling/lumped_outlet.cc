#include <deal.II/base/exceptions.h>

#include <kessel/coupling/lumped_outlet.h>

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
    : network(std::move(network))
    , source(source)
    , connection(connection)
    , rho_infinity(rho_infinity)
  {
    state.y.reinit(this->network->n_unknowns());
    state.ydot.reinit(this->network->n_unknowns());
    this->network->initialize(0., state.y, state.ydot);
  }



  double
  LumpedOutlet::trial(const double flow_end)
  {
    source.set_step(step_time, step_size, step_flow_start, flow_end);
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
    // The affine map Q_{n+1} -> P_{n+1} of this step.
    const double q = std::max(1., std::abs(flow_start));
    p_at_zero      = trial(0.);
    slope          = (trial(q) - p_at_zero) / q;
  }



  double
  LumpedOutlet::pressure(const double flow_end) const
  {
    return p_at_zero + slope * flow_end;
  }



  double
  LumpedOutlet::dpressure_dflow(const double) const
  {
    return slope;
  }



  void
  LumpedOutlet::commit(const double flow_end)
  {
    source.set_step(step_time, step_size, step_flow_start, flow_end);
    integrator->step(state, step_time);
  }
} // namespace kessel::coupling
