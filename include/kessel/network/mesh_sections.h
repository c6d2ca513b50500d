#ifndef KESSEL_NETWORK_MESH_SECTIONS_H
#define KESSEL_NETWORK_MESH_SECTIONS_H

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <kessel/network/volume_mesh.h>

#include <array>
#include <memory>
#include <vector>

namespace kessel::network
{
  /**
   * Plane sections and wall distances of a tetrahedral vessel mesh, the
   * geometric queries of the centreline extraction. A section is the
   * connected piece of the plane's cut through the lumen that contains the
   * query point, grown from the tetrahedron that holds it across shared
   * faces, so that a plane which also cuts a distant part of a curved
   * vessel sees only the vessel around the point. Wall distances are to
   * the wall triangles, caps excluded so that the radius does not drop
   * near a cap: exact (a Boost R-tree of the triangles) or from the
   * triangles around the nearest wall vertex (cheaper at a vessel's
   * centre).
   */
  class MeshSections
  {
  public:
    /// Throws unless @p mesh is made of tetrahedra and has wall faces.
    explicit MeshSections(const VolumeMesh &mesh);
    ~MeshSections();

    struct Section
    {
      /// False if the point is outside the mesh.
      bool             found = false;
      double           area  = 0.;
      dealii::Point<3> centroid;
      /// Largest distance of the section's boundary from the query point.
      double extent = 0.;
    };

    /// The section through @p p with unit normal @p normal.
    Section
    cut(const dealii::Point<3> &p, const dealii::Tensor<1, 3> &normal) const;

    /**
     * The centre of the largest sphere inside the wall whose centre lies in
     * the plane through @p p with normal @p normal, searched within the
     * wall distance of @p p (where the lines through the nearest wall
     * points meet, then a compass search).
     * This is the medial axis VMTK's centrelines follow, and unlike a
     * section's centroid it is not pulled into a branch whose ostium the
     * plane cuts. The flag is false if the best point lies on the edge of
     * the search disc: the distance still grows there (a junction).
     */
    std::pair<dealii::Point<3>, bool>
    inscribed_centre(const dealii::Point<3>     &p,
                     const dealii::Tensor<1, 3> &normal) const;

    /// The nearest point of the wall and its distance from @p p (cm).
    std::pair<dealii::Point<3>, double>
    closest_wall_point(const dealii::Point<3> &p) const;

    /// The nearest wall vertex and its distance: the wall distance to
    /// within h^2 / (6 d) for edges h, far cheaper at a vessel's centre
    /// (where every triangle of the ring is nearly as close).
    std::pair<dealii::Point<3>, double>
    nearest_wall_vertex(const dealii::Point<3> &p) const;

    /// Each vertex's distance to the nearest wall vertex: within an edge of
    /// the wall distance, and much cheaper, for the path weights.
    std::vector<double>
    vertex_wall_distances() const;

    /// Distance from @p p to the nearest wall triangle (cm).
    double
    wall_distance(const dealii::Point<3> &p) const;

    const std::vector<dealii::Point<3>> &
    points() const
    {
      return vertices;
    }

    const std::vector<std::array<unsigned int, 4>> &
    tetrahedra() const
    {
      return tets;
    }

  private:
    std::vector<dealii::Point<3>>            vertices;
    std::vector<std::array<unsigned int, 4>> tets;
    /// Neighbour across the face opposite vertex f: neighbours[4 t + f]
    /// (-1 on the boundary).
    std::vector<int> neighbours;
    /// Visit marks of the section growth (per tetrahedron).
    mutable std::vector<unsigned int> stamp;
    mutable unsigned int              current_stamp = 0;

    struct Locators;
    std::unique_ptr<Locators> locators;
  };
} // namespace kessel::network

#endif
