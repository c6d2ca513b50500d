// Mesh convergence of steady Poiseuille flow in the built-in cylinder
// (R = 0.5 cm, L = 4 cm, Q = 1 cm^3/s, mu = 0.04 P, resistance outlet,
// dt = 1 s, tight tolerances). For each mesh it prints the relative error
// against 8 mu L Q / (pi R^4) of
//  - the pressure drop between the cap mean pressures (what outlet models
//    see), and
//  - the pressure drop between the section means at z = L/4 and 3L/4
//    (times two), free of the end effects at the caps;
// and the area of the polygonal section relative to the circle, whose
// deficit alone raises the drop by about (A/A_circle)^-2.
//
//   cmake --build build --target poiseuille-convergence
//   build/poiseuille-convergence [symmetric|laplacian] [--fine]

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <kessel/apps/run.h>
#include <kessel/apps/threed_run.h>
#include <kessel/threed/section_probe.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace
{
  constexpr double R = 0.5, L = 4., mu = 0.04, Q = 1.;

  void
  run_case(const std::string &label,
           const std::string &mesh,
           const unsigned int per_circle,
           const std::string &viscous)
  {
    std::ostringstream prm;
    prm << std::setprecision(16) << "set Model = navier-stokes\n"
        << "subsection Built-in model\n set Radius = " << R
        << "\n set Length = " << L << "\nend\n"
        << "subsection Meshing\n set Edge size = " << 2. * M_PI * R / per_circle
        << "\n set Elements per circle = " << per_circle << "\nend\n"
        << "subsection Navier-Stokes\n set Density = 1.06\n"
        << " set Viscosity = " << mu << "\n set Time step = 1\n"
        << " set rho_infinity = 0\n set Viscous term = " << viscous << "\n"
        << " set Outlet conditions = outlet: RESISTANCE 100\n"
        << " subsection Mesh\n  " << mesh << "\n end\n"
        << " subsection Inflow\n  set Steady flow = " << Q << "\n end\n"
        << " subsection Nonlinear solver\n  set Tangent = every iteration\n"
        << "  set Relative residual tolerance = 1e-9\n"
        << "  set Absolute residual tolerance = 1e-12\n"
        << "  set Increment tolerance = 1e-9\n end\n"
        << " subsection Linear solver\n  set Tolerance = 1e-9\n"
        << "  set Maximum iterations = 2000\n end\nend\n";
    dealii::ParameterHandler handler;
    kessel::apps::declare_parameters(handler);
    handler.parse_input_from_string(prm.str());
    kessel::apps::ThreeDRun run;
    run.parse_parameters(handler, ".");
    std::ofstream sink;
    auto          simulation = run.make_simulation(MPI_COMM_WORLD, sink);
    auto         &solver     = *simulation->solver;
    double        drop       = 0.;
    for (unsigned int step = 0; step < 30; ++step)
      {
        const auto report = solver.advance();
        if (!report.converged)
          throw std::runtime_error(label + ": " + report.failure);
        const auto   p    = solver.cap_pressures();
        const double next = p[0] - p[1];
        if (std::abs(next - drop) < 1e-8 * std::abs(next))
          break;
        drop = next;
      }
    // Section means inside the coarsest polygon (r < 0.9 R).
    const dealii::Tensor<1, 3> axis({0., 0., 1.});
    const double               interior =
      2. *
      (kessel::threed::section_mean_pressure(
         solver, dealii::Point<3>(0., 0., 0.25 * L), axis, 0.9 * R, 20, 36) -
       kessel::threed::section_mean_pressure(
         solver, dealii::Point<3>(0., 0., 0.75 * L), axis, 0.9 * R, 20, 36));
    const double exact = 8. * mu * L * Q / (M_PI * std::pow(R, 4));
    const double area_ratio =
      per_circle / (2. * M_PI) * std::sin(2. * M_PI / per_circle);
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::cout << std::left << std::setw(12) << label << std::right
                << std::setw(9)
                << simulation->mesh.triangulation->n_global_active_cells()
                << std::setw(9) << solver.n_dofs() / 4 << std::fixed
                << std::setprecision(3) << std::setw(10)
                << 100. * (drop / exact - 1.) << " %" << std::setw(10)
                << 100. * (interior / exact - 1.) << " %"
                << std::setprecision(4) << std::setw(10) << area_ratio
                << std::endl;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const std::string                        viscous =
    argc > 1 && argv[1][0] != '-' ? argv[1] : "symmetric";
  bool fine = false;
  for (int i = 1; i < argc; ++i)
    fine = fine || std::string(argv[i]) == "--fine";
  std::cout << "viscous term: " << viscous << "\n"
            << "mesh            cells    nodes  cap-to-cap   interior  "
               "area/circle\n";
  for (unsigned int r = 1; r <= (fine ? 4u : 3u); ++r)
    run_case("hex ref " + std::to_string(r),
             "set Source = hex-cylinder\n  set Hex refinements = " +
               std::to_string(r),
             4u << r,
             viscous);
  for (unsigned int n = 8; n <= (fine ? 64u : 32u); n *= 2)
    run_case("tet " + std::to_string(n), "set Source = cylinder", n, viscous);
}
