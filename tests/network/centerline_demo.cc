// kessel centerline on the SimVascular demo aorta (the faced surface,
// meshed by gmsh) against VMTK's centreline of the same surface
// (data/simvascular-demo/centerlines.vtp): distance of the points to
// VMTK's line, inlet-to-outlet lengths, branch lengths (VMTK's branches
// extended through its bifurcation region to Kessel's bifurcation point),
// section areas; and on SimVascular's own coarse volume mesh of the model
// (1093 nodes, two or three tetrahedra across), the inlet-to-outlet
// lengths.

#include <kessel/network/centerline_extraction.h>
#include <kessel/network/mesher.h>
#include <kessel/network/surface.h>

#include <algorithm>
#include <cmath>
#include <iostream>

using namespace kessel::network;

namespace
{
  const std::string data = KESSEL_DATA "/simvascular-demo/";

  /// Distance of @p p to the polylines of @p c, the radius and area there.
  std::tuple<double, double, double>
  nearest_on(const Centerline &c, const dealii::Point<3> &p)
  {
    std::tuple<double, double, double> best{1e300, 0., 0.};
    for (const auto &b : c.branches)
      for (std::size_t k = 0; k + 1 < b.points.size(); ++k)
        {
          const auto   e = b.points[k + 1] - b.points[k];
          const double s =
            e.norm_square() > 0. ?
              std::clamp((p - b.points[k]) * e / e.norm_square(), 0., 1.) :
              0.;
          const double d = p.distance(b.points[k] + s * e);
          if (d < std::get<0>(best))
            best = {d,
                    (1 - s) * b.radius[k] + s * b.radius[k + 1],
                    (1 - s) * b.area[k] + s * b.area[k + 1]};
        }
    return best;
  }

  const char *
  check(const bool ok)
  {
    return ok ? "yes" : "NO";
  }
} // namespace


void
compare(const std::string &what,
        const VolumeMesh  &mesh,
        const Centerline  &vmtk,
        const bool         lengths_only = false)
{
  CenterlineReport report;
  const Centerline kessel = compute_centerline(mesh, {}, &report);
  std::cout << what << ": inlet " << report.inlet << ", outlets";
  for (const auto &o : report.outlets)
    std::cout << ' ' << o;
  std::cout << "; " << kessel.branches.size() << " branches (VMTK "
            << vmtk.branches.size() << "), " << report.bifurcations.size()
            << " bifurcation\n";
  const dealii::Point<3> X = report.bifurcations.at(0);

  // Away from the caps and the bifurcation, every point within 10 % of
  // VMTK's radius of VMTK's line.
  std::vector<std::pair<dealii::Point<3>, double>> caps;
  for (const auto &[id, g] : mesh.boundary_surface().face_geometry())
    if (mesh.faces.at(id).type == FaceType::cap)
      caps.emplace_back(g.centroid, std::sqrt(g.area / M_PI));
  // VMTK's bifurcation region (no branch) ends where its branches start:
  // the zone is X's distance to the farthest of those ends, plus a radius.
  const double rX   = std::get<1>(nearest_on(vmtk, X));
  double       zone = 0.;
  for (const auto &v : vmtk.branches)
    for (const auto &e : {v.points.front(), v.points.back()})
      if (e.distance(X) < 4 * rX)
        zone = std::max(zone, e.distance(X));
  zone += rX;
  double       worst = 0.;
  unsigned int n = 0, within = 0;
  for (const auto &b : kessel.branches)
    for (const auto &p : b.points)
      {
        bool near = p.distance(X) < zone;
        for (const auto &[c, r] : caps)
          near = near || p.distance(c) < r;
        if (near)
          continue;
        const auto [d, r, A] = nearest_on(vmtk, p);
        worst                = std::max(worst, d / r);
        ++n;
        within += d <= 0.1 * r;
      }
  // Where a section is not round its largest inscribed sphere is not
  // unique (a ridge): both lines are medial there, apart by up to 12 %.

  // Inlet-to-outlet lengths; branch lengths, VMTK's extended through its
  // bifurcation region (which has no branch) to X.
  double worst_path = 0., worst_branch = 0., worst_area = 0.;
  for (const auto &b : kessel.branches)
    {
      // VMTK's branch nearest to this one's middle.
      const auto   &middle = b.points[b.points.size() / 2];
      const Branch *match  = nullptr;
      double        best   = 1e300;
      for (const auto &v : vmtk.branches)
        for (const auto &q : v.points)
          if (q.distance(middle) < best)
            {
              best  = q.distance(middle);
              match = &v;
            }
      double length = match->length();
      if (b.parent < 0)
        length += match->points.back().distance(X);
      else
        length += match->points.front().distance(X);
      worst_branch =
        std::max(worst_branch, std::abs(b.length() - length) / length);
      if (b.children.empty())
        worst_path = std::max(worst_path,
                              std::abs(b.distance_from_inlet.back() -
                                       match->distance_from_inlet.back()) /
                                match->distance_from_inlet.back());

      // Mean section area over the middle 80 % of VMTK's branch.
      double sum_vmtk = 0., sum_kessel = 0.;
      for (std::size_t k = match->points.size() / 10;
           k < match->points.size() * 9 / 10;
           ++k)
        {
          sum_vmtk += match->area[k];
          sum_kessel += std::get<2>(nearest_on(kessel, match->points[k]));
        }
      worst_area =
        std::max(worst_area, std::abs(sum_kessel - sum_vmtk) / sum_vmtk);
    }
  if (lengths_only)
    {
      std::cout << "  inlet-to-outlet lengths within 3 %: "
                << check(worst_path <= 0.03) << '\n';
      return;
    }
  std::cout << "  of " << n
            << " points away from caps and the bifurcation, >= 95 % within "
               "10 % of VMTK's radius of its line: "
            << check(within >= 0.95 * n)
            << ", every one within 15 %: " << check(worst <= 0.15) << '\n';
  std::cout << "  inlet-to-outlet lengths within 3 %: "
            << check(worst_path <= 0.03) << '\n'
            << "  branch lengths within 3 %: " << check(worst_branch <= 0.03)
            << '\n'
            << "  mean section area per branch within 5 %: "
            << check(worst_area <= 0.05) << '\n';
}


int
main()
{
  const FaceTable  faces = read_face_table(data + "demo.mdl");
  const Centerline vmtk  = read_centerline(data + "centerlines.vtp");
  compare("surface meshed by gmsh",
          mesh_surface(read_surface(data + "model_surface.vtp", faces),
                       MeshingOptions()),
          vmtk);
  compare("SimVascular's coarse mesh (1093 nodes)",
          read_volume_mesh(data + "demo-mesh.vtu",
                           data + "demo-mesh-surface.vtp",
                           faces),
          vmtk,
          true);
}
