#ifndef KESSEL_THREED_WALL_PROPERTIES_H
#define KESSEL_THREED_WALL_PROPERTIES_H

#include <deal.II/base/point.h>

#include <kessel/network/volume_mesh.h>
#include <kessel/threed/membrane_wall.h>

#include <memory>
#include <utility>

namespace kessel::threed
{
  /**
   * E (dyn/cm^2) and h (cm) of the membrane wall where they are, from
   * WallParameters: uniform, per wall face of @p mesh, or interpolated in
   * the point arrays of a surface file (SimVascular's wall.vtp with
   * `Young_Mod` and `thickness`) at its point nearest to the query. The 3D
   * wall asks at its quadrature points (knowing the face); the reduced
   * models ask at centreline samples, for the wall nearest to them.
   */
  class WallPropertyField
  {
  public:
    /// Throws on a properties file that cannot be read, lacks an array or
    /// has a non-positive value, and on a Face properties name that is not
    /// a wall face of @p mesh.
    WallPropertyField(const WallParameters      &wall,
                      const network::VolumeMesh &mesh);
    ~WallPropertyField();

    /// (E, h) at @p x on the wall face @p face_id.
    std::pair<double, double>
    at(const dealii::Point<3> &x, unsigned int face_id) const;

    /// (E, h) of the wall nearest to @p x (any point inside the vessel).
    std::pair<double, double>
    nearest(const dealii::Point<3> &x) const;

    /// The largest distance (cm) of a point asked by at() from the
    /// properties file's surface: a file of another model, or in another
    /// unit, shows here (0 unless the properties come from a file).
    double
    largest_distance() const;

  private:
    struct Surface;
    WallParameters                                    wall;
    std::map<unsigned int, std::pair<double, double>> by_face;
    /// The file's surface, or the mesh's wall faces (for nearest() per
    /// face: cell data of the face id).
    std::unique_ptr<Surface> surface;
  };
} // namespace kessel::threed

#endif
