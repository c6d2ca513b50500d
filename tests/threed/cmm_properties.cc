// Membrane walls whose E and h vary (Wall properties = file | per face),
// on the built-in cylinder (R = 0.5 cm, L = 4 cm, 16 sides), nu = 0. A
// wall.vtp of the same tube (64 sides, its own points) carries the point
// arrays Young_Mod = E0 (1 + z / L) and thickness = h0 (1 + z / (2 L)).
// After one step of steady flow the wall is charged statically from the
// pressure (NavierStokes::charge_wall); each node of the middle half then
// holds the hoop stress of the 16-gon with its own E h: d_r = p R^2
// cos(pi/16) / (E(z) h(z)) (nu = 0: no axial coupling), the law the
// uniform wall meets in cmm_inflation. The mean error of each half of the
// middle half tests the trend (a uniform E h of the middle would miss the
// ends by 28 %); single nodes scatter by the irregular triangles (4 % with
// nu = 0 against 2.6 % with nu = 0.3 in cmm_inflation). Per face, the
// cylinder's wall face takes values other than the uniform ones, and a
// prestress p0: the membrane then holds p - p0. The
// reduced models of the run take E h at the wall nearest to the
// centreline: on the axis that is E(z) h(z). Unknown faces, missing arrays
// and bad entries are refused with clear messages. Run on 1 and 2 ranks
// (same output).

#include <kessel/threed/wall_properties.h>

#include "../network/expect_error.h"
#include "threed_test.h"
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

namespace
{
  constexpr double R = 0.5, L = 4., E0 = 1e6, h0 = 0.05;

  double
  modulus(const double z)
  {
    return E0 * (1. + z / L);
  }

  double
  thickness(const double z)
  {
    return h0 * (1. + 0.5 * z / L);
  }

  // The tube as a structured surface (64 sides, 0.1 cm rings) with the
  // arrays; its points are not the mesh's.
  void
  write_wall_file(const std::string &name, const bool with_thickness)
  {
    const unsigned int     n = 64, m = 41;
    vtkNew<vtkPoints>      points;
    vtkNew<vtkDoubleArray> E, h;
    E->SetName("Young_Mod");
    h->SetName("thickness");
    for (unsigned int j = 0; j < m; ++j)
      for (unsigned int i = 0; i < n; ++i)
        {
          const double z = L * j / (m - 1), phi = 2. * M_PI * i / n;
          points->InsertNextPoint(R * std::cos(phi), R * std::sin(phi), z);
          E->InsertNextValue(modulus(z));
          h->InsertNextValue(thickness(z));
        }
    vtkNew<vtkCellArray> polys;
    for (unsigned int j = 0; j + 1 < m; ++j)
      for (unsigned int i = 0; i < n; ++i)
        {
          const vtkIdType a = j * n + i, b = j * n + (i + 1) % n;
          const vtkIdType t1[3] = {a, b, b + n}, t2[3] = {a, b + n, a + n};
          polys->InsertNextCell(3, t1);
          polys->InsertNextCell(3, t2);
        }
    vtkNew<vtkPolyData> surface;
    surface->SetPoints(points);
    surface->SetPolys(polys);
    surface->GetPointData()->AddArray(E);
    if (with_thickness)
      surface->GetPointData()->AddArray(h);
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(surface);
    writer->SetFileName(name.c_str());
    writer->Write();
  }

  std::string
  parameters(const std::string &properties)
  {
    std::ostringstream prm;
    prm << "set Model = navier-stokes\n"
        << "subsection Built-in model\n set Radius = " << R
        << "\n set Length = " << L << "\nend\n"
        << "subsection Meshing\n set Edge size = 0.25\n"
        << " set Elements per circle = 16\nend\n"
        << "subsection Navier-Stokes\n set Time step = 0.02\n"
        << " set rho_infinity = 0\n"
        << " set Outlet conditions = outlet: RESISTANCE 1000\n"
        << " subsection Mesh\n  set Source = cylinder\n end\n"
        << " subsection Inflow\n  set Steady flow = 1\n end\n"
        << " subsection Wall\n  set Wall model = cmm\n"
        << "  set Poisson ratio = 0\n"
        << properties << " end\n"
        << " subsection Linear solver\n  set Tolerance = 1e-9\n end\nend\n";
    return prm.str();
  }

