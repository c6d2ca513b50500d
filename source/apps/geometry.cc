#include <deal.II/base/exceptions.h>
#include <deal.II/base/parameter_handler.h>

#include <kessel/apps/commands.h>
#include <kessel/apps/geometry.h>
#include <kessel/base/atomic_file.h>
#include <kessel/base/text_file.h>
#include <kessel/network/builtin_models.h>
#include <kessel/network/length_unit.h>
#include <kessel/network/mesh_complete.h>
#include <kessel/network/mesher.h>
#include <kessel/network/surface.h>
#include <kessel/network/vessel_network.h>
#include <kessel/oned/svoned_writer.h>

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <map>

namespace kessel::apps
{
  namespace
  {
    /// The arguments of `kessel @p command`: one input and --output.
    Arguments
    mesh_arguments(const std::vector<std::string> &args,
                   const std::string              &command)
    {
      const Arguments a = parse_arguments(args, command);
      AssertThrow(a.positional.size() == 1,
                  dealii::ExcMessage("kessel " + command +
                                     ": expected one input (see kessel " +
                                     command + " --help)."));
      AssertThrow(a.has("--output"),
                  dealii::ExcMessage("kessel " + command +
                                     ": --output DIR is required."));
      return a;
    }

    /// The parameter file's subsections for built-in models, meshing and
    /// reduced models.
    void
    read_parameters(const Arguments            &a,
                    network::BuiltinGeometry   &geometry,
                    network::MeshingOptions    &meshing,
                    network::NetworkParameters &reduced)
    {
      dealii::ParameterHandler prm;
      network::BuiltinGeometry::declare_parameters(prm);
      network::MeshingOptions::declare_parameters(prm);
      network::NetworkParameters::declare_parameters(prm);
      std::string directory = ".";
      if (const auto it = a.options.find("--parameters"); it != a.options.end())
        {
          prm.parse_input(it->second, "", true);
          directory = base::directory_of(it->second);
        }
      geometry.parse_parameters(prm);
      meshing.parse_parameters(prm);
      reduced.parse_parameters(prm, directory);
      if (network::is_builtin_model(a.positional[0]))
        geometry.model = a.positional[0];
    }

    /// --length-unit (default cm).
    network::LengthUnit
    length_unit(const Arguments &a)
    {
      const auto it = a.options.find("--length-unit");
      return network::LengthUnit(it == a.options.end() ? "cm" : it->second);
    }

    network::FaceTable
    face_table(const Arguments &a)
    {
      const auto it = a.options.find("--face-names");
      return it == a.options.end() ? network::FaceTable() :
                                     network::read_face_table(it->second);
    }
  } // namespace



  int
  mesh_command(const std::vector<std::string> &arguments, std::ostream &log)
  {
    const Arguments            a = mesh_arguments(arguments, "mesh");
    network::BuiltinGeometry   geometry;
    network::MeshingOptions    meshing;
    network::NetworkParameters reduced;
    read_parameters(a, geometry, meshing, reduced);
    meshing.edge_size = a.number("--edge-size", meshing.edge_size);
    meshing.cap_size_factor =
      a.number("--cap-size-factor", meshing.cap_size_factor);
    if (a.has("--remesh"))
      meshing.remesh_surface = true;
    const std::string output = a.options.at("--output");

    network::VolumeMesh mesh;
    const std::string  &input = a.positional[0];
    if (network::is_builtin_model(input))
      {
        mesh = network::mesh_builtin(geometry, meshing);
        std::filesystem::create_directories(output);
        network::write_centerline(geometry.centerline(),
                                  output + "/centerline.vtp");
      }
    else
      {
        // In cm before meshing: the edge size is in cm.
        auto       surface = network::read_surface(input, face_table(a));
        const auto unit    = length_unit(a);
        network::to_cm(surface, unit);
        const std::string warning =
          network::length_unit_warning(surface, unit, input);
        if (!warning.empty())
          log << warning << '\n';
        if (!unit.is_cm())
          log << "Length unit of " << input << ": " << unit.name
              << " (converted to cm)\n";
        mesh = network::mesh_surface(surface, meshing);
      }
    const std::string format = a.get("--format", "kessel");
    AssertThrow(format == "kessel" || format == "mesh-complete",
                dealii::ExcMessage("kessel mesh: --format is kessel or "
                                   "mesh-complete, not '" +
                                   format + "'."));
    if (format == "mesh-complete")
      network::write_mesh_complete(mesh, output);
    else
      network::write_volume_mesh(mesh, output);

    const auto s = network::compute_statistics(mesh);
    log << "kessel mesh " << input << ": " << s.cells << " tetrahedra, "
        << s.nodes << " nodes, volume " << s.volume
        << " cm^3, quality (mean ratio) " << s.min_quality << " to "
        << s.max_quality << ", edges " << s.min_edge << " to " << s.max_edge
        << " cm\n";
    for (const auto &[id, f] : s.faces)
      log << "  face " << std::setw(3) << id << "  " << std::left
          << std::setw(28) << mesh.faces.at(id).name << std::right
          << (mesh.faces.at(id).type == network::FaceType::cap ? "cap " :
                                                                 "wall")
          << "  area " << f.area << " cm^2\n";
    if (format == "mesh-complete")
      log << "Written: " << output << "/mesh-complete.mesh.vtu, " << output
          << "/mesh-surfaces/, " << output
          << "/walls_combined.vtp (SimVascular's "
          << "mesh-complete)\n";
    else
      log << "Written: " << output << "/mesh.vtu, " << output
          << "/mesh-surfaces/, " << output << "/mesh_summary.json\n";
    return 0;
  }



