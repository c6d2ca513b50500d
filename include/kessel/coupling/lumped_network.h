#ifndef KESSEL_COUPLING_LUMPED_NETWORK_H
#define KESSEL_COUPLING_LUMPED_NETWORK_H

#include <deal.II/lac/full_matrix.h>

#include <kessel/coupling/lumped_outlet.h>
#include <kessel/lumped/generalized_alpha.h>
#include <kessel/lumped/model.h>

#include <iosfwd>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace kessel::coupling
{
  /**
   * One 0D network coupled at several faces at once: a closed loop whose
   * heart feeds the coupled model's inlet and whose beds take its outlets'
   * flows, so that every face's pressure depends on every face's flow. The
   * faces are the svZeroDSolver model's `external_solver_coupling_blocks`
   * (FLOW), in its layout for svFSI: a block at location "outlet" drains
   * the network into the coupled model (the heart's outflow into the
   * aorta's inlet face), one at location "inlet" feeds the coupled model's
   * outflow into the network (an outlet face into its RCR or coronary).
   * Each becomes a CoupledFlow, linear in time over the step.
   *
   * Over a step t_n -> t_n + dt the face pressures are a function
   * P(Q_{n+1}) of all face flows at the step end (each flow positive in the
   * coupled model's outward direction at its face, cm^3/s; pressures in
   * dyn/cm^2): a trial generalised-alpha step of the whole network, so the
   * coupled Newton iteration sees the network's own response, with the
   * k x k matrix dP/dQ by central differences for the implicit coupling (a
   * rank-k term). commit() takes the real step. The network steps at
   * (at most) its file's own time step, period / (points per cycle - 1):
   * a coupled step longer than that is taken in equal substeps, the face
   * flows linear over the whole coupled step (the heart's tanh valves
   * need svZeroDSolver's fine steps; a 3D model does not).
   */
  class LumpedNetworkCoupling
  {
  public:
    /**
     * @p model read from an svZeroDSolver file with coupling blocks named
     * @p faces (in the coupled model's face order). The network starts from
     * the model's initial values, made steady if its steady_initial is on;
     * it steps with the model's rho_infinity and absolute tolerance.
     */
    LumpedNetworkCoupling(std::unique_ptr<lumped::Model>  model,
                          const std::vector<std::string> &faces);

    unsigned int
    n_faces() const;

    /// Whether face @p i feeds the coupled model (its inlet, the heart's
    /// outflow) rather than taking its outflow.
    bool
    feeds_model(const unsigned int i) const;

    void
    begin_step(const double               time,
               const double               dt,
               const std::vector<double> &flow_start);

    /// The face pressures after a trial step to @p flow_end.
    std::vector<double>
    pressures(const std::vector<double> &flow_end) const;

    /// dP_i/dQ_j at @p flow_end (central differences, 2k trial steps).
    dealii::FullMatrix<double>
    jacobian(const std::vector<double> &flow_end) const;

    /// Takes the step with the final flows.
    void
    commit(const std::vector<double> &flow_end);

    /// The network's state (every unknown, svZeroDSolver's names).
    const lumped::State &
    state() const;

    const lumped::Model &
    model() const;

    /// Every unknown of the network by svZeroDSolver's name, with its
    /// value (CGS), for the run's state history.
    std::vector<std::pair<std::string, double>>
    named_state() const;

    /// The state (y, y') by name, for a periodic start.
    std::map<std::string, std::pair<double, double>>
    named_rates() const;

    /// Replaces the committed state's unknowns named in @p values (y, y')
    /// between steps: the surrogate-Newton step of a closed loop.
    void
    set_named_state(
      const std::map<std::string, std::pair<double, double>> &values);

    /// The network's substeps in a coupled step of @p dt (s).
    unsigned int
    substeps_per_step(const double dt) const;

    void
    save(std::ostream &out) const;
    void
    load(std::istream &in);

  private:
    std::unique_ptr<lumped::Model> network_model;
    std::vector<CoupledFlow *>     sources;
    /// Per face: the pressure unknown, and the sign that turns the
    /// connection's flow direction into the coupled model's outward one.
    std::vector<unsigned int> pressure_index;
    std::vector<double>       sign;
    lumped::State             current;
    double                    step_time = 0., step_size = 0.;
    std::vector<double>       step_flow_start;
    mutable std::unique_ptr<lumped::GeneralizedAlpha> integrator;
    double                                            integrator_dt = 0.;
    unsigned int                                      substeps      = 1;

    /// The step from @p state to @p flow_end at the faces (its substeps).
    void
    take_step(lumped::State &state, const std::vector<double> &flow_end) const;
  };
} // namespace kessel::coupling

#endif
