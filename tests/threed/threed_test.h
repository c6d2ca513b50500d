// Shared set-up of the 3D tests: a ThreeDRun from parameter text, MPI.
#ifndef KESSEL_TESTS_THREED_TEST_H
#define KESSEL_TESTS_THREED_TEST_H

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <kessel/apps/run.h>
#include <kessel/apps/threed_run.h>
#include <kessel/network/surface.h>
#include <kessel/threed/section_probe.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

/// The 3D run a parameter text describes (in the syntax of a .prm file).
inline kessel::apps::ThreeDRun
parse_run(const std::string &text)
{
  dealii::ParameterHandler prm;
  kessel::apps::declare_parameters(prm);
  prm.parse_input_from_string(text);
  kessel::apps::ThreeDRun run;
  run.parse_parameters(prm, ".");
  return run;
}

/// Runs parameters/@p file as shipped, after @p edit (in the top-level
/// section) if given, with its results in ./results; logs to @p log.
inline void
run_shipped(const std::string                                     &file,
            std::ostream                                          &log,
            const std::function<void(dealii::ParameterHandler &)> &edit = {})
{
  const std::string        directory = KESSEL_SOURCE_DIR "/parameters";
  dealii::ParameterHandler prm;
  kessel::apps::declare_parameters(prm);
  prm.parse_input(directory + "/" + file);
  if (edit)
    edit(prm);
  kessel::apps::ThreeDRun run;
  run.parse_parameters(prm, directory);
  run.output_directory = "results";
  AssertThrow(run.run(log) == 0, dealii::ExcMessage(file + " failed"));
}

/// Rank 0's std::cout, a sink elsewhere.
inline std::ostream &
root_out()
{
  static std::ofstream sink;
  return dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0 ?
           std::cout :
           sink;
}

/// The vertices of @p mesh on wall faces and on no cap, with z in
/// (@p z_min, @p z_max) (cm).
inline std::vector<dealii::Point<3>>
wall_nodes(const kessel::network::VolumeMesh &mesh,
           const double                       z_min,
           const double                       z_max)
{
  std::set<unsigned int> wall, caps;
  for (unsigned int f = 0; f < mesh.n_boundary_faces(); ++f)
    {
      const bool is_wall = mesh.faces.at(mesh.boundary_face_id[f]).type ==
                           kessel::network::FaceType::wall;
      for (unsigned int v = 0; v < mesh.vertices_per_face; ++v)
        (is_wall ? wall : caps)
          .insert(mesh.boundary_faces[f * mesh.vertices_per_face + v]);
    }
  std::vector<dealii::Point<3>> nodes;
  for (const unsigned int v : wall)
    if (!caps.count(v) && mesh.points[v][2] > z_min &&
        mesh.points[v][2] < z_max)
      nodes.push_back(mesh.points[v]);
  return nodes;
}

/// The mean radial (from the z axis) component of @p d at @p nodes.
inline double
mean_radial(const std::vector<dealii::Point<3>>     &nodes,
            const std::vector<dealii::Tensor<1, 3>> &d)
{
  double mean = 0.;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    {
      dealii::Tensor<1, 3> radial({nodes[i][0], nodes[i][1], 0.});
      mean += d[i] * radial / radial.norm() / nodes.size();
    }
  return mean;
}

/// A steady Poiseuille case in the built-in cylinder (R = 0.5, L = 4 in
/// length units of cm times length_unit).
struct Case
{
  std::string mesh;
  double      length_unit; // cm or m per cm
  double      density, viscosity, flow, resistance;
  /// Newton's absolute residual floor (momentum rows are forces).
  double absolute_tolerance;
};

/// Relative errors of the steady pressure drop between the cap mean
/// pressures and between the section means at z = L/4 and 3L/4 (times
/// two: free of the end effects at the caps), and the largest relative mass
/// imbalance over the steps.
struct DropErrors
{
  double caps, interior, imbalance;
};

inline DropErrors
pressure_drop_error(const Case &c)
{
  const double       R = 0.5 * c.length_unit, L = 4. * c.length_unit;
  std::ostringstream prm;
  prm << std::setprecision(16) << "set Model = navier-stokes\n"
      << "subsection Built-in model\n set Radius = " << R
      << "\n set Length = " << L << "\nend\n"
      << "subsection Meshing\n set Edge size = " << 0.25 * c.length_unit
      << "\n set Elements per circle = 16\nend\n"
      << "subsection Navier-Stokes\n"
      << " set Density = " << c.density << "\n set Viscosity = " << c.viscosity
      << "\n set Time step = 1\n set rho_infinity = 0\n"
      << " set Outlet conditions = outlet: RESISTANCE " << c.resistance
      << "\n subsection Mesh\n  " << c.mesh << "\n end\n"
      << " subsection Inflow\n  set Steady flow = " << c.flow << "\n end\n"
      << " subsection Nonlinear solver\n  set Tangent = every iteration\n"
         "  set Relative residual tolerance = "
         "1e-8\n  set Absolute residual tolerance = "
      << c.absolute_tolerance << "\n  set Increment tolerance = 1e-8\n end\n"
      << " subsection Linear solver\n  set Tolerance = 1e-8\n end\nend\n";
  const auto    run = parse_run(prm.str());
  std::ofstream sink;
  auto          simulation = run.make_simulation(MPI_COMM_WORLD, sink);
  auto         &solver     = *simulation->solver;
  double        drop = 0., imbalance = 0.;
  for (unsigned int step = 0; step < 20; ++step)
    {
      const auto report = solver.advance();
      AssertThrow(report.converged, dealii::ExcMessage("no convergence"));
      imbalance         = std::max(imbalance, report.relative_mass_balance);
      const auto   p    = solver.cap_pressures();
      const double next = p[0] - p[1]; // inlet, outlet
      if (std::abs(next - drop) < 1e-7 * std::abs(next))
        break;
      drop = next;
    }
  // Section means inside the coarsest polygon (r < 0.9 R).
  const dealii::Tensor<1, 3> axis({0., 0., 1.});
  const double               interior =
    2. * (kessel::threed::section_mean_pressure(
            solver, dealii::Point<3>(0., 0., 0.25 * L), axis, 0.9 * R) -
          kessel::threed::section_mean_pressure(
            solver, dealii::Point<3>(0., 0., 0.75 * L), axis, 0.9 * R));
  const double exact = 8. * c.viscosity * L * c.flow / (M_PI * std::pow(R, 4));
  return {(drop - exact) / exact, (interior - exact) / exact, imbalance};
}

#endif
