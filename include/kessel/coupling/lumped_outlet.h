#ifndef KESSEL_COUPLING_LUMPED_OUTLET_H
#define KESSEL_COUPLING_LUMPED_OUTLET_H

#include <kessel/coupling/outlet_model.h>
#include <kessel/lumped/boundary_conditions.h>
#include <kessel/lumped/generalized_alpha.h>
#include <kessel/lumped/network.h>

#include <memory>

namespace kessel::coupling
{
  /**
   * A flow source for coupling: Q varies linearly from Q_n to Q_{n+1} over
   * the current step (cm^3/s), set by the coupled solver.
   */
  class CoupledFlow : public lumped::BoundaryCondition
  {
  public:
    explicit CoupledFlow(const std::string &name);

    void
    set_step(const double time,
             const double dt,
             const double q_start,
             const double q_end);

    void
    assemble(const double time, lumped::LocalAssembler &a) const override;

  private:
    double t0 = 0., h = 1., q0 = 0., q1 = 0.;
  };



  /**
   * Any 0D network as an outlet: the coupled model's outlet flow drives the
   * network's CoupledFlow block, and the outlet pressure is the pressure at
   * that block's connection after one generalised-alpha step of the
   * network. The blocks (CORONARY, RCR, vessels, ...) are the 0D solver's
   * own, so a model exists once. Per step the map Q_{n+1} -> P_{n+1} is
   * taken affine, from two trial steps (exact for linear networks); commit()
   * takes the real step.
   */
  class LumpedOutlet : public OutletModel
  {
  public:
    /**
     * @p network must be finalized and contain @p source, whose outlet
     * connection @p connection is the coupling point.
     */
    LumpedOutlet(std::unique_ptr<lumped::Network> network,
                 CoupledFlow                     &source,
                 const unsigned int               connection,
                 const double                     rho_infinity = 0.5);

    void
    begin_step(const double time,
               const double dt,
               const double flow_start) override;
    double
    pressure(const double flow_end) const override;
    double
    dpressure_dflow(const double flow_end) const override;
    void
    commit(const double flow_end) override;

  private:
    /// The pressure after a trial step to @p flow_end.
    double
    trial(const double flow_end);

    std::unique_ptr<lumped::Network>          network;
    CoupledFlow                              &source;
    const unsigned int                        connection;
    const double                              rho_infinity;
    lumped::State                             state;
    std::unique_ptr<lumped::GeneralizedAlpha> integrator;
    double                                    integrator_dt = 0.;
    double                                    p_at_zero = 0., slope = 0.;
  };
} // namespace kessel::coupling

#endif
