// The same pulsatile runs on 1 and 2 MPI ranks (the .mpirun=1 and
// .mpirun=2 outputs hold the same numbers): the built-in bifurcation as
// METIS-partitioned tetrahedra (parallel::fullydistributed) with two
// resistance outlets, and the hexahedral cylinder on p4est with an RCR
// outlet. Outlet flows and pressures are printed to 8 digits, so numdiff's
// relative 1e-8 compares them at the solver tolerance (1e-10 here); the
// mass balance must vanish on every rank count.

#include "threed_test.h"

void
run_case(const std::string &name,
         const std::string &mesh,
         const std::string &outlets)
{
  std::ostringstream prm;
  prm << "set Model = navier-stokes\n"
      << "subsection Built-in model\n set Model = " << name
      << "\n set Length = 3\n set Daughter length = 2\nend\n"
      << "subsection Meshing\n set Edge size = 0.3\n"
      << " set Elements per circle = 12\nend\n"
      << "subsection Navier-Stokes\n set Time step = 0.01\n"
      << " set Outlet conditions = " << outlets << "\n"
      << " subsection Mesh\n  " << mesh << "\n end\n"
      << " subsection Inflow\n  set File = parallel.flow\n end\n"
      << " subsection Nonlinear solver\n"
      << "  set Relative residual tolerance = 1e-10\n"
      << "  set Absolute residual tolerance = 1e-12\n"
      << "  set Increment tolerance = 1e-10\n end\n"
      << " subsection Linear solver\n  set Tolerance = 1e-11\n end\nend\n";
  const auto    run = parse_run(prm.str());
  std::ofstream sink;
  auto          simulation = run.make_simulation(MPI_COMM_WORLD, sink);
  auto         &solver     = *simulation->solver;
  auto         &out        = root_out();
  out << name << ":\n";
  for (unsigned int step = 0; step < 5; ++step)
    {
      const auto report = solver.advance();
      AssertThrow(report.converged, dealii::ExcMessage("no convergence"));
      const auto q = solver.cap_flows();
      const auto p = solver.cap_pressures();
      out << "t = " << std::fixed << std::setprecision(2) << solver.time()
          << std::scientific << std::setprecision(7);
      for (unsigned int k = 0; k < q.size(); ++k)
        out << "  " << solver.cap_names()[k] << ' ' << q[k] << ' ' << p[k];
      out << "  mass balance below 1e-9: "
          << (report.relative_mass_balance < 1e-9 ? "yes" : "NO") << '\n';
    }
}

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      std::ofstream flow("parallel.flow");
      flow << "0 2\n0.02 6\n0.04 3\n0.06 2\n";
    }
  MPI_Barrier(MPI_COMM_WORLD);
  run_case("bifurcation",
           "set Source = bifurcation",
           "outlet_left: RESISTANCE 800; outlet_right: RESISTANCE 1200 10");
  run_case("cylinder",
           "set Source = hex-cylinder\n  set Hex refinements = 1",
           "outlet: RCR 100 1e-4 1000 0");
}
