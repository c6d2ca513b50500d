// Newton/Krylov robustness on a pulmonary-like model (issue 20): the
// built-in tree with 8 outlets, each an RCR of pulmonary size (Rp = 2000,
// Rd = 15000 dyn s/cm^5, C = 1.333e-5 cm^5/dyn, so the outlet pressures
// are far larger than the viscous ones), Newton to 1e-4 from a zero start
// with the inflow rising, and Rp, Rd multiplied by 1, 10 and 100. A real
// pulmonary artery of this kind took 5-7 Newton iterations per step and
// 15 -> 60 GMRES iterations per Newton step, growing as the inflow rose.
// Checked: at most 3 Newton iterations in every step and at most 15
// GMRES iterations per Newton step on average, for every factor (measured
// before the continuity scaling and the outlets' term in the Schur
// complement: 4.5-5 Newton and about 19 GMRES), and the cap flows conserve
// mass to the Newton tolerance (the solution must not change with how the
// system is solved).

#include "threed_test.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const double factor : {1., 10., 100.})
    {
      std::ostringstream conditions;
      for (unsigned int k = 1; k <= 8; ++k)
        {
          std::ostringstream name;
          if (k < 8)
            name << "outlet_0" << k;
          else
            name << "outlet_trunk";
          conditions << (k > 1 ? "; " : "") << name.str() << ": RCR "
                     << 2000. * factor << ' ' << 1.333e-5 / factor << ' '
                     << 15000. * factor << " 0";
        }
      std::ostringstream prm;
      prm
        << "set Model = navier-stokes\n"
        << "subsection Built-in model\n set Model = tree\n"
        << " set Radius = 1\n set Length = 10\n set Daughter radius = 0.35\n"
        << " set Daughter length = 3\n set Daughter angle = 70\n"
        << " set Tree outlets = 8\nend\n"
        << "subsection Meshing\n set Edge size = 0.3\n"
        << " set Elements per circle = 12\nend\n"
        << "subsection Navier-Stokes\n set Time step = 0.01\n"
        << " set Outlet conditions = " << conditions.str() << "\n"
        << " subsection Mesh\n  set Source = tree\n end\n"
        << " subsection Inflow\n  set Face = inlet\n  set File = " KESSEL_SOURCE_DIR
           "/parameters/pipe_inflow.flow\n"
        << "  set Inflow positive into model = false\n end\n"
        << " subsection Nonlinear solver\n"
        << "  set Relative residual tolerance = 1e-4\n end\n"
        << "end\n";
      const auto         run = parse_run(prm.str());
      std::ofstream      sink;
      auto               simulation = run.make_simulation(MPI_COMM_WORLD, sink);
      const unsigned int n_steps    = 8;
      unsigned int       newton = 0, gmres = 0, most_newton = 0;
      double             imbalance = 0.;
      for (unsigned int step = 0; step < n_steps; ++step)
        {
          const auto r = simulation->solver->advance();
          AssertThrow(r.converged, dealii::ExcMessage(r.failure));
          newton += r.newton_iterations;
          gmres += r.linear_iterations;
          most_newton      = std::max(most_newton, r.newton_iterations);
          const auto flows = simulation->solver->cap_flows();
          double     sum = 0., largest = 0.;
          for (const double q : flows)
            {
              sum += q;
              largest = std::max(largest, std::abs(q));
            }
          imbalance = std::max(imbalance, std::abs(sum) / largest);
        }
      const double per_newton = double(gmres) / newton;
      root_out() << "Rp, Rd x " << factor << ": at most " << most_newton
                 << " Newton iterations per step (at most 3: "
                 << (most_newton <= 3 ? "yes" : "NO")
                 << "), GMRES per Newton step at most 15: "
                 << (per_newton <= 15. ? "yes" : "NO")
                 << ", cap flows conserve mass to 1e-4: "
                 << (imbalance <= 1e-4 ? "yes" : "NO") << '\n';
      // The counts themselves, for the notes (not compared).
      if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        std::ofstream("iterations.txt", std::ios::app)
          << "Rp, Rd x " << factor << ": Newton " << newton << '/' << n_steps
          << ", GMRES per Newton step " << per_newton << ", mass imbalance "
          << imbalance << '\n';
    }
}
