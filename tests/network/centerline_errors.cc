// kessel centerline refuses meshes it cannot trace, naming the face: a
// mesh in two pieces (an outlet cap not reachable through the lumen from
// the inlet), an unknown inlet, a mesh with a single cap. The same pieces
// traced one at a time give their centrelines (the errors come from the
// topology, not from the meshes).

#include <kessel/network/builtin_models.h>
#include <kessel/network/centerline_extraction.h>

#include "expect_error.h"

#include <iostream>

using namespace kessel::network;

namespace
{
  /// @p b appended to @p a, moved by @p shift, its faces renumbered past
  /// @p a's and their names given @p suffix.
  VolumeMesh
  append(VolumeMesh                  a,
         const VolumeMesh           &b,
         const dealii::Tensor<1, 3> &shift,
         const std::string          &suffix)
  {
    const unsigned int n_points = a.points.size();
    const unsigned int id_shift = a.faces.rbegin()->first + 1;
    for (const auto &p : b.points)
      a.points.push_back(p + shift);
    for (const unsigned int v : b.cells)
      a.cells.push_back(v + n_points);
    for (const unsigned int v : b.boundary_faces)
      a.boundary_faces.push_back(v + n_points);
    for (const unsigned int id : b.boundary_face_id)
      a.boundary_face_id.push_back(id + id_shift);
    for (const auto &[id, info] : b.faces)
      a.faces[id + id_shift] = {info.name + suffix, info.type};
    return a;
  }
} // namespace


int
main()
{
  BuiltinGeometry cylinder;
  cylinder.length = 2.;
  MeshingOptions meshing;
  meshing.edge_size      = 0.15;
  const VolumeMesh piece = mesh_builtin(cylinder, meshing);

  // Each piece alone has a centreline.
  const Centerline alone = compute_centerline(piece);
  std::cout << "one piece: " << alone.branches.size()
            << " branch, length within 1 % of " << cylinder.length << " cm: "
            << (std::abs(alone.branches.at(0).length() - cylinder.length) <
                    0.01 * cylinder.length ?
                  "yes" :
                  "NO")
            << '\n';

  // Side by side, 1 cm apart: the second piece's caps are not reachable.
  const VolumeMesh two =
    append(piece,
           piece,
           dealii::Tensor<1, 3>({2.5 * cylinder.radius + 1., 0., 0.}),
           "_b");
  check_mesh(two, "two pieces");
  std::cout << "two pieces: the mesh itself is valid (" << two.n_cells()
            << " cells)\n";
  expect_error("two pieces", [&] { compute_centerline(two); });

  CenterlineOptions options;
  options.inlet = "aorta";
  expect_error("unknown inlet", [&] { compute_centerline(piece, options); });

  // The outlet cap turned into wall: one cap left.
  VolumeMesh one_cap = piece;
  for (auto &[id, info] : one_cap.faces)
    if (info.type == FaceType::cap && info.name != "inlet")
      info.type = FaceType::wall;
  expect_error("one cap", [&] { compute_centerline(one_cap); });
}
