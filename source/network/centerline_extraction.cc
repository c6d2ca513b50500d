// kessel centerline (centerline_extraction.h): the medial paths of
// centerline_paths.cc smoothed, centred in their normal sections and cut
// into branches at the bifurcations.

#include <deal.II/base/exceptions.h>
#include <deal.II/base/timer.h>

#include <kessel/network/centerline_extraction.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace kessel::network
{
  namespace
  {
    using Point  = dealii::Point<3>;
    using Vector = dealii::Tensor<1, 3>;
    using internal::angle;
    using internal::central_tangents;
    using internal::centred_path;
    using internal::Curve;
    using internal::hermite;
    using internal::is_clean;
    using internal::unit;

    /// A branch of the vertex-path tree: the paths through it and the
    /// range of path vertices it spans (shared by all of them).
    struct TreeBranch
    {
      int                       parent = -1;
      std::vector<int>          children;
      std::vector<unsigned int> paths;
      unsigned int              first = 0, last = 0;
    };

    /// The tree of @p paths (which share their prefixes: shortest paths
    /// from one source), parents before children.
    std::vector<TreeBranch>
    path_tree(const std::vector<std::vector<unsigned int>> &paths)
    {
      std::vector<TreeBranch> tree(1);
      for (unsigned int j = 0; j < paths.size(); ++j)
        tree[0].paths.push_back(j);
      for (std::size_t b = 0; b < tree.size(); ++b)
        {
          unsigned int                                      k = tree[b].first;
          std::map<unsigned int, std::vector<unsigned int>> next;
          for (;; ++k)
            {
              next.clear();
              bool ends = false;
              for (const unsigned int j : tree[b].paths)
                if (k + 1 < paths[j].size())
                  next[paths[j][k + 1]].push_back(j);
                else
                  ends = true;
              AssertThrow(!ends || next.empty(),
                          dealii::ExcMessage(
                            "Centreline: the path to one outlet passes "
                            "through the centre of another outlet cap."));
              if (next.size() != 1)
                break;
            }
          tree[b].last = k;
          std::vector<std::vector<unsigned int>> groups;
          for (const auto &[node, group] : next)
            groups.push_back(group);
          std::sort(groups.begin(), groups.end());
          for (const auto &group : groups)
            {
              TreeBranch child;
              child.parent = b;
              child.paths  = group;
              child.first  = k;
              tree[b].children.push_back(tree.size());
              tree.push_back(child);
            }
        }
      return tree;
    }

    /// The tangent at point @p i of @p c from the clean points on one side
    /// of it (@p direction +1: after, -1: before) over about @p length:
    /// the central difference at the edge of a junction zone leans into it.
    Vector
    clean_tangent(const Curve       &c,
                  const unsigned int i,
                  const int          direction,
                  const double       length)
    {
      unsigned int j = i;
      while (true)
        {
          const long next = long(j) + direction;
          if (next < 0 || next >= long(c.x.size()) || !c.clean[next] ||
              c.x[next].distance(c.x[i]) > length)
            break;
          j = next;
        }
      if (j == i)
        return c.t[i];
      return unit(direction > 0 ? c.x[j] - c.x[i] : c.x[i] - c.x[j]);
    }

    /// How a branch takes its points from its path's curve: points before
    /// it (the bifurcation point and the way to the first clean section),
    /// the range of the curve, and its end (the next bifurcation point).
    struct Piece
    {
      std::vector<Point> lead, tail;
      unsigned int       start = 0, end = 0;
      bool               has_last = false;
      Point              last;
    };

    /// The bifurcation at the end of tree branch @p b: the point on the
    /// path of the child that continues the parent most nearly where the
    /// other children's axes meet it (least squares), and how the branches
    /// around it take their points.
    Point
    split(const unsigned int             b,
          const std::vector<TreeBranch> &tree,
          const std::vector<Curve>      &curves,
          const internal::MedialPaths   &paths,
          const VolumeMesh              &mesh,
          const MeshSections            &sections,
          std::vector<Piece>            &piece)
    {
      auto paths_radius = [&](const Point &p) {
        return sections.wall_distance(p);
      };
      const auto        &branch  = tree[b];
      const Curve       &cp      = curves[branch.paths[0]];
      const unsigned int node    = paths.paths[branch.paths[0]][branch.last];
      const Point        S       = mesh.points[node];
      const double       dS      = paths.wall_distance[node];
      const unsigned int ip      = cp.index_of_node(branch.last);
      auto               outside = [&](const Curve &c, const unsigned int i) {
        return c.clean[i] && c.x[i].distance(S) > dS;
      };
      // Not before the branch's own start: junction zones may overlap
      // (branches off an arch a radius apart).
      const unsigned int first = std::min(piece[b].start, ip);
      unsigned int       exit  = ip;
      while (exit > first && !outside(cp, exit))
        --exit;
      const Vector tb = clean_tangent(cp, exit, -1, 0.5 * dS);
      // No clean point of its own before the zone (a short branch between
      // two bifurcations): the parent goes on from its lead.
      const bool before_start =
        exit < piece[b].start || (exit == first && !outside(cp, exit));
      Point from = before_start && !piece[b].lead.empty() ?
                     piece[b].lead.back() :
                     cp.x[exit];
      // Nor beyond a child's own bifurcation, on a short child.
      auto last_index = [&](const unsigned int child) {
        const Curve &cc = curves[tree[child].paths[0]];
        return tree[child].children.empty() ?
                 static_cast<unsigned int>(cc.x.size() - 1) :
                 cc.index_of_node(tree[child].last);
      };

      std::vector<unsigned int> entry;
      std::vector<Vector>       entry_tangent;
      std::vector<double>       entry_radius;
      unsigned int              c0 = 0;
      for (std::size_t k = 0; k < branch.children.size(); ++k)
        {
          const Curve &cc = curves[tree[branch.children[k]].paths[0]];
          unsigned int i  = cc.index_of_node(tree[branch.children[k]].first);
          const unsigned int limit = last_index(branch.children[k]);
          while (i < limit && !outside(cc, i))
            ++i;
          entry.push_back(i);
          entry_tangent.push_back(clean_tangent(cc, i, 1, 0.5 * dS));
          // The continuing child is the widest (an aorta past its side
          // branches, whose axis may turn more than theirs on a tight
          // arch); among nearly equal ones the straightest.
          entry_radius.push_back(paths_radius(cc.x[i]));
          const double ratio = entry_radius[k] / entry_radius[c0];
          if (ratio > 1.1 ||
              (ratio > 1. / 1.1 &&
               angle(entry_tangent[k], tb) < angle(entry_tangent[c0], tb)))
            c0 = k;
        }
      // A side child's path may share the continuing child's lumen past
      // the parting point (an acute branch), its planes cutting that lumen
      // obliquely and looking clean: its first section is outside it.
      {
        const Curve &cA = curves[tree[branch.children[c0]].paths[0]];
        for (std::size_t k = 0; k < branch.children.size(); ++k)
          if (k != c0)
            {
              const Curve       &cc = curves[tree[branch.children[k]].paths[0]];
              const unsigned int limit = last_index(branch.children[k]);
              auto               inside_continuing = [&](const Point &p) {
                double       best = 1e300;
                unsigned int j    = 0;
                for (unsigned int m = 0; m < cA.x.size(); ++m)
                  if (cA.x[m].distance(p) < best)
                    {
                      best = cA.x[m].distance(p);
                      j    = m;
                    }
                return best < sections.wall_distance(cA.x[j]);
              };
              unsigned int i = entry[k];
              while (i < limit &&
                     (!outside(cc, i) || inside_continuing(cc.x[i])))
                ++i;
              if (i != entry[k])
                {
                  entry[k]         = i;
                  entry_tangent[k] = clean_tangent(cc, i, 1, 0.5 * dS);
                }
            }
      }
      // The side branches' axes as lines from a child radius further on:
      // a branch's axis bends near an ostium in a sloping wall.
      std::vector<Point> line_point(entry.size());
      for (std::size_t k = 0; k < branch.children.size(); ++k)
        {
          const Curve &cc = curves[tree[branch.children[k]].paths[0]];
          unsigned int i  = entry[k];
          if (k != c0)
            {
              const double       rc    = paths_radius(cc.x[i]);
              const unsigned int limit = last_index(branch.children[k]);
              while (i < limit &&
                     (!cc.clean[i] || cc.x[i].distance(cc.x[entry[k]]) < rc))
                ++i;
              entry_tangent[k] = clean_tangent(cc, i, 1, 2 * rc);
            }
          line_point[k] = cc.x[i];
        }
      const int          continuing = branch.children[c0];
      const Curve       &A          = curves[tree[continuing].paths[0]];
      const Vector       t0         = entry_tangent[c0];
      const unsigned int iA         = A.index_of_node(tree[continuing].first);
      unsigned int       lo = iA, hi = iA;
      while (lo > 0 && A.x[lo - 1].distance(S) < 2 * dS)
        --lo;
      while (hi + 1 < A.x.size() && A.x[hi + 1].distance(S) < 2 * dS)
        ++hi;
      // X on the segments of A (continuously: the points are a tenth of a
      // radius apart, too coarse for short pieces between side branches).
      const Point  origin = piece[b].lead.empty() ?
                              cp.x[std::min(piece[b].start, exit)] :
                              piece[b].lead.front();
      unsigned int iX     = iA;
      double       sX     = 0.;
      double       best   = -1.;
      for (unsigned int i = lo; i < hi; ++i)
        {
          // Not behind the parent's start. An acute side branch's axis
          // meets the continuing path behind the parent's last clean
          // section (the branch's lumen starts inside the parent's):
          // the parent is cut back to X below.
          if ((A.x[i + 1] - origin) * tb <= 0.)
            continue;
          const Vector                          e   = A.x[i + 1] - A.x[i];
          double                                num = 0., den = 0.;
          std::vector<std::pair<Point, Vector>> deviating;
          for (std::size_t k = 0; k < branch.children.size(); ++k)
            {
              const Vector tc = entry_tangent[k];
              if (k == c0 || angle(tc, t0) < 10. * M_PI / 180.)
                continue;
              deviating.emplace_back(line_point[k], tc);
              const Vector Pe = e - (e * tc) * tc;
              const Vector r  = A.x[i] - line_point[k];
              const Vector Pr = r - (r * tc) * tc;
              num += Pe * Pr;
              den += Pe * Pe;
            }
          if (deviating.empty())
            break;
          const double s   = den > 0. ? std::clamp(-num / den, 0., 1.) : 0.;
          double       sum = 0.;
          for (const auto &[E, tc] : deviating)
            {
              const Vector r = A.x[i] + s * e - E;
              sum += (r - (r * tc) * tc).norm_square();
            }
          if (best < 0. || sum < best)
            {
              best = sum;
              iX   = i;
              sX   = s;
            }
        }
      Point X =
        iX + 1 < A.x.size() ? A.x[iX] + sX * (A.x[iX + 1] - A.x[iX]) : A.x[iX];
      Vector tX = A.t[iX];

      // Where every axis (the parent's and the children's, as lines from
      // their clean sections) passes through one point, the junction has a
      // kink there (a Y): X is that point and the branches run straight to
      // it. Otherwise (a side branch on a curved vessel) X stays on the
      // continuing path and the parent bends smoothly into it.
      std::vector<std::pair<Point, Vector>> lines{{cp.x[exit], tb}};
      for (std::size_t k = 0; k < branch.children.size(); ++k)
        lines.emplace_back(line_point[k], entry_tangent[k]);
      dealii::Tensor<2, 3> M;
      Vector               rhs;
      for (const auto &[p, t] : lines)
        {
          const auto P =
            dealii::unit_symmetric_tensor<3>() - dealii::outer_product(t, t);
          M += P;
          rhs += P * p;
        }
      bool kink = false;
      if (std::abs(dealii::determinant(M)) > 1e-6)
        {
          const Point Y(dealii::invert(M) * rhs);
          double      residual = 0.;
          for (const auto &[p, t] : lines)
            {
              const Vector r = Y - p;
              residual       = std::max(residual, (r - (r * t) * t).norm());
            }
          // Tangent lines of a bend meet outside it, and may meet a side
          // branch's axis there: a kink is also on the continuing path.
          double off = 1e300;
          for (unsigned int i = lo; i <= hi; ++i)
            off = std::min(off, A.x[i].distance(Y));
          kink = residual < 0.15 * dS && off < 0.15 * dS &&
                 Y.distance(S) < 2 * dS && (Y - from) * tb > 0.;
          if (kink)
            {
              X  = Y;
              tX = tb;
            }
        }

      // X behind the parent's last clean section: the parent ends at its
      // last point before X (or, on a short parent with none, X moves to
      // where the parent leaves its path).
      if (!kink && (X - from) * tb <= 0.)
        {
          unsigned int back = exit;
          while (back > piece[b].start && (cp.x[back] - X) * tb > -0.5 * cp.h)
            --back;
          if (back >= piece[b].start && !before_start &&
              (cp.x[back] - X) * tb <= -0.5 * cp.h)
            {
              exit = back;
              from = cp.x[back];
            }
          else
            {
              double best_ahead = 1e300;
              for (unsigned int i = lo; i < hi; ++i)
                if ((A.x[i] - from) * tb > 0. &&
                    A.x[i].distance(X) < best_ahead)
                  {
                    best_ahead = A.x[i].distance(X);
                    iX         = i;
                    sX         = 0.;
                  }
              X  = A.x[iX];
              tX = A.t[iX];
            }
        }

      auto sampled = [&](const Point  &from,
                         const Vector &t_from,
                         const Point  &to,
                         const Vector &t_to,
                         const double  h) {
        std::vector<Point> points;
        const unsigned int n =
          std::max<unsigned int>(1, std::ceil(from.distance(to) / h));
        for (unsigned int i = 1; i < n; ++i)
          points.push_back(hermite(from, t_from, to, t_to, double(i) / n));
        return points;
      };

      // The parent to X, the children from X to their first clean section
      // (the continuing child of a curved vessel along its path).
      auto &parent    = piece[b];
      parent.end      = exit;
      parent.has_last = true;
      parent.last     = X;
      parent.tail     = sampled(from, tb, X, tX, cp.h);
      if (from != cp.x[exit])
        parent.end = piece[b].start > 0 ? piece[b].start - 1 : 0;
      for (std::size_t k = 0; k < branch.children.size(); ++k)
        {
          auto &p = piece[branch.children[k]];
          p.lead  = {X};
          if (k == c0 && !kink)
            {
              p.start = iX + 1;
              continue;
            }
          const Curve &cc   = curves[tree[branch.children[k]].paths[0]];
          const Vector tc   = entry_tangent[k];
          const auto   lead = sampled(X, tc, cc.x[entry[k]], tc, cc.h);
          p.lead.insert(p.lead.end(), lead.begin(), lead.end());
          p.start = entry[k];
        }
      return X;
    }
  } // namespace



  Centerline
  compute_centerline(const VolumeMesh        &mesh,
                     const CenterlineOptions &options,
                     CenterlineReport        *report)
  {
    dealii::Timer      timer;
    const MeshSections sections(mesh);
    const auto         paths = internal::medial_paths(mesh, sections, options);
    const double       seconds_paths = timer.wall_time();
    const auto        &d             = paths.wall_distance;

    unsigned int       interpolated = 0;
    std::vector<Curve> curves;
    for (std::size_t j = 0; j < paths.paths.size(); ++j)
      curves.push_back(centred_path(paths.paths[j],
                                    mesh,
                                    d,
                                    sections,
                                    paths.cap_centroid[0],
                                    paths.cap_normal[0],
                                    paths.cap_centroid[j + 1],
                                    paths.cap_normal[j + 1],
                                    options,
                                    interpolated));
    const auto tree = path_tree(paths.paths);

    std::vector<Piece> piece(tree.size());
    for (std::size_t b = 0; b < tree.size(); ++b)
      piece[b].end = curves[tree[b].paths[0]].x.size() - 1;
    std::vector<Point> bifurcations;
    for (std::size_t b = 0; b < tree.size(); ++b)
      if (!tree[b].children.empty())
        bifurcations.push_back(
          split(b, tree, curves, paths, mesh, sections, piece));
    // An outlet branch keeps at least its cap's centre, however close the
    // cap is to the bifurcation.
    for (std::size_t b = 0; b < tree.size(); ++b)
      if (tree[b].children.empty())
        piece[b].start = std::min(piece[b].start, piece[b].end);

    // The branches, with their sections at the final points; the points
    // without a clean section (bifurcation zones, cap ends) take the area
    // of the nearest clean ones.
    Centerline          centerline;
    std::vector<double> far_shapes;
    for (std::size_t b = 0; b < tree.size(); ++b)
      {
        const Curve      &c = curves[tree[b].paths[0]];
        Branch            branch;
        std::vector<bool> clean;
        branch.id     = b;
        branch.parent = tree[b].parent;
        for (const int child : tree[b].children)
          branch.children.push_back(child);
        for (const auto &p : piece[b].lead)
          {
            branch.points.push_back(p);
            clean.push_back(false);
          }
        for (unsigned int i = piece[b].start; i <= piece[b].end; ++i)
          {
            branch.points.push_back(c.x[i]);
            clean.push_back(c.clean[i] && i > 0 && i + 1 < c.x.size());
          }
        for (const auto &p : piece[b].tail)
          {
            branch.points.push_back(p);
            clean.push_back(false);
          }
        if (piece[b].has_last)
          {
            branch.points.push_back(piece[b].last);
            clean.push_back(false);
          }
        // A bifurcation point may coincide with a path point.
        {
          std::vector<Point> kept;
          std::vector<bool>  kept_clean;
          for (std::size_t k = 0; k < branch.points.size(); ++k)
            if (kept.empty() ||
                branch.points[k].distance(kept.back()) > 1e-9 * c.h)
              {
                kept.push_back(branch.points[k]);
                kept_clean.push_back(clean[k]);
              }
          branch.points = kept;
          clean         = kept_clean;
        }
        AssertThrow(branch.points.size() >= 2,
                    dealii::ExcMessage(
                      "Centreline: branch " + std::to_string(b) +
                      " has no length (two bifurcations, or a bifurcation "
                      "and a cap, too close to separate)."));
        internal::compute_tangents(branch);
        const double start =
          branch.parent >= 0 ?
            centerline.branches[branch.parent].distance_from_inlet.back() :
            0.;
        std::vector<int> known;
        // The branch's junctions and the five radii around each (below).
        std::vector<std::pair<Point, double>> junctions;
        if (branch.parent >= 0)
          junctions.emplace_back(branch.points.front(),
                                 5. * sections.wall_distance(
                                        branch.points.front()));
        if (!branch.children.empty())
          junctions.emplace_back(branch.points.back(),
                                 5. * sections.wall_distance(
                                        branch.points.back()));
        for (std::size_t k = 0; k < branch.points.size(); ++k)
          {
            branch.arc_length.push_back(
              k == 0 ? 0. :
                       branch.arc_length.back() +
                         branch.points[k].distance(branch.points[k - 1]));
            branch.distance_from_inlet.push_back(start +
                                                 branch.arc_length.back());
            branch.radius.push_back(sections.wall_distance(branch.points[k]));
            const auto s = sections.cut(branch.points[k], branch.tangent[k]);
            branch.area.push_back(s.area);
            if (clean[k] && is_clean(s, branch.points[k], sections))
              known.push_back(k);
          }
        // Within five radii of a junction a section may take in part of
        // the other lumen (an acute branch's lumen starts inside its
        // parent's) and still look round: there a section may be no more
        // oval (area over inscribed circle) than the branch is elsewhere.
        {
          auto near_junction = [&](const int k) {
            for (const auto &[J, zone] : junctions)
              if (branch.points[k].distance(J) < zone)
                return true;
            return false;
          };
          auto shape = [&](const int k) {
            return branch.area[k] / (M_PI * std::pow(branch.radius[k], 2));
          };
          std::vector<double> far;
          for (const int k : known)
            if (!near_junction(k))
              far.push_back(shape(k));
          // A branch short enough to be all junction zone: the shapes of
          // the branches before it.
          if (far.empty())
            far = far_shapes;
          else
            far_shapes.insert(far_shapes.end(), far.begin(), far.end());
          double typical = 1.;
          if (!far.empty())
            {
              std::nth_element(far.begin(),
                               far.begin() + far.size() / 2,
                               far.end());
              typical = far[far.size() / 2];
            }
          known.erase(std::remove_if(known.begin(),
                                     known.end(),
                                     [&](const int k) {
                                       return near_junction(k) &&
                                              shape(k) > 1.05 * typical;
                                     }),
                      known.end());
        }
        for (std::size_t k = 0; k < branch.points.size(); ++k)
          if (known.empty())
            branch.area[k] = M_PI * std::pow(branch.radius[k], 2);
          else if (!std::binary_search(known.begin(), known.end(), int(k)))
            {
              const auto after =
                std::lower_bound(known.begin(), known.end(), int(k));
              if (after == known.begin())
                branch.area[k] = branch.area[*after];
              else if (after == known.end())
                branch.area[k] = branch.area[known.back()];
              else
                {
                  const int    a = *(after - 1), e = *after;
                  const double w = double(int(k) - a) / (e - a);
                  branch.area[k] =
                    (1. - w) * branch.area[a] + w * branch.area[e];
                }
            }
        branch.path = branch.distance_from_inlet;
        centerline.branches.push_back(branch);
      }

    if (report != nullptr)
      {
        report->inlet               = paths.inlet;
        report->outlets             = paths.outlets;
        report->bifurcations        = bifurcations;
        report->interpolated_points = interpolated;
        report->points              = 0;
        for (const auto &b : centerline.branches)
          report->points += b.points.size();
        report->seconds_paths    = seconds_paths;
        report->seconds_sections = timer.wall_time() - seconds_paths;
      }
    return centerline;
  }
} // namespace kessel::network