  int
  network_command(const std::vector<std::string> &arguments, std::ostream &log)
  {
    const Arguments            a = mesh_arguments(arguments, "network");
    network::BuiltinGeometry   geometry;
    network::MeshingOptions    meshing;
    network::NetworkParameters reduced;
    read_parameters(a, geometry, meshing, reduced);
    const std::string &input = a.positional[0];

    // The centreline, and the caps that name its ends.
    network::Centerline                                   centerline;
    std::vector<std::pair<std::string, dealii::Point<3>>> caps;
    if (network::is_builtin_model(input))
      {
        centerline = geometry.centerline();
        for (const auto &[name, centre, r] : geometry.caps())
          caps.emplace_back(name, centre);
      }
    else
      {
        centerline      = network::read_centerline(input);
        const auto unit = length_unit(a);
        network::to_cm(centerline, unit);
        const std::string warning =
          network::length_unit_warning(centerline, unit, input);
        if (!warning.empty())
          log << warning << '\n';
        AssertThrow(a.options.count("--caps") != 0,
                    dealii::ExcMessage(
                      "kessel network: --caps SURFACE.vtp or "
                      "mesh_summary.json is needed to name the outlets."));
        const std::string &file = a.options.at("--caps");
        if (file.size() > 5 && file.substr(file.size() - 5) == ".json")
          {
            const auto j =
              base::parse_json(base::read_text_file(file, "mesh summary"),
                               file);
            AssertThrow(j.contains("faces"),
                        dealii::ExcMessage(file + " has no \"faces\"."));
            for (const auto &[name, f] : j["faces"].items())
              if (f.value("type", "") == "cap")
                caps.emplace_back(name,
                                  dealii::Point<3>(f.at("centroid")[0],
                                                   f.at("centroid")[1],
                                                   f.at("centroid")[2]));
          }
        else
          {
            // The caps' surface shares the centreline's unit; a
            // mesh_summary.json (Kessel's) is in cm.
            auto surface = network::read_surface(file, face_table(a));
            network::to_cm(surface, length_unit(a));
            for (const auto &[id, g] : surface.face_geometry())
              if (surface.faces.at(id).type == network::FaceType::cap)
                caps.emplace_back(surface.faces.at(id).name, g.centroid);
          }
      }
    const network::VesselNetwork net =
      network::build_vessel_network(centerline, caps, reduced);

    const std::string output = a.options.at("--output");
    std::filesystem::create_directories(output);
    {
      const auto oned_model = net.oned_model(reduced, "model_");
      const bool lpn =
        std::any_of(oned_model.segments.begin(),
                    oned_model.segments.end(),
                    [](const auto &s) { return s.outlet_condition == "LPN"; });
      if (lpn)
        // svOneDSolver has no outlet networks; Kessel's own 1D model (the
        // pipeline's 1D start) and the 0D model below take them.
        log << "Warning: model.in (svOneDSolver) is not written: it cannot "
               "hold LPN outlets; model_0d.json holds them\n";
      else
        oned::write_svoned(oned_model, output + "/model.in");
    }
    {
      base::AtomicFile json(output + "/model_0d.json");
      json.stream() << net.zerod_model(reduced).dump(2) << '\n';
      json.commit();
    }
    base::AtomicFile csv(output + "/segments.csv");
    csv.stream() << "segment,branch,length_cm,area_in_cm2,area_out_cm2,"
                    "R_dyn_s_per_cm5,C_cm5_per_dyn,L_g_per_cm4,outlet\n";
    log << "kessel network " << input << ": inlet " << net.inlet << ", "
        << net.segments.size() << " segments, " << net.junctions.size()
        << " junctions, total length " << net.total_length() << " cm\n"
        << "  segment           length [cm]  area in/out [cm^2]     R [CGS]"
           "      C [CGS]   outlet\n";
    for (const auto &s : net.segments)
      {
        csv.stream() << s.name << ',' << s.branch << ',' << s.length << ','
                     << s.area_in << ',' << s.area_out << ',' << s.resistance
                     << ',' << s.capacitance << ',' << s.inductance << ','
                     << s.outlet << '\n';
        log << "  " << std::left << std::setw(16) << s.name << std::right
            << std::fixed << std::setprecision(3) << std::setw(12) << s.length
            << std::setw(10) << s.area_in << std::setw(10) << s.area_out
            << std::scientific << std::setprecision(3) << std::setw(12)
            << s.resistance << std::setw(12) << s.capacitance << "   "
            << s.outlet << '\n'
            << std::defaultfloat;
      }
    csv.commit();
    log << "Written: " << output << "/model.in (svOneDSolver), " << output
        << "/model_0d.json (svZeroDSolver), " << output << "/segments.csv\n";
    return 0;
  }
} // namespace kessel::apps
