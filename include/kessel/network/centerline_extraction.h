#ifndef KESSEL_NETWORK_CENTERLINE_EXTRACTION_H
#define KESSEL_NETWORK_CENTERLINE_EXTRACTION_H

#include <deal.II/base/point.h>

#include <kessel/network/centerline.h>
#include <kessel/network/mesh_sections.h>
#include <kessel/network/volume_mesh.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace kessel::network
{
  /// How kessel centerline traces a vessel (lengths in cm).
  struct CenterlineOptions
  {
    /// The inlet cap; empty: the cap whose name starts with "inlet" or
    /// "inflow", else the largest cap.
    std::string inlet;
    /// The paths' speed grows like d^p with the wall distance d, which
    /// keeps them on the medial axis.
    double medial_power = 2.;
    /// Distance between centreline points; 0: a tenth of the median wall
    /// distance along each path.
    double spacing = 0.;
    /// Passes that move every point to the centre of the largest
    /// inscribed sphere in its normal plane (at least 1).
    unsigned int recentring_passes = 2;
    /// On a ridge of the wall distance (a section that is not round) the
    /// points move, within their normal planes, to the shortest line in
    /// the sense of VMTK's (least integral of ds / R), among the positions
    /// whose wall distance is within this fraction of the centred one
    /// (0: no ridge pass).
    double ridge_tolerance = 0.02;
  };

  /// What the extraction did, for the log and the tests.
  struct CenterlineReport
  {
    std::string                   inlet;
    std::vector<std::string>      outlets;
    std::vector<dealii::Point<3>> bifurcations;
    unsigned int                  points = 0;
    /// Points without an inscribed-sphere centre of their own (junctions,
    /// near caps), placed by Hermite interpolation between centred ones.
    unsigned int interpolated_points = 0;
    double       seconds_paths       = 0.;
    double       seconds_sections    = 0.;
  };

  /**
   * The centreline of the vessel meshed by @p mesh (tetrahedra, faces
   * typed wall or cap), in the layout of read_centerline():
   * 1. the exact distance d to the wall at every vertex;
   * 2. the shortest paths from the inlet cap's centre to every outlet
   *    cap's centre over the mesh edges, an edge costing length / d^p
   *    (a discrete geodesic whose speed favours the medial axis); they
   *    form a tree, and where they part is a bifurcation;
   * 3. each path smoothed and resampled, then every point moved to the
   *    centre of the largest inscribed sphere in its normal plane (the
   *    medial axis, as VMTK's), points where that has no interior maximum
   *    (junctions) or near a cap interpolated between centred ones;
   * 4. the bifurcation point where the daughter's axis meets the parent
   *    path, the branches cut there and numbered in flow order, with arc
   *    length, section area, radius (distance to the wall) and tangent.
   * Throws naming the face for a missing inlet and unreachable outlets.
   */
  Centerline
  compute_centerline(const VolumeMesh        &mesh,
                     const CenterlineOptions &options = {},
                     CenterlineReport        *report  = nullptr);

  namespace internal
  {
    /// Inlet-to-outlet vertex paths of compute_centerline() (step 2).
    struct MedialPaths
    {
      std::vector<double>                    wall_distance;
      std::vector<std::vector<unsigned int>> paths;
      std::string                            inlet;
      std::vector<std::string>               outlets;
      /// Cap centroids and unit normals (out of the model), inlet first.
      std::vector<dealii::Point<3>>     cap_centroid;
      std::vector<dealii::Tensor<1, 3>> cap_normal;
    };

    MedialPaths
    medial_paths(const VolumeMesh        &mesh,
                 const MeshSections      &sections,
                 const CenterlineOptions &options);

    using Point  = dealii::Point<3>;
    using Vector = dealii::Tensor<1, 3>;

    /// One inlet-to-outlet path, centred.
    struct Curve
    {
      std::vector<Point>  x;
      std::vector<Vector> t;
      /// True where the point is the centroid of a clean cross-section.
      std::vector<bool> clean;
      /// Arc length of each path vertex along the smoothed path, and the
      /// point spacing: vertex k lies near point node_arc[k] / h.
      std::vector<double> node_arc;
      double              h = 0.;

      unsigned int
      index_of_node(const unsigned int k) const
      {
        return std::min<unsigned int>(std::lround(node_arc[k] / h),
                                      x.size() - 1);
      }
    };


    Vector
    unit(const Vector &v);

    /// Angle between two directions (rad).
    double
    angle(const Vector &a, const Vector &b);

    /// Tangents by central differences over @p m points on either side:
    /// over half a radius (m = 5) the jitter of single points does not
    /// tilt the planes in which the points are centred.
    void
    central_tangents(Curve &c, std::size_t m = 1);

    /// Cubic Hermite point between (a, ta) and (b, tb) at s in [0, 1].
    Point
    hermite(const Point  &a,
            const Vector &ta,
            const Point  &b,
            const Vector &tb,
            double        s);

    /// Whether @p s is a clean cross-section of a tube around its centroid
    /// (not a cut through a junction, nor one truncated by a cap).
    bool
    is_clean(const MeshSections::Section &s,
             const Point                 &p,
             const MeshSections          &sections);

    /// The path @p nodes (step 3) from cap centroid @p start to @p end,
    /// smoothed, resampled and centred; @p interpolated counts the points
    /// placed between clean ones.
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
                 unsigned int                    &interpolated);

  } // namespace internal
} // namespace kessel::network

#endif