  // The wall of the middle half against the membrane's law of the local
  // E h, after a step and the static charge.
  void
  check_law(const std::string                                      &what,
            const double                                            prestress,
            const std::string                                      &properties,
            const std::function<std::pair<double, double>(double)> &Eh)
  {
    const auto    run = parse_run(parameters(properties));
    std::ofstream sink;
    auto          simulation = run.make_simulation(MPI_COMM_WORLD, sink);
    auto         &solver     = *simulation->solver;
    AssertThrow(solver.advance().converged,
                dealii::ExcMessage("no convergence"));
    solver.charge_wall();
    const auto nodes = wall_nodes(simulation->mesh.serial, 0.25 * L, 0.75 * L);
    const auto d     = solver.wall_displacement(nodes);
    const auto p     = solver.evaluate(nodes);
    double     largest = 0., uniform = 0.;
    // A uniform wall of the middle's E h, at the ends of the middle half.
    const auto [Em, hm] = Eh(0.5 * L);
    for (const double z : {0.25 * L, 0.75 * L})
      {
        const auto [E, h] = Eh(z);
        uniform           = std::max(uniform, std::abs(E * h / (Em * hm) - 1.));
      }
    // The mean error in each half of the middle half (the law's trend) and
    // the largest at a node.
    double mean[2] = {0., 0.}, count[2] = {0., 0.};
    for (std::size_t i = 0; i < nodes.size(); ++i)
      {
        dealii::Tensor<1, 3> radial({nodes[i][0], nodes[i][1], 0.});
        radial /= radial.norm();
        const auto [E, h] = Eh(nodes[i][2]);
        const double law =
          (p[i][3] - prestress) * R * R * std::cos(M_PI / 16.) / (E * h);
        const double error = (d[i] * radial - law) / law;
        const int    half  = nodes[i][2] < 0.5 * L ? 0 : 1;
        mean[half] += error;
        count[half] += 1.;
        largest = std::max(largest, std::abs(error));
      }
    for (unsigned int k = 0; k < 2; ++k)
      mean[k] /= count[k];
    root_out()
      << std::fixed << std::setprecision(1) << what << ": " << nodes.size()
      << " wall nodes in the middle half, radial displacement "
         "against (p - p0) R^2 cos(pi/16) / (E h) of their own E h: mean "
         "error in its lower and upper half "
      << 100. * mean[0] << " and " << 100. * mean[1] << " %, within 1 %: "
      << (std::abs(mean[0]) < 0.01 && std::abs(mean[1]) < 0.01 ? "yes" : "NO")
      << "; largest " << 100. * largest
      << " %, within 5 %: " << (largest < 0.05 ? "yes" : "NO") << '\n';
    if (uniform > 0.)
      root_out() << "  (a uniform wall of the middle's E h would be off by "
                 << 100. * uniform << " % at the ends)\n";
  }

} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      write_wall_file("wall.vtp", true);
      write_wall_file("no-thickness.vtp", false);
    }
  MPI_Barrier(MPI_COMM_WORLD);

  const std::string file = "  set Wall properties = file\n"
                           "  set Properties file = wall.vtp\n";
  check_law("file", 0., file, [](const double z) {
    return std::pair{modulus(z), thickness(z)};
  });
  check_law("per face, prestressed to 100 dyn/cm^2",
            100.,
            "  set Wall properties = per face\n"
            "  set Face properties = wall: 2e6 0.04\n"
            "  set Prestress pressure = 100\n",
            [](double) {
              return std::pair{2e6, 0.04};
            });

  // The reduced models' E h (dyn/cm) on the axis, from the file (a 1D
  // start needs a periodic inflow table).
  {
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::ofstream("inflow.flow") << "0 1\n1 1\n";
    MPI_Barrier(MPI_COMM_WORLD);
    const auto run =
      parse_run(parameters(file + "  set Prestress pressure = 100\n"
                                  " end\n subsection Inflow\n"
                                  "  set File = inflow.flow\n"));
    std::ofstream sink;
    const auto mesh = kessel::threed::make_flow_mesh(run.mesh, MPI_COMM_SELF);
    const auto options = run.oned_start_options(mesh.serial);
    double     largest = 0.;
    for (const double z : {0.3, 1., 2., 3.1, 3.9})
      largest = std::max(largest,
                         std::abs(options.network.membrane_eh_at({0., 0., z}) /
                                    (modulus(z) * thickness(z)) -
                                  1.));
    root_out() << "1D model's E h on the axis against E(z) h(z), within "
                  "1e-6: "
               << (largest < 1e-6 ? "yes" : "NO")
               << "; its reference pressure the wall's prestress: "
               << (options.network.reference_pressure == 100. ? "yes" : "NO")
               << '\n';
  }

  expect_error(
    "unknown face",
    [] {
      const auto run =
        parse_run(parameters("  set Wall properties = per face\n"
                             "  set Face properties = wal: 2e6 0.04\n"));
      std::ofstream sink;
      run.make_simulation(MPI_COMM_WORLD, sink);
    },
    root_out());
  expect_error(
    "missing array",
    [] {
      const auto run =
        parse_run(parameters("  set Wall properties = file\n"
                             "  set Properties file = no-thickness.vtp\n"));
      std::ofstream sink;
      run.make_simulation(MPI_COMM_WORLD, sink);
    },
    root_out());
  expect_error(
    "bad entry",
    [] {
      parse_run(parameters("  set Wall properties = per face\n"
                           "  set Face properties = wall: 2e6\n"));
    },
    root_out());
}
