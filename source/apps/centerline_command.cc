// kessel centerline: a VMTK-layout centreline computed from a faced
// surface or a volume mesh (network/centerline_extraction.h).

#include <deal.II/base/exceptions.h>
#include <deal.II/base/parameter_handler.h>

#include <kessel/apps/commands.h>
#include <kessel/apps/geometry.h>
#include <kessel/base/text_file.h>
#include <kessel/network/builtin_models.h>
#include <kessel/network/centerline_extraction.h>
#include <kessel/network/length_unit.h>
#include <kessel/network/mesher.h>
#include <kessel/network/surface.h>

#include <filesystem>
#include <iomanip>

namespace kessel::apps
{
  namespace
  {
    using base::ends_with;

    /// The volume mesh of kessel centerline's input (in cm).
    network::VolumeMesh
    centerline_mesh(const std::string         &input,
                    const std::string         &surface_file,
                    const network::FaceTable  &faces,
                    const network::LengthUnit &unit,
                    const double               edge_size,
                    std::ostream              &log)
    {
      if (network::is_builtin_model(input))
        {
          // The defaults of kessel mesh.
          dealii::ParameterHandler prm;
          network::BuiltinGeometry::declare_parameters(prm);
          network::MeshingOptions::declare_parameters(prm);
          network::BuiltinGeometry geometry;
          network::MeshingOptions  meshing;
          geometry.parse_parameters(prm);
          meshing.parse_parameters(prm);
          geometry.model = input;
          // A fifth of the inlet radius unless told.
          meshing.edge_size =
            edge_size > 0. ? edge_size : 0.2 * geometry.radius;
          return network::mesh_builtin(geometry, meshing);
        }
      if (ends_with(input, ".vtp") || ends_with(input, ".stl"))
        {
          // A faced surface: meshed by gmsh, keeping its triangles.
          auto surface = network::read_surface(input, faces);
          network::to_cm(surface, unit);
          const std::string warning =
            network::length_unit_warning(surface, unit, input);
          if (!warning.empty())
            log << warning << '\n';
          network::MeshingOptions meshing;
          meshing.edge_size = edge_size;
          return network::mesh_surface(surface, meshing);
        }
      auto mesh = network::read_volume_mesh(input, surface_file, faces);
      network::to_cm(mesh, unit);
      return mesh;
    }


    void
    log_centerline(const network::Centerline       &centerline,
                   const network::CenterlineReport &report,
                   const network::VolumeMesh       &mesh,
                   std::ostream                    &log);
  } // namespace


  int
  centerline_command(const std::vector<std::string> &arguments,
                     std::ostream                   &log)
  {
    const Arguments a = parse_arguments(arguments, "centerline");
    AssertThrow(a.positional.size() == 1,
                dealii::ExcMessage("kessel centerline: expected one input "
                                   "(see kessel centerline --help)."));
    AssertThrow(a.has("--output"),
                dealii::ExcMessage(
                  "kessel centerline: --output CL.vtp is required."));
    const std::string &input = a.positional[0];
    network::FaceTable faces;
    if (a.has("--face-names"))
      faces = network::read_face_table(a.get("--face-names"));
    const network::LengthUnit unit(a.get("--length-unit", "cm"));
    const auto                mesh = centerline_mesh(
      input, a.get("--surface"), faces, unit, a.number("--edge-size", 0.), log);

    network::CenterlineOptions options;
    options.inlet   = a.get("--inlet");
    options.spacing = a.number("--spacing", 0.);
    network::CenterlineReport report;
    auto centerline = network::compute_centerline(mesh, options, &report);
    log_centerline(centerline, report, mesh, log);

    // Written in the input's unit, like a centreline made beside it.
    const std::string output = a.get("--output");
    if (const auto dir = std::filesystem::path(output).parent_path();
        !dir.empty())
      std::filesystem::create_directories(dir);
    network::from_cm(centerline, unit);
    network::write_centerline(centerline, output);
    log << "Written: " << output;
    if (!unit.is_cm())
      log << " (in " << unit.name << ")";
    log << '\n';
    return 0;
  }


  namespace
  {
    void
    log_centerline(const network::Centerline       &centerline,
                   const network::CenterlineReport &report,
                   const network::VolumeMesh       &mesh,
                   std::ostream                    &log)
    {
      log << "Centreline of " << mesh.points.size() << " nodes, "
          << mesh.n_cells() << " tetrahedra: inlet " << report.inlet << ", "
          << report.outlets.size() << " outlets, " << centerline.branches.size()
          << " branches, " << report.points << " points ("
          << report.interpolated_points << " between clean sections), "
          << std::fixed << std::setprecision(2) << report.seconds_paths
          << " s paths + " << report.seconds_sections << " s sections\n";
      for (const auto &b : centerline.branches)
        {
          double area = 0.;
          for (const double A : b.area)
            area += A / b.area.size();
          log << "  branch " << std::setw(3) << b.id << "  parent "
              << std::setw(3) << b.parent << "  length " << std::setprecision(3)
              << b.length() << " cm  mean area " << area << " cm^2\n";
        }
      log << std::defaultfloat;
    }
  } // namespace
} // namespace kessel::apps
