#ifndef KESSEL_NETWORK_GMSH_SESSION_H
#define KESSEL_NETWORK_GMSH_SESSION_H

#include <kessel/network/volume_mesh.h>

#include <string>

namespace kessel::network
{
  /**
   * gmsh's API is one global model: this guard initialises it quietly for
   * one use (reading a .msh, meshing) and finalises it on every exit path,
   * so an exception cannot leave a half-built model behind for the next
   * use.
   */
  class GmshSession
  {
  public:
    explicit GmshSession(const std::string &model_name);
    ~GmshSession();
    GmshSession(const GmshSession &) = delete;
    GmshSession &
    operator=(const GmshSession &) = delete;
  };

  /// Throws a dealii::ExcMessage "gmsh failed to <what>: <gmsh's last
  /// error>" (call it from a catch block around gmsh calls).
  [[noreturn]] void
  throw_gmsh_error(const std::string &what);

  /**
   * The 3D mesh of the current gmsh model: nodes, tetrahedra (or
   * hexahedra), and the triangles (quads) of every physical surface with
   * its tag as face id and its physical name as face name. @p source names
   * the mesh in error messages.
   */
  VolumeMesh
  extract_gmsh_mesh(const std::string &source);
} // namespace kessel::network

#endif
