#ifndef KESSEL_THREED_NAVIER_STOKES_H
#define KESSEL_THREED_NAVIER_STOKES_H

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>

#include <kessel/coupling/outlet_model.h>
#include <kessel/threed/flow_mesh.h>
#include <kessel/threed/inflow.h>
#include <kessel/threed/linear_solver.h>
#include <kessel/threed/membrane_wall.h>

#include <boost/serialization/version.hpp>

#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace kessel::coupling
{
  class LumpedNetworkCoupling;
}

namespace kessel::threed
{
  /// Physics and time stepping of the 3D solver (CGS).
  struct FlowParameters
  {
    double density = 1.06, viscosity = 0.04;
    double time_step    = 1e-3;
    double rho_infinity = 0.5;
    /// The generalised-alpha levels of rho_infinity (Jansen, Whiting and
    /// Hulbert 2000): alpha_m, alpha_f and gamma = 1/2 + alpha_m - alpha_f.
    struct Levels
    {
      double alpha_m, alpha_f, gamma;
    };
    Levels
    levels() const
    {
      const double alpha_m = (3. - rho_infinity) / (2. * (1. + rho_infinity));
      const double alpha_f = 1. / (1. + rho_infinity);
      return {alpha_m, alpha_f, 0.5 + alpha_m - alpha_f};
    }
    /// Stabilisation constants of tau_M (C_I for linear elements, C_t).
    double c_inverse = 36., c_time = 4.;
    /// Viscous term with grad u + grad u^T (traction outlets) or grad u.
    bool symmetric_viscous = true;
    /// Backflow stabilisation coefficient beta (dimensionless).
    double       backflow              = 0.2;
    unsigned int max_newton_iterations = 10;
    double       residual_tolerance = 1e-6, absolute_tolerance = 1e-10;
    double       increment_tolerance = 1e-6;
    /// Modified Newton: the tangent of the predictor for the whole step
    /// (refreshed when convergence is slow).
    bool reuse_tangent = true;
    /// Halvings of a failed step before the exact-tangent attempt (0: a
    /// failed step is not retried).
    unsigned int step_retries = 2;
    /// Testing: the first attempt of this step fails (0: none).
    unsigned int           fail_step = 0;
    LinearSolverParameters linear;
    /// The vessel wall: rigid or a membrane (coupled momentum method).
    WallParameters wall;

    static void
    declare_parameters(dealii::ParameterHandler &prm);
    void
    parse_parameters(dealii::ParameterHandler &prm);
  };

  /// One time step as the solver reports it.
  struct StepReport
  {
    unsigned int step              = 0;
    double       time              = 0.;
    unsigned int newton_iterations = 0, linear_iterations = 0;
    double       momentum_residual = 0., continuity_residual = 0.;
    double       relative_residual = 0., relative_increment = 0.;
    /// Sum of all cap flows and the wall's volume rate (cm^3/s), and that
    /// sum over the largest inflow of the run so far.
    double mass_balance = 0., relative_mass_balance = 0.;
    /// The wall's volume rate, int_wall u.n (cm^3/s, outward; 0 if rigid).
    double wall_flow = 0.;
    double wall_time = 0.;
    bool   converged = false;
    /// Why the step failed (empty if it converged).
    std::string failure;
    /// Length of the step (s) and the substeps it was taken in (1 unless
    /// it was retried).
    double       dt       = 0.;
    unsigned int substeps = 1;
    /// The failed attempts before the step succeeded (or before it was
    /// given up), each with its cause.
    std::vector<std::string> retries;
  };

  /// Norms of a velocity field over the mesh (cm^{3/2}/s).
  struct VelocityNorms
  {
    /// L2 norms of div u and of grad u.
    double divergence = 0., gradient = 0.;
    /// The divergence that the discrete continuity equation sees: the L2
    /// norm of div u's lumped projection onto the pressure space,
    /// sqrt(sum_i b_i^2 / m_i), b_i = (phi_i, div u), m_i = (phi_i, 1) (a
    /// P1 interpolant of a divergence-free field is not pointwise
    /// divergence free).
    double weak_divergence = 0.;
  };

  /// What NavierStokes::project_velocity() did (CGS).
  struct ProjectionReport
  {
    VelocityNorms before, after;
    /// Cap flows (cm^3/s, outward, in cap order) before and after.
    std::vector<double> flows_before, flows_after;
    unsigned int        newton_iterations = 0, linear_iterations = 0;
    double              wall_time = 0.;
    bool                converged = false;
    /// Why the projection failed (the field is then left as it was).
    std::string failure;
  };

