// Steady Poiseuille flow through the built-in cylinder as hexahedra (R =
// 0.5 cm, L = 4 cm, Q = 1 cm^3/s, resistance outlet): the pressure drop
// between the cap mean pressures and between interior sections against
// 8 mu L Q / (pi R^4) under refinement. The errors combine the FE error,
// the polygonal cross section of the Q1 mapping (area 2.5 % small at 16
// edges per circle, which alone raises the drop by 5 %) and, for the caps,
// the end effects of the stabilisation; both must fall under refinement.

#include "threed_test.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::cout << std::fixed;
  const Case          cgs{"", 1., 1.06, 0.04, 1., 100., 1e-12};
  std::vector<double> hex_errors, interior_errors;
  for (const unsigned int refinements : {1u, 2u, 3u})
    {
      Case c = cgs;
      c.mesh = "set Source = hex-cylinder\n set Hex refinements = " +
               std::to_string(refinements);
      const auto e = pressure_drop_error(c);
      hex_errors.push_back(e.caps);
      interior_errors.push_back(e.interior);
      std::cout << "hexahedra, " << refinements
                << " refinements: pressure drop error between the caps "
                << std::setprecision(3) << 100. * e.caps
                << " %, between interior sections " << 100. * e.interior
                << " %, mass balance below 1e-9: "
                << (e.imbalance < 1e-9 ? "yes" : "NO") << '\n';
    }
  const auto falls = [](const std::vector<double> &e) {
    return std::abs(e[2]) < std::abs(e[1]) && std::abs(e[1]) < std::abs(e[0]);
  };
  for (unsigned int i = 1; i < hex_errors.size(); ++i)
    std::cout << "rate " << std::setprecision(2)
              << std::log2(std::abs(hex_errors[i - 1] / hex_errors[i]))
              << ", interior "
              << std::log2(
                   std::abs(interior_errors[i - 1] / interior_errors[i]))
              << '\n';
  std::cout << "errors fall under refinement: "
            << (falls(hex_errors) && falls(interior_errors) ? "yes" : "NO")
            << "; finest mesh within 2 %: "
            << (std::abs(hex_errors[2]) < 0.02 &&
                    std::abs(interior_errors[2]) < 0.02 ?
                  "yes" :
                  "NO")
            << '\n';
}
