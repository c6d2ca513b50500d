// Robustness of the implicit outlet coupling: the pipe of
// parameters/rcr-pipe.prm with Rp and Rd multiplied by 1, 10 and 100. The
// rank-one outlet term grows with the resistance; applied in the operator
// and corrected in the preconditioner by Sherman-Morrison, it must keep
// the GMRES iterations per Newton step within twice those of the original
// resistances (an explicit or preconditioner-blind coupling does not).

#include "threed_test.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::vector<double>                      per_newton;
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
      root_out() << std::setprecision(6) << "Rp, Rd x " << factor
                 << ": cap pressure " << std::setprecision(6)
                 << simulation->solver->cap_pressures()[1]
                 << " dyn/cm^2, GMRES per Newton step " << std::fixed
                 << std::setprecision(1) << per_newton.back()
                 << std::defaultfloat << ", within 2x of x 1: "
                 << (per_newton.back() <= 2. * per_newton[0] ? "yes" : "NO")
                 << '\n';
    }
}
