// Step 3 of the centreline extraction (centerline_extraction.h): one
// inlet-to-outlet vertex path smoothed, resampled and centred on the
// largest inscribed spheres of its normal planes.

#include <deal.II/base/exceptions.h>

#include <kessel/network/centerline_extraction.h>

#include <algorithm>
#include <cmath>

namespace kessel::network::internal
{
  using Point  = dealii::Point<3>;
  using Vector = dealii::Tensor<1, 3>;

  Vector
  unit(const Vector &v)
  {
    const double n = v.norm();
    return n > 0. ? v / n : v;
  }

  double
  angle(const Vector &a, const Vector &b)
  {
    return std::acos(std::clamp(unit(a) * unit(b), -1., 1.));
  }

  /// Tangents by central differences over @p m points on either side:
  /// over half a radius (m = 5) the jitter of single points does not
  /// tilt the planes in which the points are centred.
  void
  central_tangents(Curve &c, const std::size_t m)
  {
    const std::size_t n = c.x.size();
    c.t.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      c.t[i] = unit(c.x[std::min(i + m, n - 1)] - c.x[i > m ? i - m : 0]);
  }

  /// Cubic Hermite point between (a, ta) and (b, tb) at s in [0, 1].
  Point
  hermite(const Point  &a,
          const Vector &ta,
          const Point  &b,
          const Vector &tb,
          const double  s)
  {
    const double chord = a.distance(b);
    const double s2 = s * s, s3 = s2 * s;
    return Point((2 * s3 - 3 * s2 + 1) * a + (s3 - 2 * s2 + s) * chord * ta +
                 (-2 * s3 + 3 * s2) * b + (s3 - s2) * chord * tb);
  }

  /// Whether @p s is a cross-section of a tube around its centroid:
  /// its equivalent radius near the centroid's wall distance (not a cut
  /// through a junction, which is larger, nor one truncated by a cap),
  /// and not reaching far out.
  bool
  is_clean(const MeshSections::Section &s,
           const Point                 &p,
           const MeshSections          &sections)
  {
    if (!s.found || s.area <= 0.)
      return false;
    const double r  = std::sqrt(s.area / M_PI);
    const double dc = sections.wall_distance(s.centroid);
    return r > 0.7 * dc && r < 1.6 * dc && s.extent < 2.5 * r &&
           s.centroid.distance(p) < r;
  }

