#ifndef KESSEL_NETWORK_SURFACE_CLEANUP_H
#define KESSEL_NETWORK_SURFACE_CLEANUP_H

#include <kessel/network/surface.h>

namespace kessel::network
{
  /// The shortest triangle edge of @p surface (cm).
  double
  shortest_edge(const Surface &surface);

  /**
   * @p surface with its edges shorter than @p tolerance (cm) collapsed, by
   * moving one end onto the other. Segmented surfaces carry such edges
   * (10^-4 to 10^-3 cm next to 0.1 cm triangles); gmsh's remeshing turns
   * patch corners on them into curves of that length, and tetrahedra on
   * them are slivers. A collapse never moves a vertex where three faces
   * meet, moves a vertex of a face rim only along that rim, keeps the
   * surface a manifold (the link condition) and turns no triangle by more
   * than 60 degrees; so every face keeps its rim, and the geometry moves by
   * less than @p tolerance. @p collapsed, if given, receives the count.
   */
  Surface
  collapse_short_edges(const Surface &surface,
                       double         tolerance,
                       unsigned int  *collapsed = nullptr);
} // namespace kessel::network

#endif
