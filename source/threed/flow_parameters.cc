// The 3D solver's physics and time-stepping parameters.
#include <kessel/threed/navier_stokes.h>

namespace kessel::threed
{
  void
  FlowParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.declare_entry("Density",
                      "1.06",
                      dealii::Patterns::Double(0.),
                      "Blood density rho (g/cm^3).");
    prm.declare_entry("Viscosity",
                      "0.04",
                      dealii::Patterns::Double(0.),
                      "Dynamic viscosity mu (g/(cm s) = P).");
    prm.declare_entry("Time step",
                      "0.001",
                      dealii::Patterns::Double(0.),
                      "Time step dt (s).");
    prm.declare_entry("rho_infinity",
                      "0.5",
                      dealii::Patterns::Double(0., 1.),
                      "Spectral radius of the generalised-alpha method at "
                      "infinite frequency (dimensionless; 0 damps most, 1 "
                      "none).");
    prm.declare_entry("Viscous term",
                      "symmetric",
                      dealii::Patterns::Selection("symmetric|laplacian"),
                      "(grad w, mu (grad u + grad u^T)), whose natural "
                      "boundary condition is the traction, or (grad w, mu "
                      "grad u), whose outlets are the pseudo-traction -p n + "
                      "mu du/dn and let Poiseuille flow leave undisturbed; "
                      "the same for divergence-free flow.");
    prm.declare_entry("Backflow stabilization",
                      "0.2",
                      dealii::Patterns::Double(0.),
                      "beta of the outlet traction beta rho (u.n)_- u "
                      "(Esmaily-Moghadam et al. 2011; dimensionless, 0 "
                      "switches it off): damps the energy that flow "
                      "entering through an outlet brings in.");
    prm.declare_entry("C_I",
                      "36",
                      dealii::Patterns::Double(0.),
                      "Inverse-estimate constant of tau_M (dimensionless; 36 "
                      "for linear elements).");
    prm.declare_entry("C_t",
                      "4",
                      dealii::Patterns::Double(0.),
                      "Time-scale constant of tau_M, the C_t/dt^2 term "
                      "(dimensionless).");
    prm.enter_subsection("Nonlinear solver");
    prm.declare_entry("Maximum iterations",
                      "10",
                      dealii::Patterns::Integer(1),
                      "Newton iterations per time step before the step "
                      "fails.");
    prm.declare_entry("Relative residual tolerance",
                      "1e-6",
                      dealii::Patterns::Double(0.),
                      "Converged when the momentum and continuity residual "
                      "norms are this fraction of their values at the "
                      "predictor (dimensionless) ...");
    prm.declare_entry("Absolute residual tolerance",
                      "1e-10",
                      dealii::Patterns::Double(0.),
                      "... or below this absolute value (momentum rows in "
                      "dyn, continuity rows in cm^3/s) ...");
    prm.declare_entry("Tangent",
                      "once per step",
                      dealii::Patterns::Selection(
                        "every iteration|once per step"),
                      "Newton matrix: reassembled at every iteration (Newton) "
                      "or assembled at the predictor and reused by the "
                      "step's further iterations (modified Newton, refreshed "
                      "when an iteration reduces the residual less than "
                      "tenfold; each iteration is cheaper).");
    prm.declare_entry("Increment tolerance",
                      "0",
                      dealii::Patterns::Double(0.),
                      "... and the last Newton update of velocity and "
                      "pressure is this fraction of the solution "
                      "(dimensionless; 0: the Relative residual tolerance, "
                      "so that a looser residual tolerance is not undone "
                      "by a strict increment).");
    prm.declare_entry("Step retries",
                      "2",
                      dealii::Patterns::Integer(0, 8),
                      "A time step that fails (Newton or FGMRES do not "
                      "converge, or the residual is not finite) is taken "
                      "again from the last good state in 2, 4, ... substeps, "
                      "this many halvings (dimensionless; the substeps are "
                      "kept for three more steps), then once more with the "
                      "exact Newton tangent and a ten times tighter linear "
                      "tolerance; only then does the run stop, with a "
                      "checkpoint of the last good step. 0: a failed step "
                      "stops the run.");
    prm.declare_entry("Fail first attempt of step",
                      "0",
                      dealii::Patterns::Integer(0),
                      "For testing the recovery: the first attempt of this "
                      "time step (a step number, dimensionless; 0: none) is "
                      "reported as failed.");
    prm.leave_subsection();
    LinearSolverParameters::declare_parameters(prm);
    WallParameters::declare_parameters(prm);
  }



  void
  FlowParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    density           = prm.get_double("Density");
    viscosity         = prm.get_double("Viscosity");
    time_step         = prm.get_double("Time step");
    rho_infinity      = prm.get_double("rho_infinity");
    c_inverse         = prm.get_double("C_I");
    c_time            = prm.get_double("C_t");
    symmetric_viscous = prm.get("Viscous term") == "symmetric";
    backflow          = prm.get_double("Backflow stabilization");
    AssertThrow(density > 0. && viscosity > 0. && time_step > 0.,
                dealii::ExcMessage("Navier-Stokes: Density, Viscosity and "
                                   "Time step must be positive."));
    prm.enter_subsection("Nonlinear solver");
    max_newton_iterations = prm.get_integer("Maximum iterations");
    residual_tolerance    = prm.get_double("Relative residual tolerance");
    absolute_tolerance    = prm.get_double("Absolute residual tolerance");
    increment_tolerance   = prm.get_double("Increment tolerance");
    step_retries          = prm.get_integer("Step retries");
    fail_step             = prm.get_integer("Fail first attempt of step");
    if (increment_tolerance == 0.)
      increment_tolerance = residual_tolerance;
    reuse_tangent = prm.get("Tangent") == "once per step";
    prm.leave_subsection();
    linear.parse_parameters(prm);
    wall.parse_parameters(prm);
    if (linear.tolerance == 0.)
      linear.tolerance = residual_tolerance;
  }
} // namespace kessel::threed
