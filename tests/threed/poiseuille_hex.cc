// Steady Poiseuille flow through the built-in cylinder as hexahedra (R =
// 0.5 cm, L = 4 cm, Q = 1 cm^3/s, resistance outlet): the pressure drop
// between the cap mean pressures against 8 mu L Q / (pi R^4) under
// refinement. The error combines the FE error and the polygonal cross
// section of the Q1 mapping (area 2.5 % small at 16 edges per circle); it
// must fall under refinement.

#include "threed_test.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::cout << std::fixed;
  const Case          cgs{"", 1., 1.06, 0.04, 1., 100., 1e-12};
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
              << std::log2(std::abs(hex_errors[i - 1] / hex_errors[i])) << '\n';
  std::cout << "error falls under refinement: "
            << (std::abs(hex_errors[2]) < std::abs(hex_errors[1]) &&
                    std::abs(hex_errors[1]) < std::abs(hex_errors[0]) ?
                  "yes" :
                  "NO")
            << "; finest mesh within 2 %: "
            << (std::abs(hex_errors[2]) < 0.02 ? "yes" : "NO") << '\n';
}