  /**
   * Incompressible Navier–Stokes on a rigid vessel: P1-P1 (tetrahedra) or
   * Q1-Q1 (hexahedra) with SUPG/PSPG/LSIC stabilisation, the residual-based
   * form of Taylor, Hughes & Zarins (1998) and Bazilevs et al. (2007) in the
   * scaling of svMultiPhysics:
   *   (w, rho(u_t + u.grad u)) + (grad w, mu(grad u + grad u^T))
   *   - (div w, p) + (q, div u) + (tau_M (rho u.grad w + grad q), r_M)
   *   + (tau_C div w, div u) + sum_k P_k (w, n)_{Gamma_k} = 0,
   * r_M = rho(u_t + u.grad u) + grad p, tau_M = (rho sqrt(C_t/dt^2 + u.G u
   * + C_I nu^2 G:G))^{-1}, tau_C = (tau_M tr G)^{-1}. Time: generalised-alpha
   * for first-order systems (Jansen, Whiting & Hulbert 2000): momentum at
   * u_{n+alpha_f}, u_t at n+alpha_m; pressure, outlet tractions and the
   * Galerkin continuity term at n+1, so that the cap flows balance at every
   * step (the algebraic constraint holds at the step end, as the pressure
   * that enforces it). Newton with the tangent linearised exactly except
   * that tau_M, tau_C are frozen; outlet pressures P_k(Q_k) are implicit
   * through rank-one terms (SystemOperator). Walls are no-slip or a
   * membrane of the coupled momentum method (WallParameters: its velocity
   * is the fluid's, its displacement d_{n+1} = d_n + dt ((1 - gamma) u_n +
   * gamma u_{n+1}) a state of the step, its terms in the same Newton
   * solve), the inlet carries an InflowProfile, other caps an OutletModel.
   */
  class NavierStokes
  {
  public:
    NavierStokes(FlowMesh             &mesh,
                 const FlowParameters &parameters,
                 std::ostream         &log);
    ~NavierStokes();

    /// The inlet cap and its profile (before setup()).
    void
    set_inlet(unsigned int face_id, std::shared_ptr<InflowProfile> profile);

    /// The outlet model of cap @p face_id (before setup()).
    void
    set_outlet(unsigned int                           face_id,
               std::shared_ptr<coupling::OutletModel> model);

    /**
     * One 0D network closes several caps at once (before setup()):
     * @p face_ids are the caps in the network's face order. Every cap's
     * pressure is a function of every cap's flow; the k x k dP/dQ enters
     * the Newton matrix as a rank-k term. If the inlet is among them (a
     * closed loop whose heart drives the model), no inflow is prescribed
     * and set_inlet() is not needed.
     */
    void
    set_network(std::shared_ptr<coupling::LumpedNetworkCoupling> network,
                const std::vector<unsigned int>                 &face_ids);

    /// Distributes dofs, builds matrices, cap vectors; u = 0, p = 0.
    /// set_inlet() and set_outlet() may also be called after setup() to
    /// swap a cap's condition (a steady start, then the pulsatile run).
    void
    setup();

    /**
     * Replaces the solution by @p initial (4 components: velocity in cm/s,
     * pressure in dyn/cm^2) interpolated at the nodes, with the no-slip and
     * inlet values of the current time imposed on top; u_t = 0 (after
     * setup()).
     */
    void
    set_initial_condition(const dealii::Function<3> &initial);

    /**
     * Makes the current velocity (a mapped initial condition) divergence
     * free: one implicit step of the stabilised Stokes equations, of the
     * run's time step, ending at the current time, from the current
     * velocity, with the walls, the inflow and the outlet couplings of the
     * run. Over a step this short the inertia term rho (u - u_0)/dt
     * dominates the viscous one, so the result is close to the L2-nearest
     * field that satisfies continuity and the boundary conditions (a
     * discrete Leray projection that keeps no-slip). The outlet states,
     * the clock and the pressure are kept (the pressure of the step is the
     * projection's multiplier; the run's pressure is algebraic and its
     * first step does not read the initial one); u_t = 0. Collective.
     */
    ProjectionReport
    project_velocity();

    /// Norms of the current velocity. Collective.
    VelocityNorms
    velocity_norms() const;

