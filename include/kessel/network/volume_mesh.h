#ifndef KESSEL_NETWORK_VOLUME_MESH_H
#define KESSEL_NETWORK_VOLUME_MESH_H

#include <deal.II/base/point.h>

#include <kessel/network/surface.h>

#include <map>
#include <string>
#include <vector>

namespace kessel::network
{
  /**
   * A 3D vessel mesh independent of deal.II's Triangulation, so that every
   * reader, the mesher and the checks share one form: linear tetrahedra (4
   * vertices, VTK = deal.II order) or trilinear hexahedra (8 vertices in
   * deal.II's lexicographic order), and the boundary faces (3 or 4
   * vertices) with their face id (= deal.II boundary id) and name.
   */
  struct VolumeMesh
  {
    std::vector<dealii::Point<3>> points;
    unsigned int                  vertices_per_cell = 4;
    std::vector<unsigned int>     cells;
    unsigned int                  vertices_per_face = 3;
    std::vector<unsigned int>     boundary_faces;
    std::vector<unsigned int>     boundary_face_id;
    FaceTable                     faces;

    unsigned int
    n_cells() const
    {
      return cells.size() / vertices_per_cell;
    }

    unsigned int
    n_boundary_faces() const
    {
      return boundary_faces.size() / vertices_per_face;
    }

    /// The boundary faces as a triangulated surface (quads split in two).
    Surface
    boundary_surface() const;
  };

  /// Statistics of a mesh (CGS).
  struct MeshStatistics
  {
    unsigned int cells = 0, nodes = 0;
    double       volume = 0.;
    /// Mean-ratio quality of each cell (1 = regular tetrahedron or cube).
    double                               min_quality = 0., max_quality = 0.;
    double                               min_edge = 0., max_edge = 0.;
    std::map<unsigned int, FaceGeometry> faces;
  };

  /// Volume and quality of one cell of @p mesh (hexahedra: at the corners).
  double
  cell_volume(const VolumeMesh &mesh, unsigned int cell);

  MeshStatistics
  compute_statistics(const VolumeMesh &mesh);

  /**
   * Checks @p mesh: every cell has positive volume (a cell with zero or
   * negative volume is degenerate or inverted), every boundary face of the
   * cells is tagged with a named face id, and no tagged face is interior.
   * Throws with a message naming @p source and the first bad item.
   */
  void
  check_mesh(const VolumeMesh &mesh, const std::string &source);

  /**
   * Reads a volume mesh: a SimVascular mesh-complete directory (or its
   * `*.mesh.vtu`; faces from `mesh-surfaces/<name>.vtp`), a `.vtu` with
   * the surface `.vtp` (ModelFaceID, GlobalNodeID) given as @p surface_file,
   * or a gmsh `.msh` with physical groups (names from the physical names).
   * @p faces names/types faces by id (overriding the file's). The mesh is
   * checked before it is returned.
   */
  VolumeMesh
  read_volume_mesh(const std::string &filename,
                   const std::string &surface_file = "",
                   const FaceTable   &faces        = {});

  /**
   * Writes @p mesh in the mesh-complete layout that read_volume_mesh()
   * reads back: `DIR/mesh.vtu` (GlobalNodeID, GlobalElementID),
   * `DIR/mesh-surfaces/<name>.vtp` per face, `DIR/mesh_surface.vtp` (all
   * faces, ModelFaceID), `DIR/faces.txt` (the face table) and
   * `DIR/mesh_summary.json`.
   */
  void
  write_volume_mesh(const VolumeMesh &mesh, const std::string &directory);

  /// The summary JSON text of write_volume_mesh().
  std::string
  mesh_summary_json(const VolumeMesh &mesh);
} // namespace kessel::network

#endif
