#ifndef KESSEL_COUPLING_LUMPED_OUTLET_H
#define KESSEL_COUPLING_LUMPED_OUTLET_H

#include <kessel/coupling/outlet_model.h>
#include <kessel/lumped/boundary_conditions.h>
#include <kessel/lumped/generalized_alpha.h>
#include <kessel/lumped/model.h>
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
   * The start state of @p model's network for coupling: its initial values
   * (zero where none are given), made steady (31 steps of T/10, Newton to
   * @p tolerance) if the file's steady_initial is on, then handed to the
   * blocks (Network::initialize). The coupled flow sources must be set to
   * zero flow before.
   */
  lumped::State
  coupling_start_state(lumped::Model &model, const double tolerance);

  /// A 0D network's state (y, ydot) as text, at full precision, for
  /// checkpoints.
  void
  write_network_state(std::ostream &out, const lumped::State &state);

  /// Reads what write_network_state() wrote into @p state, whose size must
  /// match (else the checkpoint belongs to another network).
  void
  read_network_state(std::istream &in, lumped::State &state);



  /**
   * Any 0D network as an outlet, linear or not (valves, stenosis terms):
   * the coupled model's outlet flow drives the network's CoupledFlow block,
   * and the outlet pressure is the pressure at that block's connection
   * after one generalised-alpha step of the network. The blocks (CORONARY,
   * RCR, vessels, valves, ...) are the 0D solver's own, so a model exists
   * once. pressure() takes the trial step to the given flow, so the coupled
   * Newton iteration sees the network's own P(Q_{n+1}); dP/dQ is its
   * difference quotient; commit() takes the real step. Linear networks are
   * better served by LinearNetworkOutlet (exact steps, the limit cycle).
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

    /**
     * The svZeroDSolver model @p model seen from its FLOW block @p inlet
     * (empty: the only one), which is replaced by the coupled flow. The
     * network starts from @p model's initial values (zero where none are
     * given), made steady at zero flow if the file's steady_initial is on
     * (svZeroDSolver's default). @p model's unknown names name the states,
     * its rho_infinity is the step's.
     */
    LumpedOutlet(std::unique_ptr<lumped::Model> model,
                 const std::string             &inlet);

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
    /// Every unknown of the network (pressures, flows, internal variables)
    /// by its svZeroDSolver name.
    std::vector<std::pair<std::string, double>>
    states() const override;
    void
    save(std::ostream &out) const override;
    void
    load(std::istream &in) override;

  private:
    /// The pressure after a trial step to @p flow_end.
    double
    trial(const double flow_end) const;

    std::unique_ptr<lumped::Model>   model; // may be null
    std::unique_ptr<lumped::Network> owned; // may be null
    lumped::Network                 *network;
    CoupledFlow                     *source;
    const unsigned int               connection;
    const double                     rho_infinity;
    lumped::State                    state;
    /// Mutable: trial steps are taken in the const pressure().
    mutable std::unique_ptr<lumped::GeneralizedAlpha> integrator;
    double                                            integrator_dt = 0.;
    std::vector<std::string>                          names;
  };
} // namespace kessel::coupling

#endif