    /// Restarts the clock at @p time with step count 0 and u_t = 0, keeping
    /// the solution (after a steady start).
    void
    reset_time(double time = 0.);

    /// Changes the time step (s) for the following steps.
    void
    set_time_step(double time_step);

    /// The generalised-alpha spectral radius at infinite step for the
    /// following steps (the steady start's pseudo steps take 0: they damp
    /// the error by rho_infinity each once the step is large).
    void
    set_rho_infinity(double rho_infinity);

    /// The current spectral radius (the Flow parameters' unless changed).
    double
    rho_infinity() const;

    /**
     * Advances one time step of the Time step parameter. A failed attempt
     * (Newton or FGMRES not converging, a residual that is not finite)
     * commits nothing; the step is then taken again from the last good
     * state in 2, 4, ... substeps (Step retries halvings), the substeps
     * kept for the next few steps, and at last with the exact Newton tangent
     * and a ten times tighter linear tolerance. If every attempt fails, the
     * state is the last good one and the report is not converged.
     */
    StepReport
    advance();

    double
    time() const;
    unsigned int
    step() const;

    /// Caps in face-id order: names, flow (cm^3/s, outward) and mean
    /// pressure (dyn/cm^2) of the current solution.
    const std::vector<std::string> &
    cap_names() const;
    std::vector<double>
    cap_flows() const;
    std::vector<double>
    cap_pressures() const;

    /// The wall's volume rate int_wall u.n (cm^3/s, outward) and the
    /// volume its displacement d has added, int_wall d.n (cm^3), of the
    /// current solution (0 with rigid walls). Collective.
    double
    wall_flow() const;
    double
    wall_volume_change() const;

    /**
     * Sets the membrane wall's displacement to its static equilibrium with
     * the current pressure (a mapped initial condition): K d = int_wall p
     * N n with the membrane's stiffness and tissue support K and the rims
     * clamped, solved by CG with AMG. A start from a pressure without it
     * would begin with the wall deflated, and its first steps would draw
     * the volume that fills it from the outlets. Returns the volume the
     * wall then holds, int_wall d.n (cm^3); 0 with rigid walls. Collective.
     */
    double
    charge_wall();

    /**
     * The wall's compliance dV/dp (cm^5/dyn): the volume int_wall d.n the
     * wall holds under a uniform unit pressure (K d = int_wall N n, as
     * charge_wall()); the displacement is left as it was. It stores volume
     * in front of the outlets and lengthens the model's time constants
     * (PeriodicWatch). 0 with rigid walls. Collective.
     */
    double
    wall_compliance();

    /// Adds to the wall's displacement its response to a uniform pressure
    /// @p dp (dyn/cm^2): the surrogate-Newton step moves the wall's
    /// pressure as one of the outlet system's states. Collective.
    void
    shift_wall(double dp);

    /// The wall displacement (cm) at @p points on the wall (collective, as
    /// evaluate(); 0 with rigid walls and off the wall).
    std::vector<dealii::Tensor<1, 3>>
    wall_displacement(const std::vector<dealii::Point<3>> &points) const;

    /// Velocity (cm/s, components 0-2) and pressure (dyn/cm^2, component
    /// 3) of the current solution at @p points (collective: every rank
    /// gets the values at its own points; points outside the mesh give 0,
    /// and false in @p inside if given).
    std::vector<dealii::Tensor<1, 4>>
    evaluate(const std::vector<dealii::Point<3>> &points,
             std::vector<bool>                   *inside = nullptr) const;

    /**
     * Everything a restart needs, independent of the number of ranks: the
     * solution and its time derivative per vertex of the serial mesh
     * (u, p, u_t, p_t: 8 values per vertex, in cm/s, dyn/cm^2 and their
     * rates), the clock, and the PVD records of the fields written so far.
     * The outlet models' states are saved by their owners.
     */
    struct State
    {
      double                                      time           = 0.;
      unsigned int                                step           = 0;
      double                                      largest_inflow = 0.;
      unsigned int                                output_count   = 0;
      std::vector<std::pair<double, std::string>> pvd_records;
      std::vector<double>                         values;
      /// With `Wall model = cmm`: the wall displacement per vertex of the
      /// serial mesh (4 values, the last 0; cm), else empty.
      std::vector<double> wall_displacement;
      /// With `Rebuild preconditioner = when slower`: the system the kept
      /// preconditioner was built from (old solution, old rate and iterate:
      /// 12 values per vertex; empty if none), its step length (s) and
      /// continuity scale, and its age (steps served, FGMRES per Newton
      /// iteration of its first and of the last step, rebuild asked).
      std::vector<double> preconditioner_origin;
      double              origin_dt = 0., origin_scale = 1.;
      unsigned int        age_steps      = 0;
      double              age_built_rate = 0., age_last_rate = 0.;
      bool                age_rebuild = true;

