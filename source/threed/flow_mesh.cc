#include <deal.II/base/mpi.h>
#include <deal.II/distributed/fully_distributed_tria.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria_description.h>

#include <kessel/base/atomic_file.h>
#include <kessel/base/checkpoint_file.h>
#include <kessel/base/mpi_session.h>
#include <kessel/network/surface.h>
#include <kessel/network/triangulation.h>
#include <kessel/threed/flow_mesh.h>

#include <filesystem>
#include <stdexcept>

namespace kessel::threed
{
  void
  MeshSource::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Mesh");
    prm.declare_entry("Source",
                      "cylinder",
                      dealii::Patterns::Anything(),
                      "cylinder, bifurcation or aorta (the built-in model of "
                      "`Built-in model`, tetrahedra as `Meshing` says), "
                      "hex-cylinder (hexahedral cylinder), or a mesh: a "
                      "SimVascular mesh-complete directory, a .vtu (with "
                      "`Surface file`) or a gmsh .msh, or a faced surface "
                      ".vtp (ModelFaceID; names from `Face names` or the "
                      ".mdl beside it) meshed with gmsh as `Meshing` says; "
                      "lengths in the Length unit.");
    prm.declare_entry("Length unit",
                      "cm",
                      dealii::Patterns::Selection("cm|mm|m"),
                      "Unit of the lengths in the Source file and in the "
                      "Initial condition's Centerline file (a project's "
                      "geometry files share one); they are converted to cm "
                      "when read. Built-in models, Edge size and all other "
                      "parameters stay in cm (CGS).");
    prm.declare_entry("Surface file",
                      "",
                      dealii::Patterns::Anything(),
                      "The faced surface .vtp (ModelFaceID, GlobalNodeID) of "
                      "a .vtu mesh.");
    prm.declare_entry("Face names",
                      "",
                      dealii::Patterns::Anything(),
                      "Face names by id, `id: name[:wall|cap], ...`, or a "
                      "face table file (.mdl or `id name [type]` lines); "
                      "overrides the mesh's own names.");
    prm.declare_entry("Face files",
                      "",
                      dealii::Patterns::Anything(),
                      "The faces of a .vtu Source one file each, `name: "
                      "file.vtp [wall|cap], ...` (GlobalNodeID; relative to "
                      "the parameter file; an svMultiPhysics case's "
                      "Add_face list), instead of mesh-surfaces/ beside it.");
    prm.declare_entry("Hex refinements",
                      "1",
                      dealii::Patterns::Integer(0, 8),
                      "Global refinements of the hexahedral cylinder (each "
                      "halves the cell size).");
    prm.leave_subsection();
  }



  void
  MeshSource::parse_parameters(dealii::ParameterHandler &prm,
                               const std::string        &directory)
  {
    prm.enter_subsection("Mesh");
    source = prm.get("Source");
    if (!network::is_builtin_model(source) && source != "hex-cylinder")
      source = base::resolve_path(source, directory);
    surface_file = prm.get("Surface file");
    if (!surface_file.empty())
      surface_file = base::resolve_path(surface_file, directory);
    face_names = prm.get("Face names");
    if (!face_names.empty())
      face_names = base::resolve_path(face_names, directory);
    face_files = network::parse_face_files(prm.get("Face files"), directory);
    hex_refinements = prm.get_integer("Hex refinements");
    length_unit     = network::LengthUnit(prm.get("Length unit"));
    prm.leave_subsection();
  }



  namespace
  {
    network::FaceTable
    face_table(const std::string &text)
    {
      if (text.empty())
        return {};
      if (text.find(':') != std::string::npos)
        return network::parse_face_table(text);
      return network::read_face_table(text);
    }

    /// A VolumeMesh in plain arrays, to broadcast or keep in a file.
    struct PackedMesh
    {
      std::vector<double>       points;
      std::vector<unsigned int> ints, cells, boundary_faces, boundary_face_id,
        ids, types;
      std::vector<std::string> names;

      template <class Archive>
      void
      serialize(Archive &archive, const unsigned int)
      {
        archive &points &ints &cells &boundary_faces &boundary_face_id &ids
          &types &names;
      }
    };

    PackedMesh
    pack(const network::VolumeMesh &mesh)
    {
      PackedMesh packed;
      for (const auto &p : mesh.points)
        for (unsigned int d = 0; d < 3; ++d)
          packed.points.push_back(p[d]);
      packed.ints           = {mesh.vertices_per_cell, mesh.vertices_per_face};
      packed.cells          = mesh.cells;
      packed.boundary_faces = mesh.boundary_faces;
      packed.boundary_face_id = mesh.boundary_face_id;
      for (const auto &[id, info] : mesh.faces)
        {
          packed.ids.push_back(id);
          packed.names.push_back(info.name);
          packed.types.push_back(info.type == network::FaceType::cap);
        }
      return packed;
    }

    network::VolumeMesh
    unpack(PackedMesh &&packed)
    {
      AssertThrow(packed.ints.size() == 2 && packed.points.size() % 3 == 0 &&
                    packed.ids.size() == packed.names.size() &&
                    packed.ids.size() == packed.types.size(),
                  dealii::ExcMessage("A damaged mesh record."));
      network::VolumeMesh mesh;
      mesh.points.resize(packed.points.size() / 3);
      for (unsigned int i = 0; i < mesh.points.size(); ++i)
        mesh.points[i] = dealii::Point<3>(packed.points[3 * i],
                                          packed.points[3 * i + 1],
                                          packed.points[3 * i + 2]);
      mesh.vertices_per_cell = packed.ints[0];
      mesh.vertices_per_face = packed.ints[1];
      mesh.cells             = std::move(packed.cells);
      mesh.boundary_faces    = std::move(packed.boundary_faces);
      mesh.boundary_face_id  = std::move(packed.boundary_face_id);
      for (unsigned int i = 0; i < packed.ids.size(); ++i)
        mesh.faces[packed.ids[i]] = {packed.names[i],
                                     packed.types[i] ? network::FaceType::cap :
                                                       network::FaceType::wall};
      return mesh;
    }

    /// Sends rank 0's mesh to every rank.
    void
    broadcast(network::VolumeMesh &mesh, const MPI_Comm comm)
    {
      if (dealii::Utilities::MPI::n_mpi_processes(comm) == 1)
        return;
      mesh = unpack(dealii::Utilities::MPI::broadcast(comm, pack(mesh), 0));
    }

    /// A mesh as the cache file keeps it: what it was made from, the mesh
    /// and the warnings meshing gave.
    struct MeshRecord
    {
      std::string              key;
      PackedMesh               mesh;
      std::vector<std::string> warnings;

      template <class Archive>
      void
      serialize(Archive &archive, const unsigned int)
      {
        archive &key &mesh &warnings;
      }
    };

    /// The fingerprint of what a meshed source's mesh depends on.
    std::string
    cache_key(const MeshSource &source)
    {
      std::string text = source.cache_parameters + "\nsource " +
                         base::file_fingerprint(source.source) +
                         "\nface names " +
                         base::file_fingerprint(source.face_names);
      return base::fingerprint(text);
    }

    /// Rank 0: the kept mesh of @p source if it was made from the same
    /// parameters and files; false (and why in @p mesh's note) if not.
    bool
    read_cached(const MeshSource &source, FlowMesh &mesh)
    {
      std::string data;
      if (!std::filesystem::exists(source.cache_file))
        {
          mesh.cache_note = "Mesh: made, and kept in " + source.cache_file;
          return false;
        }
      MeshRecord record;
      try
        {
          AssertThrow(base::read_record_file(source.cache_file, data),
                      dealii::ExcMessage("incomplete"));
          base::deserialise(data, record);
        }
      catch (...)
        {
          mesh.cache_note = "Mesh: " + source.cache_file +
                            " is damaged: meshed again, and kept there";
          return false;
        }
      if (record.key != cache_key(source))
        {
          mesh.cache_note = "Mesh: " + source.cache_file +
                            " was made from other meshing parameters or "
                            "geometry files: meshed again, and kept there";
          return false;
        }
      mesh.serial     = unpack(std::move(record.mesh));
      mesh.warnings   = record.warnings;
      mesh.cache_note = "Mesh: read from " + source.cache_file +
                        " (made from the same parameters and files)";
      return true;
    }

    /// Rank 0: keeps @p mesh in the cache file.
    void
    write_cached(const MeshSource &source, const FlowMesh &mesh)
    {
      MeshRecord record;
      record.key      = cache_key(source);
      record.mesh     = pack(mesh.serial);
      record.warnings = mesh.warnings;
      std::filesystem::create_directories(
        std::filesystem::path(source.cache_file).parent_path());
      base::write_record_file(source.cache_file, base::serialise(record));
    }
  } // namespace



  FlowMesh
  make_flow_mesh(const MeshSource &source, const MPI_Comm comm)
  {
    FlowMesh                 mesh;
    const network::FaceTable names = face_table(source.face_names);
    if (source.source == "hex-cylinder")
      {
        mesh.simplex   = false;
        auto geometry  = source.geometry;
        geometry.model = "cylinder";
        auto tria =
          std::make_unique<dealii::parallel::distributed::Triangulation<3>>(
            comm);
        network::make_hex_cylinder(geometry, source.hex_refinements, *tria);
        dealii::Triangulation<3> serial;
        network::make_hex_cylinder(geometry, source.hex_refinements, serial);
        network::FaceTable faces = geometry.faces();
        for (const auto &[id, info] : names)
          faces[id] = info;
        mesh.serial = network::volume_mesh_from_triangulation(serial, faces);
        mesh.triangulation = std::move(tria);
        return mesh;
      }

    // Tetrahedra: rank 0 reads or meshes (every rank fails with its message
    // instead of waiting for a mesh), every rank partitions the same serial
    // triangulation, each keeps its part.
    base::on_root(comm, [&]() {
      // Meshing (not reading) is what a cache file saves.
      const bool meshed =
        network::is_builtin_model(source.source) ||
        (source.source.size() > 4 &&
         source.source.substr(source.source.size() - 4) == ".vtp");
      const bool cache = meshed && !source.cache_file.empty();
      if (cache && read_cached(source, mesh))
        {
          // The kept mesh of the same parameters and files.
        }
      else if (network::is_builtin_model(source.source))
        {
          auto geometry  = source.geometry;
          geometry.model = source.source;
          mesh.serial    = network::mesh_builtin(geometry, source.meshing);
          for (const auto &[id, info] : names)
            mesh.serial.faces[id] = info;
        }
      else if (source.source.size() > 4 &&
               source.source.substr(source.source.size() - 4) == ".vtp")
        {
          // A faced surface (ModelFaceID, .mdl names): in cm, then meshed
          // (the Edge size is in cm).
          auto surface = network::read_surface(source.source, names);
          network::to_cm(surface, source.length_unit);
          mesh.warnings.push_back(network::length_unit_warning(
            surface, source.length_unit, source.source));
          mesh.serial = network::mesh_surface(surface, source.meshing);
        }
      else
        {
          mesh.serial =
            source.face_files.empty() ?
              network::read_volume_mesh(source.source,
                                        source.surface_file,
                                        names) :
              network::read_volume_mesh_with_faces(source.source,
                                                   source.face_files);
          network::to_cm(mesh.serial, source.length_unit);
          mesh.warnings.push_back(network::length_unit_warning(
            mesh.serial.boundary_surface(), source.length_unit, source.source));
        }
      if (!mesh.warnings.empty() && mesh.warnings.back().empty())
        mesh.warnings.pop_back();
      if (cache && mesh.cache_note.rfind("Mesh: read", 0) != 0)
        try
          {
            write_cached(source, mesh);
          }
        catch (const std::exception &)
          {
            // A full disk: the run goes on without the kept mesh.
            mesh.cache_note =
              "Mesh: made; it could not be kept in " + source.cache_file;
          }
      AssertThrow(mesh.serial.vertices_per_cell == 4 ||
                    mesh.serial.vertices_per_cell == 8,
                  dealii::ExcMessage("Unsupported cell type."));
    });
    broadcast(mesh.serial, comm);
    mesh.simplex = mesh.serial.vertices_per_cell == 4;

    dealii::Triangulation<3> serial;
    network::create_triangulation(mesh.serial, serial);
    dealii::GridTools::partition_triangulation(
      dealii::Utilities::MPI::n_mpi_processes(comm), serial);
    const auto description = dealii::TriangulationDescription::Utilities::
      create_description_from_triangulation(serial, comm);
    auto tria =
      std::make_unique<dealii::parallel::fullydistributed::Triangulation<3>>(
        comm);
    tria->create_triangulation(description);
    mesh.triangulation = std::move(tria);
    return mesh;
  }
} // namespace kessel::threed
