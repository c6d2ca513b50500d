#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/reference_cell.h>
#include <deal.II/grid/tria.h>

#include <kessel/network/triangulation.h>

#include <map>

namespace kessel::network
{
  void
  create_triangulation(const VolumeMesh &mesh, dealii::Triangulation<3> &tria)
  {
    std::vector<dealii::CellData<3>> cells(mesh.n_cells());
    for (unsigned int c = 0; c < mesh.n_cells(); ++c)
      {
        cells[c].vertices.assign(mesh.cells.begin() +
                                   mesh.vertices_per_cell * c,
                                 mesh.cells.begin() +
                                   mesh.vertices_per_cell * (c + 1));
        cells[c].material_id = 0;
      }
    dealii::SubCellData faces;
    for (unsigned int f = 0; f < mesh.n_boundary_faces(); ++f)
      {
        dealii::CellData<2> face(mesh.vertices_per_face);
        face.vertices.assign(mesh.boundary_faces.begin() +
                               mesh.vertices_per_face * f,
                             mesh.boundary_faces.begin() +
                               mesh.vertices_per_face * (f + 1));
        face.boundary_id = mesh.boundary_face_id[f];
        faces.boundary_quads.push_back(face);
      }
    tria.create_triangulation(mesh.points, cells, faces);
  }



  VolumeMesh
  volume_mesh_from_triangulation(const dealii::Triangulation<3> &tria,
                                 const FaceTable                &faces)
  {
    VolumeMesh mesh;
    mesh.points            = tria.get_vertices();
    mesh.faces             = faces;
    const bool hex         = tria.all_reference_cells_are_hyper_cube();
    mesh.vertices_per_cell = hex ? 8 : 4;
    mesh.vertices_per_face = hex ? 4 : 3;
    // Unused vertices (of coarser levels) stay in the list unreferenced;
    // compact them so the mesh has only the active cells' nodes.
    std::vector<int>              index(mesh.points.size(), -1);
    std::vector<dealii::Point<3>> used;
    auto                          id = [&](const unsigned int v) {
      if (index[v] < 0)
        {
          index[v] = used.size();
          used.push_back(mesh.points[v]);
        }
      return static_cast<unsigned int>(index[v]);
    };
    for (const auto &cell : tria.active_cell_iterators())
      {
        for (const unsigned int v : cell->vertex_indices())
          mesh.cells.push_back(id(cell->vertex_index(v)));
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            {
              for (const unsigned int v : cell->face(f)->vertex_indices())
                mesh.boundary_faces.push_back(
                  id(cell->face(f)->vertex_index(v)));
              mesh.boundary_face_id.push_back(cell->face(f)->boundary_id());
            }
      }
    mesh.points = used;
    return mesh;
  }
} // namespace kessel::network
