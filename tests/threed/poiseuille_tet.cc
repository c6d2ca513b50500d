// Steady Poiseuille flow through the built-in cylinder as coarse
// tetrahedra (16 edges per circle): the pressure drop within 2 % of
// 8 mu L Q / (pi R^4); and the hexahedral case once in SI units (m, kg,
// Pa), where the relative error must equal the CGS one: a misplaced density
// or viscosity would not scale.

#include "threed_test.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::cout << std::fixed;
  const Case cgs{"", 1., 1.06, 0.04, 1., 100., 1e-12};
  Case       tets = cgs;
  tets.mesh       = "set Source = cylinder";
  const auto e    = pressure_drop_error(tets);
  std::cout << "tetrahedra: pressure drop error between the caps "
            << std::setprecision(3) << 100. * e.caps
            << " %, within 2 %: " << (std::abs(e.caps) < 0.02 ? "yes" : "NO")
            << "; between interior sections " << 100. * e.interior
            << " %; mass balance below 1e-9: "
            << (e.imbalance < 1e-9 ? "yes" : "NO") << '\n';

  Case hex = cgs;
  hex.mesh = "set Source = hex-cylinder\n set Hex refinements = 1";
  const double cgs_error = pressure_drop_error(hex).caps;
  // SI: m, kg/m^3, Pa s, m^3/s, Pa s/m^3 (1 dyn s/cm^5 = 1e5 Pa s/m^3).
  const Case   si{"set Source = hex-cylinder\n set Hex refinements = 1",
                0.01,
                1060.,
                0.004,
                1e-6,
                100. * 1e5,
                1e-17};
  const double si_error = pressure_drop_error(si).caps;
  std::cout << "SI units, 1 refinement: relative error equal to CGS within "
               "1e-6: "
            << (std::abs(si_error - cgs_error) < 1e-6 ? "yes" : "NO") << '\n';
}
