// Steady Poiseuille flow through the built-in cylinder (R = 0.5 cm, L = 4
// cm, Q = 1 cm^3/s, resistance outlet): the pressure drop between the cap
// mean pressures against 8 mu L Q / (pi R^4), on hexahedra under refinement
// (the error must fall), on a coarse tetrahedral mesh, and once in SI units
// (m, kg, Pa) where the relative error must equal the CGS one: a misplaced
// density or viscosity would not scale.

#include "threed_test.h"

#include <cmath>
#include <iomanip>

struct Case
{
  std::string mesh;
  double      length_unit; // cm or m per cm
  double      density, viscosity, flow, resistance;
  /// Newton's absolute residual floor (momentum rows are forces).
  double absolute_tolerance;
};

/// Relative error of the steady pressure drop and the largest relative
/// mass imbalance over the steps.
std::pair<double, double>
pressure_drop_error(const Case &c)
{
  const double R = 0.5 * c.length_unit, L = 4. * c.length_unit;
  std::ostringstream prm;
  prm << std::setprecision(16) << "set Model = navier-stokes\n"
      << "subsection Built-in model\n set Radius = " << R
      << "\n set Length = " << L << "\nend\n"
      << "subsection Meshing\n set Edge size = " << 0.25 * c.length_unit
      << "\n set Elements per circle = 16\nend\n"
      << "subsection Navier-Stokes\n"
      << " set Density = " << c.density << "\n set Viscosity = "
      << c.viscosity << "\n set Time step = 1\n set rho_infinity = 0\n"
      << " set Outlet conditions = outlet: RESISTANCE " << c.resistance
      << "\n subsection Mesh\n  " << c.mesh << "\n end\n"
      << " subsection Inflow\n  set Steady flow = " << c.flow << "\n end\n"
      << " subsection Nonlinear solver\n  set Relative residual tolerance = "
         "1e-10\n  set Absolute residual tolerance = "
      << c.absolute_tolerance << "\n  set Increment tolerance = 1e-10\n end\n"
      << " subsection Linear solver\n  set Tolerance = 1e-10\n end\nend\n";
  const auto run        = parse_run(prm.str());
  std::ofstream sink;
  auto          simulation = run.make_simulation(MPI_COMM_WORLD, sink);
  auto         &solver     = *simulation->solver;
  double        drop = 0., imbalance = 0.;
  for (unsigned int step = 0; step < 20; ++step)
    {
      const auto report = solver.advance();
      AssertThrow(report.converged, dealii::ExcMessage("no convergence"));
      imbalance = std::max(imbalance, report.relative_mass_balance);
      const auto   p    = solver.cap_pressures();
      const double next = p[0] - p[1]; // inlet, outlet
      if (std::abs(next - drop) < 1e-9 * std::abs(next))
        break;
      drop = next;
    }
  const double exact =
    8. * c.viscosity * L * c.flow / (M_PI * std::pow(R, 4));
  return {(drop - exact) / exact, imbalance};
}

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::cout << std::fixed;
  const Case cgs{"", 1., 1.06, 0.04, 1., 100., 1e-12};
  std::vector<double> hex_errors;
  for (const unsigned int refinements : {1u, 2u, 3u})
    {
      Case c = cgs;
      c.mesh = "set Source = hex-cylinder\n set Hex refinements = " +
               std::to_string(refinements);
      const auto [error, imbalance] = pressure_drop_error(c);
      hex_errors.push_back(error);
      std::cout << "hexahedra, " << refinements
                << " refinements: pressure drop error " << std::setprecision(3)
                << 100. * error << " %, mass balance below 1e-9: "
                << (imbalance < 1e-9 ? "yes" : "NO") << '\n';
    }
  for (unsigned int i = 1; i < hex_errors.size(); ++i)
    std::cout << "rate " << std::setprecision(2)
              << std::log2(std::abs(hex_errors[i - 1] / hex_errors[i]))
              << '\n';
  std::cout << "coarsest hexahedral mesh within 2 %: "
            << (std::abs(hex_errors[0]) < 0.02 ? "yes" : "NO") << '\n';

  Case tets = cgs;
  tets.mesh = "set Source = cylinder";
  const auto [tet_error, tet_imbalance] = pressure_drop_error(tets);
  std::cout << "tetrahedra: pressure drop error " << std::setprecision(3)
            << 100. * tet_error << " %, within 2 %: "
            << (std::abs(tet_error) < 0.02 ? "yes" : "NO")
            << ", mass balance below 1e-9: "
            << (tet_imbalance < 1e-9 ? "yes" : "NO") << '\n';

  // SI: m, kg/m^3, Pa s, m^3/s, Pa s/m^3 (1 dyn s/cm^5 = 1e5 Pa s/m^3).
  const Case si{"set Source = hex-cylinder\n set Hex refinements = 1",
                0.01, 1060., 0.004, 1e-6, 100. * 1e5, 1e-17};
  const double si_error = pressure_drop_error(si).first;
  std::cout << "SI units, 1 refinement: relative error equal to CGS within "
               "1e-6: "
            << (std::abs(si_error - hex_errors[0]) < 1e-6 ? "yes" : "NO")
            << '\n';
}
