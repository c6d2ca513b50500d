#include <kessel/network/surface_cleanup.h>

#include <algorithm>
#include <set>

namespace kessel::network
{
  double
  shortest_edge(const Surface &surface)
  {
    double shortest = 1e300;
    for (const auto &t : surface.triangles)
      for (unsigned int e = 0; e < 3; ++e)
        shortest = std::min(shortest,
                            surface.points[t[e]].distance(
                              surface.points[t[(e + 1) % 3]]));
    return shortest;
  }



  namespace
  {
    /// One pass: collapses an independent set of short edges (no two
    /// touch the same triangles), shortest first; returns the count.
    unsigned int
    collapse_pass(Surface &s, const double tolerance)
    {
      const unsigned int                     n_points = s.points.size();
      std::vector<std::vector<unsigned int>> triangles_of(n_points);
      for (unsigned int t = 0; t < s.triangles.size(); ++t)
        for (const unsigned int v : s.triangles[t])
          triangles_of[v].push_back(t);
      // How many faces meet at a vertex: 1 inside a face, 2 on a rim, 3+
      // at a corner.
      std::vector<unsigned int> n_faces(n_points, 0);
      for (unsigned int v = 0; v < n_points; ++v)
        {
          std::set<unsigned int> faces;
          for (const unsigned int t : triangles_of[v])
            faces.insert(s.face_id[t]);
          n_faces[v] = faces.size();
        }
      std::vector<std::pair<double, std::pair<unsigned int, unsigned int>>>
        edges;
      for (const auto &t : s.triangles)
        for (unsigned int e = 0; e < 3; ++e)
          {
            const unsigned int a = t[e], b = t[(e + 1) % 3];
            const double       l = s.points[a].distance(s.points[b]);
            if (a < b && l < tolerance)
              edges.push_back({l, {a, b}});
          }
      std::sort(edges.begin(), edges.end());

      std::vector<bool> locked(n_points, false),
        removed(s.triangles.size(), false);
      unsigned int n_collapsed = 0;
      for (const auto &[length, edge] : edges)
        {
          unsigned int keep = edge.first, gone = edge.second;
          if (locked[keep] || locked[gone])
            continue;
          if (n_faces[gone] > n_faces[keep])
            std::swap(keep, gone);
          std::vector<unsigned int> shared;
          for (const unsigned int t : triangles_of[gone])
            for (const unsigned int v : s.triangles[t])
              if (v == keep)
                shared.push_back(t);
          if (shared.size() != 2 || n_faces[gone] >= 3)
            continue;
          const bool on_rim = s.face_id[shared[0]] != s.face_id[shared[1]];
          if (n_faces[gone] == 2 && (n_faces[keep] < 2 || !on_rim))
            continue;
          // Link condition: the two ends share exactly the neighbours
          // opposite the edge.
          std::set<unsigned int> around_keep, around_gone, opposite;
          for (const unsigned int t : triangles_of[keep])
            around_keep.insert(s.triangles[t].begin(), s.triangles[t].end());
          for (const unsigned int t : triangles_of[gone])
            around_gone.insert(s.triangles[t].begin(), s.triangles[t].end());
          for (const unsigned int t : shared)
            for (const unsigned int v : s.triangles[t])
              if (v != keep && v != gone)
                opposite.insert(v);
          unsigned int common = 0;
          for (const unsigned int v : around_gone)
            if (v != keep && v != gone && around_keep.count(v) != 0)
              ++common;
          if (common != opposite.size())
            continue;
          bool turns_little = true;
          for (const unsigned int t : triangles_of[gone])
            if (t != shared[0] && t != shared[1])
              {
                auto       c      = s.triangles[t];
                const auto normal = [&]() {
                  return dealii::cross_product_3d(s.points[c[1]] -
                                                    s.points[c[0]],
                                                  s.points[c[2]] -
                                                    s.points[c[0]]);
                };
                const auto before = normal();
                for (unsigned int &v : c)
                  if (v == gone)
                    v = keep;
                const auto after = normal();
                if (before * after <= 0.5 * before.norm() * after.norm())
                  turns_little = false;
              }
          if (!turns_little)
            continue;
          for (const unsigned int v : around_keep)
            locked[v] = true;
          for (const unsigned int v : around_gone)
            locked[v] = true;
          for (const unsigned int t : shared)
            removed[t] = true;
          for (const unsigned int t : triangles_of[gone])
            for (unsigned int &v : s.triangles[t])
              if (v == gone)
                v = keep;
          ++n_collapsed;
        }
      if (n_collapsed == 0)
        return 0;

      // Compact: the remaining triangles and the points they use.
      Surface compact;
      compact.faces = s.faces;
      std::vector<int> index(n_points, -1);
      for (unsigned int t = 0; t < s.triangles.size(); ++t)
        if (!removed[t])
          {
            std::array<unsigned int, 3> c;
            for (unsigned int k = 0; k < 3; ++k)
              {
                const unsigned int v = s.triangles[t][k];
                if (index[v] < 0)
                  {
                    index[v] = compact.points.size();
                    compact.points.push_back(s.points[v]);
                  }
                c[k] = index[v];
              }
            compact.triangles.push_back(c);
            compact.face_id.push_back(s.face_id[t]);
          }
      s = std::move(compact);
      return n_collapsed;
    }
  } // namespace



  Surface
  collapse_short_edges(const Surface      &surface,
                       const double        tolerance,
                       unsigned int *const collapsed)
  {
    Surface      s     = surface;
    unsigned int total = 0;
    for (unsigned int pass = 0; pass < 20; ++pass)
      {
        const unsigned int n = collapse_pass(s, tolerance);
        total += n;
        if (n == 0)
          break;
      }
    if (collapsed != nullptr)
      *collapsed = total;
    return s;
  }
} // namespace kessel::network