  Curve
  centred_path(const std::vector<unsigned int> &nodes,
               const VolumeMesh                &mesh,
               const std::vector<double>       &d,
               const MeshSections              &sections,
               const Point                     &start,
               const Vector                    &start_normal,
               const Point                     &end,
               const Vector                    &end_normal,
               const CenterlineOptions         &options,
               unsigned int                    &interpolated)
  {
    // The vertex path from cap centroid to cap centroid, smoothed over
    // half the local wall distance (it zigzags along mesh edges).
    const std::size_t  m = nodes.size();
    std::vector<Point> q(m);
    for (std::size_t k = 0; k < m; ++k)
      q[k] = mesh.points[nodes[k]];
    q.front() = start;
    q.back()  = end;
    std::vector<double> a(m, 0.);
    for (std::size_t k = 1; k < m; ++k)
      a[k] = a[k - 1] + q[k].distance(q[k - 1]);
    std::vector<Point> smooth(q);
    for (std::size_t k = 1; k + 1 < m; ++k)
      {
        const double sigma = std::max(0.5 * d[nodes[k]], 1e-12);
        Vector       sum;
        double       weights = 0.;
        for (std::size_t l = k; l-- > 0 && a[k] - a[l] < 2 * sigma;)
          {
            const double w =
              std::exp(-0.5 * std::pow((a[k] - a[l]) / sigma, 2));
            sum += w * q[l];
            weights += w;
          }
        for (std::size_t l = k; l < m && a[l] - a[k] < 2 * sigma; ++l)
          {
            const double w =
              std::exp(-0.5 * std::pow((a[l] - a[k]) / sigma, 2));
            sum += w * q[l];
            weights += w;
          }
        smooth[k] = Point(sum / weights);
      }

    Curve curve;
    curve.node_arc.assign(m, 0.);
    for (std::size_t k = 1; k < m; ++k)
      curve.node_arc[k] =
        curve.node_arc[k - 1] + smooth[k].distance(smooth[k - 1]);
    const double length = curve.node_arc.back();
    double       h      = options.spacing;
    if (h <= 0.)
      {
        std::vector<double> dn;
        for (const unsigned int v : nodes)
          dn.push_back(d[v]);
        std::nth_element(dn.begin(), dn.begin() + dn.size() / 2, dn.end());
        h = 0.1 * dn[dn.size() / 2];
      }
    const unsigned int n = std::max<unsigned int>(2, std::ceil(length / h));
    curve.h              = length / n;
    for (unsigned int i = 0, k = 0; i <= n; ++i)
      {
        const double s = std::min(i * curve.h, length);
        while (k + 2 < m && curve.node_arc[k + 1] < s)
          ++k;
        const double span = curve.node_arc[k + 1] - curve.node_arc[k];
        const double w    = span > 0. ? (s - curve.node_arc[k]) / span : 0.;
        curve.x.push_back(smooth[k] + w * (smooth[k + 1] - smooth[k]));
      }

    // Every point to the centroid of its normal section.
    curve.clean.assign(n + 1, false);
    // Within a cap's radius of the ends a normal plane may cut the cap
    // (it is rarely square to the vessel): interpolated like a junction.
    curve.clean.front() = curve.clean.back() = true;
    const double start_zone                  = sections.wall_distance(start);
    const double end_zone                    = sections.wall_distance(end);
    for (unsigned int pass = 0; pass < options.recentring_passes; ++pass)
      {
        central_tangents(curve, 5);
        for (unsigned int i = 1; i < n; ++i)
          if (i * curve.h < start_zone || (n - i) * curve.h < end_zone)
            curve.clean[i] = false;
          else
            {
              const auto [centre, inside] =
                sections.inscribed_centre(curve.x[i], curve.t[i]);
              if (inside)
                curve.x[i] = centre;
              // Where a branch leaves, the normal plane cuts both lumens
              // and the largest inscribed sphere sits between the axes
              // (over several radii for an acute branch): such a merged
              // section, much larger than its inscribed circle, is a
              // junction point, interpolated. (A point left on the wall,
              // as on a mesh two cells across whose paths run along wall
              // vertices, has no inscribed circle to compare with.)
              curve.clean[i] = inside;
              if (inside && pass + 1 == options.recentring_passes)
                {
                  const auto   cut = sections.cut(curve.x[i], curve.t[i]);
                  const double d =
                    sections.nearest_wall_vertex(curve.x[i]).second;
                  const double r = std::sqrt(cut.area / M_PI);
                  curve.clean[i] = !(cut.found && r > 1.4 * d && r < 10. * d);
                }
            }
      }

    // The rest between clean neighbours, the caps' normals at the ends.
    central_tangents(curve);
    curve.t.front() =
      start_normal * (start_normal * curve.t.front() < 0 ? -1. : 1.);
    curve.t.back() = end_normal * (end_normal * curve.t.back() < 0 ? -1. : 1.);
    auto one_sided = [&](const unsigned int i, const int direction) {
      if (i == 0 || i == n)
        return curve.t[i];
      const unsigned int j = i + direction;
      return curve.clean[j] ? unit(direction > 0 ? curve.x[j] - curve.x[i] :
                                                   curve.x[i] - curve.x[j]) :
                              curve.t[i];
    };
    for (unsigned int i = 1; i < n; ++i)
      if (!curve.clean[i])
        {
          unsigned int b = i;
          while (!curve.clean[b])
            ++b;
          const unsigned int a  = i - 1;
          const Vector       ta = one_sided(a, -1), tb = one_sided(b, 1);
          for (unsigned int k = i; k < b; ++k)
            curve.x[k] =
              hermite(curve.x[a], ta, curve.x[b], tb, double(k - a) / (b - a));
          interpolated += b - i;
          i = b;
        }

    // Where the section is not round the largest inscribed sphere is not
    // unique: every point of the ridge of the wall distance R is medial.
    // VMTK's line, the path of least integral of ds / R over the medial
    // set, takes the shortest of them, on the inside of a bend; here each
    // clean point moves within its normal plane to lower its share of
    // that integral, keeping within ridge_tolerance of its centred R (on
    // a round section that allows a small fraction of the radius, which
    // the integral takes only at bends tighter than twice the radius).
    if (options.ridge_tolerance > 0.)
      {
        std::vector<double> R(n + 1);
        for (unsigned int i = 0; i <= n; ++i)
          R[i] = sections.nearest_wall_vertex(curve.x[i]).second;
        const std::vector<double> centred = R;
        for (unsigned int pass = 0; pass < 3; ++pass)
          for (unsigned int i = 1; i < n; ++i)
            {
              if (!curve.clean[i] || i * curve.h < start_zone ||
                  (n - i) * curve.h < end_zone || R[i] <= 0.)
                continue;
              const auto cost = [&](const Point &y, const double r) {
                return y.distance(curve.x[i - 1]) * (1. / R[i - 1] + 1. / r) +
                       y.distance(curve.x[i + 1]) * (1. / r + 1. / R[i + 1]);
              };
              const Vector &t    = curve.t[i];
              const Vector  a    = std::abs(t[0]) < 0.9 ? Vector({1., 0., 0.}) :
                                                          Vector({0., 1., 0.});
              const Vector  e1   = unit(a - (a * t) * t);
              const Vector  e2   = dealii::cross_product_3d(t, e1);
              double        best = cost(curve.x[i], R[i]);
              for (double step = 0.05 * centred[i]; step > 2e-3 * centred[i];)
                {
                  bool moved = false;
                  for (unsigned int k = 0; k < 8 && !moved; ++k)
                    {
                      const double phi = k * M_PI / 4.;
                      const Point  y = curve.x[i] + step * (std::cos(phi) * e1 +
                                                           std::sin(phi) * e2);
                      const double r = sections.nearest_wall_vertex(y).second;
                      if (r < (1. - options.ridge_tolerance) * centred[i])
                        continue;
                      const double c = cost(y, r);
                      if (c < best)
                        {
                          best       = c;
                          curve.x[i] = y;
                          R[i]       = r;
                          moved      = true;
                        }
                    }
                  if (!moved)
                    step *= 0.5;
                }
            }
      }

    // The centres carry the jitter of the wall's triangles (a hundredth
    // of a radius on a segmented surface, at points a tenth of a radius
    // apart: 4 % more length). Smoothed over a quarter radius, which
    // moves a bend of radius R by r^2 / (32 R).
    std::vector<Point> smoothed(curve.x);
    for (unsigned int i = 1; i < n; ++i)
      {
        const double sigma =
          std::max(0.25 * sections.nearest_wall_vertex(curve.x[i]).second,
                   0.5 * curve.h);
        const int w = std::ceil(2 * sigma / curve.h);
        Vector    sum;
        double    weights = 0.;
        for (int k = std::max<int>(0, i - w); k <= std::min<int>(n, i + w); ++k)
          {
            const double g =
              std::exp(-0.5 * std::pow((k - double(i)) * curve.h / sigma, 2));
            sum += g * curve.x[k];
            weights += g;
          }
        smoothed[i] = Point(sum / weights);
      }
    curve.x = smoothed;
    central_tangents(curve);
    return curve;
  }

} // namespace kessel::network::internal
