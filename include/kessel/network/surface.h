#ifndef KESSEL_NETWORK_SURFACE_H
#define KESSEL_NETWORK_SURFACE_H

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace kessel::network
{
  /// What a face of a vessel model is: a wall (no slip) or a cap (an inlet
  /// or an outlet).
  enum class FaceType
  {
    wall,
    cap
  };

  /// The name and type of one face (ModelFaceID / boundary id).
  struct FaceInfo
  {
    std::string name;
    FaceType    type = FaceType::wall;
  };

  /// Face id -> name and type.
  using FaceTable = std::map<unsigned int, FaceInfo>;

  /**
   * Reads a face-name table: a SimVascular `.mdl` (XML, `<face id name
   * type>`) or a text file with lines `id name [wall|cap]` ('#' comments).
   * Without a type, names starting with "wall" are walls, others caps.
   */
  FaceTable
  read_face_table(const std::string &filename);

  /// Parses `id: name, id: name[:type], ...` (the parameter-file form).
  FaceTable
  parse_face_table(const std::string &text);

  /// The type a face name suggests when nothing else says it.
  FaceType
  face_type_from_name(const std::string &name);

  /**
   * Area (cm^2), centroid (cm) and area-weighted unit normal of one face
   * of a triangulated surface, and its planarity (the largest angle, in
   * radians, between a triangle normal and the mean normal).
   */
  struct FaceGeometry
  {
    double               area = 0.;
    dealii::Point<3>     centroid;
    dealii::Tensor<1, 3> normal;
    double               max_normal_deviation = 0.;
    unsigned int         n_triangles          = 0;
  };

  /// Name `face_<id>` and type for a face no table names: planar faces
  /// (all normals within 5 degrees of the mean) are caps, others walls.
  FaceInfo
  unnamed_face(unsigned int id, const FaceGeometry &geometry);

  /**
   * A closed triangulated vessel surface whose triangles carry a face id
   * (SimVascular's ModelFaceID), with the face names.
   */
  struct Surface
  {
    std::vector<dealii::Point<3>>            points;
    std::vector<std::array<unsigned int, 3>> triangles;
    std::vector<unsigned int>                face_id;
    FaceTable                                faces;

    /// Geometry of every face id present.
    std::map<unsigned int, FaceGeometry>
    face_geometry() const;

    /// Volume enclosed by the surface (cm^3), by the divergence theorem;
    /// positive for outward-oriented triangles.
    double
    enclosed_volume() const;

    /// The face id called @p name; throws naming the known faces if none.
    unsigned int
    face_id_of(const std::string &name) const;
  };

  /**
   * Reads a surface `.vtp` with the cell array ModelFaceID (throws if it is
   * missing or a cell is not a triangle). Faces without an entry in
   * @p faces get the name `face_<id>` and a type from their planarity.
   */
  Surface
  read_surface(const std::string &filename, const FaceTable &faces = {});

  /// Writes @p surface as a `.vtp` with ModelFaceID (atomically).
  void
  write_surface(const Surface &surface, const std::string &filename);
} // namespace kessel::network

#endif
