// kessel centerline on the built-in cylinder, Y-bifurcation, aorta and a
// tree with acute side branches, whose exact centrelines are known: every
// point's distance to the exact line against the local radius, branch lengths,
// section areas against pi r^2 and the bifurcation points.

#include <kessel/network/builtin_models.h>
#include <kessel/network/centerline_extraction.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>

using namespace kessel::network;

namespace
{
  /// Distance from @p p to the exact branch @p b and its radius there.
  std::pair<double, double>
  distance_to(const Branch &b, const dealii::Point<3> &p)
  {
    double best = 1e300, radius = 0.;
    for (std::size_t k = 0; k + 1 < b.points.size(); ++k)
      {
        const auto   e = b.points[k + 1] - b.points[k];
        const double s =
          std::clamp((p - b.points[k]) * e / e.norm_square(), 0., 1.);
        const double d = p.distance(b.points[k] + s * e);
        if (d < best)
          {
            best   = d;
            radius = b.radius[k];
          }
      }
    return {best, radius};
  }

  /// The exact branch nearest to @p p, its distance and radius.
  std::tuple<unsigned int, double, double>
  nearest_exact(const Centerline &exact, const dealii::Point<3> &p)
  {
    std::tuple<unsigned int, double, double> best{0, 1e300, 0.};
    for (unsigned int b = 0; b < exact.branches.size(); ++b)
      {
        const auto [d, r] = distance_to(exact.branches[b], p);
        if (d < std::get<1>(best))
          best = {b, d, r};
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
compare(const BuiltinGeometry &g, const double edge_size)
{
  MeshingOptions meshing;
  meshing.edge_size     = edge_size;
  const VolumeMesh mesh = mesh_builtin(g, meshing);
  CenterlineReport report;
  const Centerline computed = compute_centerline(mesh, {}, &report);
  const Centerline exact    = g.centerline(0.01);

  // Where the exact line splits, and the caps: points within one radius
  // of them are judged separately (there the line is interpolated).
  std::vector<std::pair<dealii::Point<3>, double>> special;
  for (const auto &b : exact.branches)
    if (b.parent >= 0)
      special.emplace_back(b.points.front(),
                           exact.branches[b.parent].radius.back());
  std::vector<std::pair<dealii::Point<3>, double>> caps;
  for (const auto &[name, centre, r] : g.caps())
    caps.emplace_back(centre, r);

  double                    worst_inner = 0., worst_near = 0., worst_area = 0.;
  unsigned int              inner = 0;
  std::vector<double>       length(exact.branches.size(), 0.);
  std::vector<unsigned int> matches(exact.branches.size(), 0);
  for (const auto &b : computed.branches)
    {
      const auto [match, dm, rm] =
        nearest_exact(exact, b.points[b.points.size() / 2]);
      length[match] += b.length();
      ++matches[match];
      double       area = 0.;
      unsigned int n    = 0;
      for (std::size_t k = 0; k < b.points.size(); ++k)
        {
          const auto [e, d, r] = nearest_exact(exact, b.points[k]);
          bool near            = false;
          for (const auto &[x, radius] : special)
            near = near || b.points[k].distance(x) < radius;
          for (const auto &[x, radius] : caps)
            near = near || b.points[k].distance(x) < radius;
          if (near)
            worst_near = std::max(worst_near, d / r);
          else
            {
              worst_inner = std::max(worst_inner, d / r);
              ++inner;
              area += b.area[k] / (M_PI * r * r);
              ++n;
            }
        }
      if (n > 0)
        worst_area = std::max(worst_area, std::abs(area / n - 1.));
    }
  double worst_length = 0.;
  bool   one_each     = true;
  for (unsigned int b = 0; b < exact.branches.size(); ++b)
    {
      one_each     = one_each && matches[b] == 1;
      worst_length = std::max(worst_length,
                              std::abs(length[b] - exact.branches[b].length()) /
                                exact.branches[b].length());
    }
  double worst_split = 0.;
  for (const auto &[x, r] : special)
    {
      double d = 1e300;
      for (const auto &y : report.bifurcations)
        d = std::min(d, x.distance(y));
      worst_split = std::max(worst_split, d / r);
    }
  std::cout << g.model << ": " << mesh.points.size() << " nodes, inlet "
            << report.inlet << ", " << report.outlets.size() << " outlets, "
            << computed.branches.size() << " branches ("
            << exact.branches.size() << " exact, one computed branch on each "
            << check(one_each) << ")\n"
            << "  points off the exact line by <= 3 % of r: "
            << check(worst_inner <= 0.03) << " (" << inner
            << " points away from caps and bifurcations)\n"
            << "  within a radius of caps and bifurcations, <= 25 % of r: "
            << check(worst_near <= 0.25) << '\n'
            << "  branch lengths within 2 %: " << check(worst_length <= 0.02)
            << '\n'
            << "  mean section area per branch within 2 % of pi r^2: "
            << check(worst_area <= 0.02) << '\n'
            << "  bifurcation points within a tenth of the parent radius: "
            << check(worst_split <= 0.1) << '\n';
}


int
main()
{
  BuiltinGeometry cylinder;
  cylinder.length = 4.;
  compare(cylinder, 0.1);

  BuiltinGeometry bifurcation;
  bifurcation.model           = "bifurcation";
  bifurcation.length          = 3.;
  bifurcation.daughter_length = 3.;
  compare(bifurcation, 0.08);

  BuiltinGeometry aorta;
  aorta.model             = "aorta";
  aorta.radius            = 1.2;
  aorta.ascending_length  = 3.;
  aorta.descending_length = 5.;
  aorta.branch_lengths    = {3., 3., 3.};
  compare(aorta, 0.2);

  // A trunk with side branches at 30 degrees, one after another: an acute
  // branch's lumen starts inside its parent's, and the sections there
  // take in both over several radii.
  BuiltinGeometry tree;
  tree.model           = "tree";
  tree.tree_outlets    = 3;
  tree.length          = 7.5;
  tree.daughter_length = 3.;
  compare(tree, 0.1);
}
