// Robustness of the implicit outlet coupling: the pipe of
// parameters/rcr-pipe.prm with Rp and Rd multiplied by 1, 10 and 100. The
// rank-one outlet term dP/dQ v v^T grows with the resistance; in the
// Newton matrix it keeps the Newton iterations per step unchanged (an
// explicit coupling, P from the last iterate, is a fixed point with about
// the factor (dP/dQ) A dt / (rho L) = 0.5, 5, 50 here and diverges from
// x 10 on), and applied in the operator and corrected in the
// preconditioner by Sherman-Morrison it keeps the GMRES iterations per
// Newton step within twice those of x 1. (A
// rank-one term costs GMRES at most one iteration in exact arithmetic, so
// even a preconditioner blind to it passes the second check: 8.8, 9.6, 9.9
// iterations measured without the correction, against 7.8, 8.7, 9.0 with
// it; with the outlet's term in the Schur complement as well and the
// continuity rows scaled, 7.0 at every factor.) The preconditioner is
// built at every step here: the test measures how well one built for the
// step's matrix handles the outlet term (kept over steps, the default, its
// age adds iterations of its own: 7.6, 7.7, 7.9).

#include "threed_test.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::vector<double>                      per_newton, newton_per_step;
  for (const double factor : {1., 10., 100.})
    {
      std::ostringstream prm;
      prm << "set Model = navier-stokes\n"
          << "subsection Built-in model\n set Radius = 1\n set Length = 10\n"
          << "end\nsubsection Meshing\n set Edge size = 0.4\n"
          << " set Elements per circle = 16\nend\n"
          << "subsection Navier-Stokes\n set Time step = 0.01\n"
          << " set Outlet conditions = outlet: RCR " << 121. * factor << ' '
          << 1.5e-4 / factor << ' ' << 1212. * factor << " 0\n"
          << " subsection Mesh\n  set Source = cylinder\n end\n"
          << " subsection Inflow\n  set File = " KESSEL_SOURCE_DIR
             "/parameters/pipe_inflow.flow\n"
          << "  set Inflow positive into model = false\n end\n"
          << " subsection Nonlinear solver\n"
          << "  set Relative residual tolerance = 1e-6\n end\n"
          << " subsection Linear solver\n"
          << "  set Rebuild preconditioner = every step\n end\n"
          << "end\n";
      const auto    run = parse_run(prm.str());
      std::ofstream sink;
      auto          simulation = run.make_simulation(MPI_COMM_WORLD, sink);
      unsigned int  newton = 0, gmres = 0;
      for (unsigned int step = 0; step < 15; ++step)
        {
          const auto r = simulation->solver->advance();
          AssertThrow(r.converged, dealii::ExcMessage(r.failure));
          newton += r.newton_iterations;
          gmres += r.linear_iterations;
        }
      per_newton.push_back(double(gmres) / newton);
      newton_per_step.push_back(newton / 15.);
      root_out()
        << std::setprecision(6) << "Rp, Rd x " << factor << ": cap pressure "
        << std::setprecision(6) << simulation->solver->cap_pressures()[1]
        << " dyn/cm^2, Newton per step " << std::fixed << std::setprecision(2)
        << newton_per_step.back() << " (at most x 1 + 0.5: "
        << (newton_per_step.back() <= newton_per_step[0] + 0.5 ? "yes" : "NO")
        << "), GMRES per Newton step " << std::setprecision(1)
        << per_newton.back() << std::defaultfloat << ", within 2x of x 1: "
        << (per_newton.back() <= 2. * per_newton[0] ? "yes" : "NO") << '\n';
    }
}
