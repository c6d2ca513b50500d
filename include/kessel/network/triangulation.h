#ifndef KESSEL_NETWORK_TRIANGULATION_H
#define KESSEL_NETWORK_TRIANGULATION_H

#include <deal.II/grid/tria.h>

#include <kessel/network/volume_mesh.h>

namespace kessel::network
{
  /**
   * Builds a (serial) deal.II triangulation from @p mesh with the face ids
   * as boundary ids; the distributed solvers partition it from here.
   */
  void
  create_triangulation(const VolumeMesh &mesh, dealii::Triangulation<3> &tria);

  /**
   * The active cells of @p tria as a VolumeMesh (for statistics and
   * output of meshes that deal.II generates, such as the hexahedral
   * cylinder), boundary faces tagged with their boundary ids.
   */
  VolumeMesh
  volume_mesh_from_triangulation(const dealii::Triangulation<3> &tria,
                                 const FaceTable                &faces);
} // namespace kessel::network

#endif
