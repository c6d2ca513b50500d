#ifndef KESSEL_THREED_FLOW_MESH_H
#define KESSEL_THREED_FLOW_MESH_H

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/tria_base.h>

#include <kessel/network/builtin_models.h>
#include <kessel/network/length_unit.h>
#include <kessel/network/mesh_complete.h>
#include <kessel/network/mesher.h>
#include <kessel/network/volume_mesh.h>

#include <memory>
#include <string>
#include <vector>

namespace kessel::threed
{
  /**
   * Where the 3D mesh comes from (prm `subsection Mesh` of `Navier-Stokes`):
   * a built-in model meshed with tetrahedra (`cylinder`, `bifurcation`,
   * `aorta`, from `Built-in model` and `Meshing`), the hexahedral cylinder
   * (`hex-cylinder`), or a mesh file the network readers know (SimVascular
   * mesh-complete directory, .vtu + surface, gmsh .msh).
   */
  struct MeshSource
  {
    std::string source = "cylinder";
    std::string surface_file;
    std::string face_names;
    /// The faces of a .vtu Source file by file (svMultiPhysics' Add_face).
    std::vector<network::FaceFile> face_files;
    unsigned int                   hex_refinements = 1;
    /// The unit of the mesh or surface file (and of the project's
    /// centreline); built-in models are given in cm.
    network::LengthUnit      length_unit;
    network::BuiltinGeometry geometry;
    network::MeshingOptions  meshing;
    /// Where a mesh this source is meshed into (a built-in model or a faced
    /// surface) is kept, with the fingerprint of @p cache_parameters and of
    /// the geometry files; a kept mesh made from the same is read instead
    /// of meshing again (the pipeline's starts and resumes share one
    /// mesh). Empty: not kept.
    std::string cache_file;
    /// The text of the parameters the mesh is made from (the pipeline's
    /// `Built-in model`, `Meshing` and `Navier-Stokes/Mesh` sections).
    std::string cache_parameters;

    static void
    declare_parameters(dealii::ParameterHandler &prm);
    /// Reads `Mesh` in the current subsection and the top-level `Built-in
    /// model` and `Meshing` from @p top; files relative to @p directory.
    void
    parse_parameters(dealii::ParameterHandler &prm,
                     const std::string        &directory);
  };

  /**
   * The distributed mesh of a 3D run: tetrahedra in a
   * parallel::fullydistributed::Triangulation partitioned by METIS, or
   * hexahedra in a p4est parallel::distributed::Triangulation; plus the
   * whole mesh as a VolumeMesh on every rank (the face table, inlet
   * profiles and statistics need the complete caps).
   */
  struct FlowMesh
  {
    std::unique_ptr<dealii::parallel::TriangulationBase<3>> triangulation;
    network::VolumeMesh                                     serial;
    bool                                                    simplex = true;
    /// Warnings about the input (an implausible length unit), rank 0 only.
    std::vector<std::string> warnings;
    /// How the mesh was found in the cache file, or why it was not (rank
    /// 0 only; empty without a cache file).
    std::string cache_note;
  };

  /// Builds the mesh on @p comm (rank 0 reads or meshes, then broadcasts).
  FlowMesh
  make_flow_mesh(const MeshSource &source, const MPI_Comm comm);
} // namespace kessel::threed

#endif