      template <class Archive>
      void
      serialize(Archive &archive, const unsigned int version)
      {
        archive &time &step &largest_inflow &output_count &pvd_records &values;
        if (version > 0)
          archive &preconditioner_origin &origin_dt &origin_scale &age_steps
            &age_built_rate &age_last_rate &age_rebuild;
        if (version > 1)
          archive &wall_displacement;
      }
    };

    /// The state, gathered on rank 0 (values empty elsewhere). Collective.
    State
    save_state() const;

    /// Restores a state saved on any number of ranks (every rank passes
    /// the same @p state). Collective.
    void
    load_state(const State &state);

    /// Where the momentum residual of the last Newton iteration is largest
    /// (a mesh vertex, cm) and its size, for failure messages. Collective.
    std::pair<dealii::Point<3>, double>
    largest_residual() const;

    /// Writes velocity and pressure as PVTU (and appends to solution.pvd).
    void
    write_fields(const std::string &directory);

    unsigned long
    n_dofs() const;

    dealii::TimerOutput &
    timer();

  private:
    /// One attempt at a step of length @p dt (equal to the parameters'
    /// time step, which the assembly reads) from the committed state:
    /// commits (solution, time, outlets) only if it converges; does not
    /// count steps (newton.cc).
    StepReport
    attempt_step(double dt);
    void
    assemble(bool with_matrix);
    void
    set_boundary_values(double t);
    /// The caps closed by tractions (cap_coupling.cc): their step starts
    /// at the committed flows; their pressures P(Q) of the current iterate
    /// added to the residual, with dP/dQ returned (k x k over the coupled
    /// caps in cap order); the converged flows committed, with the caps'
    /// flow sum and the inflow (cm^3/s) returned.
    void
    begin_cap_step(double dt);
    dealii::FullMatrix<double>
    add_cap_tractions();
    std::pair<double, double>
    commit_caps();
    /// The membrane wall (wall_coupling.cc): its dofs, flux weights and
    /// displacement (in setup()); its terms added to the residual and
    /// tangent (in assemble()); its displacement at n+alpha_f of the
    /// current iterate (in compute_levels()); and the step's end committed,
    /// with the wall's volume rate (cm^3/s) returned.
    void
    setup_wall();
    /// The membrane's dofs, and its rims on the caps held (zero velocity
    /// in zero_constraints, before they close).
    void
    hold_wall_rims();
    void
    assemble_wall(bool with_matrix);
    void
    compute_wall_level(double dt);
    double
    commit_wall(double dt);
    /// charge_wall() from the current pressure, or from a uniform unit
    /// pressure (wall_compliance()).
    double
    solve_wall_charge(bool unit_pressure);
    /// The generalised-alpha levels of the current iterate (u_t at n+1 in
    /// @p rate_new, the ghosted states the assembly reads).
    void
    compute_levels(BlockVector &rate_new, double dt);

    /// Preconditioner kept over steps (preconditioner_reuse.cc): whether the
    /// next build is due, a build from the assembled (scaled) Jacobian with
    /// the record of what it was built from (unless @p record_origin is
    /// false: the caller has that record), and the same build again from
    /// such a record (a resumed run, so that it repeats the uninterrupted
    /// one bit for bit).
    bool
    preconditioner_rebuild_due() const;
    void
    build_preconditioner(double continuity_scale,
                         double dt,
                         bool   record_origin = true);
    void
    rebuild_preconditioner_from_origin();
    /// The continuity rows of the residual (and of the Jacobian if
    /// @p with_matrix) multiplied by @p scale: one place for the scaling
    /// that the Newton step and the rebuild from a record must share.
    void
    scale_continuity_rows(double scale, bool with_matrix);

    struct Data;
    std::unique_ptr<Data> d;
  };
} // namespace kessel::threed

// Version 1 added the preconditioner's origin, version 2 the wall
// displacement; older checkpoints still read.
BOOST_CLASS_VERSION(kessel::threed::NavierStokes::State, 2)

#endif
