// Meshing/Remesh surface (issue 20): a segmented surface's very short edges
// make sliver tetrahedra when its triangles are kept. The SimVascular demo
// aorta's surface with every tenth edge split 1e-4 cm from one end (the
// geometry unchanged, 1e-4 cm edges as segmentation leaves them) meshed at
// h = 0.2 cm: kept, the mesh has slivers (mean ratio < 0.01); remeshed, its
// worst tetrahedron has quality >= 0.1, on the short-edge surface and on
// the original. The remeshed mesh must keep the geometry: the same faces
// (names, types), every boundary node within 0.1 h of the original surface
// and on a triangle of its own face, the enclosed volume within 1 % and
// each face's area within 3 % (the chordal error of h = 0.2 cm on the
// iliac's 0.35 cm radius is about 2 %).

#include <kessel/network/mesher.h>
#include <kessel/network/surface_cleanup.h>
#include <kessel/network/volume_mesh.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <set>

using namespace kessel::network;
using Point = dealii::Point<3>;

namespace
{
  /// Distance from @p p to the triangle a b c.
  double
  triangle_distance(const Point &p,
                    const Point &a,
                    const Point &b,
                    const Point &c)
  {
    const auto n = dealii::cross_product_3d(b - a, c - a);
    const auto u = n / n.norm();
    // Inside the prism over the triangle: the distance to its plane.
    const Point q      = p - ((p - a) * u) * u;
    const auto  inside = [&](const Point &x, const Point &y) {
      return dealii::cross_product_3d(y - x, q - x) * n >= 0.;
    };
    if (inside(a, b) && inside(b, c) && inside(c, a))
      return std::abs((p - a) * u);
    const auto segment = [&](const Point &x, const Point &y) {
      const double s =
        std::clamp((p - x) * (y - x) / (y - x).norm_square(), 0., 1.);
      return p.distance(Point(x + s * (y - x)));
    };
    return std::min({segment(a, b), segment(b, c), segment(c, a)});
  }

  /// Every tenth edge shared by two triangles split at @p eps from one end.
  Surface
  with_short_edges(const Surface &in, const double eps)
  {
    Surface s = in;
    std::map<std::pair<unsigned int, unsigned int>, std::vector<unsigned int>>
      edges;
    for (unsigned int t = 0; t < s.triangles.size(); ++t)
      for (unsigned int e = 0; e < 3; ++e)
        {
          const unsigned int a = s.triangles[t][e],
                             b = s.triangles[t][(e + 1) % 3];
          edges[{std::min(a, b), std::max(a, b)}].push_back(t);
        }
    std::set<unsigned int> touched;
    unsigned int           count = 0;
    for (const auto &[e, triangles] : edges)
      {
        if (count++ % 10 != 0 || triangles.size() != 2 ||
            touched.count(triangles[0]) != 0 ||
            touched.count(triangles[1]) != 0)
          continue;
        const auto [a, b]        = e;
        const double       l     = s.points[a].distance(s.points[b]);
        const unsigned int split = s.points.size();
        s.points.push_back(s.points[a] +
                           (eps / l) * (s.points[b] - s.points[a]));
        for (const unsigned int t : triangles)
          {
            touched.insert(t);
            auto first = s.triangles[t], second = s.triangles[t];
            for (unsigned int k = 0; k < 3; ++k)
              {
                if (first[k] == b)
                  first[k] = split;
                if (second[k] == a)
                  second[k] = split;
              }
            s.triangles[t] = first;
            s.triangles.push_back(second);
            s.face_id.push_back(s.face_id[t]);
          }
      }
    return s;
  }

  void
  check(const Surface &original, const Surface &input, const std::string &what)
  {
    MeshingOptions options;
    options.edge_size = 0.2;
    const auto kept   = compute_statistics(mesh_surface(input, options));
    std::cout << what << ", triangles kept: slivers (quality < 0.01): "
              << (kept.min_quality < 0.01 ? "yes" : "no") << '\n';

    options.remesh_surface = true;
    const VolumeMesh mesh  = mesh_surface(input, options);
    const auto       s     = compute_statistics(mesh);
    std::cout << what << ", remeshed: worst quality >= 0.1: "
              << (s.min_quality >= 0.1 ? "yes" : "NO") << '\n';
    const double volume = original.enclosed_volume();
    std::cout << "  volume within 1 %: "
              << (std::abs(s.volume - volume) <= 0.01 * volume ? "yes" : "NO")
              << '\n';
    const auto areas = original.face_geometry();
    for (const auto &[id, g] : areas)
      {
        const bool same =
          mesh.faces.at(id).name == original.faces.at(id).name &&
          mesh.faces.at(id).type == original.faces.at(id).type;
        const double area = s.faces.count(id) != 0 ? s.faces.at(id).area : 0.;
        std::cout << "  face " << original.faces.at(id).name
                  << ": kept: " << (same ? "yes" : "NO")
                  << ", area within 3 %: "
                  << (std::abs(area - g.area) <= 0.03 * g.area ? "yes" : "NO")
                  << '\n';
      }
    // Each boundary node's distance to the original triangles of its face.
    double farthest = 0.;
    for (unsigned int f = 0; f < mesh.n_boundary_faces(); ++f)
      for (unsigned int k = 0; k < 3; ++k)
        {
          const Point &p       = mesh.points[mesh.boundary_faces[3 * f + k]];
          double       nearest = 1e300;
          for (unsigned int t = 0; t < original.triangles.size(); ++t)
            if (original.face_id[t] == mesh.boundary_face_id[f])
              {
                const auto &c = original.triangles[t];
                nearest       = std::min(nearest,
                                   triangle_distance(p,
                                                     original.points[c[0]],
                                                     original.points[c[1]],
                                                     original.points[c[2]]));
              }
          farthest = std::max(farthest, nearest);
        }
    std::cout << "  boundary nodes within 0.1 h of their face: "
              << (farthest <= 0.1 * options.edge_size ? "yes" : "NO") << '\n';
  }
} // namespace

int
main()
{
  const std::string dir     = std::string(KESSEL_DATA) + "/simvascular-demo/";
  const Surface     surface = read_surface(dir + "demo-mesh-surface.vtp",
                                       read_face_table(dir + "demo.mdl"));
  const Surface     short_edges = with_short_edges(surface, 1e-4);
  std::cout << "shortest edge below 2e-4 cm: "
            << (shortest_edge(short_edges) < 2e-4 ? "yes" : "no") << '\n';
  unsigned int collapsed = 0;
  const auto   cleaned   = collapse_short_edges(short_edges, 0.02, &collapsed);
  std::cout << "after collapsing edges below 0.02 cm: shortest "
            << (shortest_edge(cleaned) >= 1e-3 ? ">= 1e-3 cm" : "< 1e-3 cm")
            << ", enclosed volume changed by less than 1e-3: "
            << (std::abs(cleaned.enclosed_volume() -
                         surface.enclosed_volume()) <
                    1e-3 * surface.enclosed_volume() ?
                  "yes" :
                  "NO")
            << '\n';
  check(surface, short_edges, "short edges");
  check(surface, surface, "demo surface");
}
