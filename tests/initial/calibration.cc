// The 1d start's pressure calibration (Pressure calibration = steady) on the
// built-in Y-bifurcation with a steady inflow, against the 3D steady
// solution: at a constant inflow the 1D model's periodic state is steady, so
// its capacitors hold Pd + Rd Q_1D, and the calibrated charge
// Pd + Rd Q_1D + Rd (Q_3D - Q_1D) must be the steady 3D start's
// Pd + Rd Q_3D (Type = steady, a separate run; the two share the steady
// solve, so what this checks is the 1D side: the mean flows of the 1D
// model's periodic cycle, their signs, their matching to the caps, and
// the shift), to the steady solve's tolerance. The outlet resistances are low, so that the
// 3D junction's losses shift the flow split measurably against the 1D
// model's. Also printed: that shift, and that it sums to zero (both models
// carry the whole inflow).
#include <deal.II/base/mpi.h>

#include <kessel/apps/run.h>
#include <kessel/apps/threed_run.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

namespace
{
  std::map<std::string, double>
  capacitors(const std::string &initial)
  {
    const std::string        text = R"(
subsection Built-in model
  set Model           = bifurcation
  set Radius          = 0.5
  set Length          = 4
  set Daughter radius = 0.35
  set Daughter length = 3
  set Daughter angle  = 40
end
subsection Meshing
  set Edge size           = 0.2
  set Elements per circle = 12
end
set Model = navier-stokes
set Output directory = results
subsection Reduced models
  set Time step    = 0.005
  set Element size = 0.1
end
subsection Navier-Stokes
  set Time step         = 0.02
  set Outlet conditions = outlet_left: RCR 100 1e-4 300 1000; outlet_right: RCR 150 1e-4 400 1000
  subsection Mesh
    set Source = bifurcation
  end
  subsection Inflow
    set Face = inlet
    set File = )" KESSEL_SOURCE_DIR R"(/tests/initial/steady_inflow.flow
  end
  subsection Initial condition
)" + initial + R"(
    set 1D periodicity tolerance = 1e-6
    set Projection = none
  end
end
)";
    dealii::ParameterHandler prm;
    kessel::apps::declare_parameters(prm);
    prm.parse_input_from_string(text);
    kessel::apps::ThreeDRun run;
    run.parse_parameters(prm, ".");
    std::ostringstream log;
    auto               simulation = run.make_simulation(MPI_COMM_WORLD, log);
    return run.apply_initial_condition(*simulation, log);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool                               root =
    dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  std::ofstream sink;
  std::ostream &out = root ? std::cout : sink;

  const auto oned = capacitors("    set Type = 1d");
  const auto calibrated =
    capacitors("    set Type = 1d\n    set Pressure calibration = steady");
  const auto steady = capacitors("    set Type = steady");

  const std::map<std::string, double> rd    = {{"outlet_left", 300.},
                                               {"outlet_right", 400.}};
  double                              worst = 0., sum = 0.;
  for (const auto &[name, p] : steady)
    {
      const double shift = (steady.at(name) - oned.at(name)) / rd.at(name);
      sum += shift;
      out << std::fixed << std::setprecision(1) << name << ": P_c 1D "
          << oned.at(name) << ", 3D steady " << p
          << " dyn/cm^2; 3D minus 1D flow " << std::setprecision(3) << shift
          << " cm^3/s\n";
      worst = std::max(worst, std::abs(calibrated.at(name) - p) / (p - 1000.));
    }
  out << "the shifts sum to zero (within 1e-3 cm^3/s): "
      << (std::abs(sum) <= 1e-3 ? "yes" : "NO") << '\n'
      << "calibrated P_c - Pd equals the 3D steady one within 1e-5: "
      << (worst <= 1e-5 ? "yes" : "NO") << '\n';
}
