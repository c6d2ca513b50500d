#ifndef KESSEL_NETWORK_MESHER_H
#define KESSEL_NETWORK_MESHER_H

#include <deal.II/base/parameter_handler.h>

#include <kessel/network/surface.h>
#include <kessel/network/volume_mesh.h>

namespace kessel::network
{
  /// How gmsh meshes a vessel (lengths in cm).
  struct MeshingOptions
  {
    /// Target edge length in the volume; 0 lets the volume follow the size
    /// of the surface triangles. A given surface keeps its triangles (they
    /// are the model's faces, as SimVascular exported them).
    double edge_size = 0.;
    /// With an edge size: the edge length on and near the caps as a
    /// fraction of it (1: uniform).
    double cap_size_factor = 1.;
    /// Built-in models: edges per full turn on curved surfaces.
    unsigned int elements_per_circle = 48;
    /// gmsh optimisation passes of the tetrahedra.
    bool optimize = true;
    /// A given surface remeshed at the edge size instead of kept: its
    /// short edges collapsed, each face split by gmsh into patches it can
    /// parametrise (never across a face rim) and meshed again (MeshAdapt),
    /// so that the slivers a segmented surface's short edges cause are gone.
    bool remesh_surface = false;

    static void
    declare_parameters(dealii::ParameterHandler &prm);
    void
    parse_parameters(dealii::ParameterHandler &prm);
  };

  /**
   * Tetrahedral mesh of the volume enclosed by @p surface with gmsh: each
   * face becomes a discrete gmsh surface and a physical group (face id and
   * name kept), the volume one physical volume. The result is checked.
   */
  VolumeMesh
  mesh_surface(const Surface &surface, const MeshingOptions &options);

  /**
   * Meshes the current gmsh OCC model (already synchronised, one volume,
   * physical surfaces set) and returns it; used by the built-in models.
   * Cap faces (@p cap_surfaces, gmsh surface tags) get the cap size.
   */
  VolumeMesh
  mesh_current_gmsh_model(const MeshingOptions   &options,
                          const std::vector<int> &cap_surfaces,
                          const std::string      &source);
} // namespace kessel::network

#endif
