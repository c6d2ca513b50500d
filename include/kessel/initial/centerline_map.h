#ifndef KESSEL_INITIAL_CENTERLINE_MAP_H
#define KESSEL_INITIAL_CENTERLINE_MAP_H

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <kessel/network/centerline.h>
#include <kessel/network/volume_mesh.h>

#include <string>
#include <vector>

namespace kessel::initial
{
  /// The nodes sharing a cell with each node (compressed rows).
  struct NodeGraph
  {
    std::vector<unsigned int> offsets, neighbours;
  };

  /**
   * Which centreline point every node of a volume mesh belongs to, and where
   * it sits in that point's section (Pfaller et al. 2021, Algorithm 1).
   *
   * Centreline points are numbered branch by branch: point g of branch b,
   * sample i is g = point_offset[b] + i.
   */
  struct CenterlineMap
  {
    /// Per mesh node: its centreline point, its distance to the line
    /// through that point along the tangent (cm), its normalised radial
    /// coordinate in [0, 1] (1 on the wall) and its lumped volume (cm^3).
    std::vector<unsigned int> point;
    std::vector<double>       distance, radial, volume;
    std::vector<bool>         wall;
    /// Per centreline point: branch and sample; and whether the point may
    /// own nodes (points of a thinner child branch inside its parent's
    /// lumen do not).
    std::vector<unsigned int> point_offset, branch_of, sample_of;
    std::vector<bool>         active;
    /// The node graph the growth ran on (mapped_fields() blends on it).
    NodeGraph graph;
    /// Region growing statistics.
    unsigned int n_seeds = 0, n_layers = 0;

    unsigned int
    n_points() const
    {
      return branch_of.size();
    }
  };

  /**
   * The map of @p mesh onto @p centerline: the seeds are the nodes nearest
   * to each active centreline point (an R-tree of the nodes); then layer by
   * layer through the cell connectivity, a node of a new layer takes the
   * centreline point of its nearest neighbour in the previous layer. O(N)
   * in the nodes apart from the seed search. The growth decides the branch
   * of each node; within its branch, the node then moves to the nearest
   * sample (a local search from the grown point), which removes the
   * layer-by-layer drift of the paper's assignment along the axis.
   *
   * A child branch's points within its parent's end radius of the junction
   * are inactive when the child is thinner than 0.8 of the parent (a side
   * branch starting on the parent's axis), so that the parent's lumen stays
   * with the parent; a continuation of the parent keeps them. The radial
   * coordinate is the distance to the tangent line over the largest such
   * distance among the nodes of the points within one radius along the
   * branch; wall nodes have r = 1.
   */
  CenterlineMap
  map_centerline(const network::VolumeMesh &mesh,
                 const network::Centerline &centerline);

  NodeGraph
  node_graph(const network::VolumeMesh &mesh);
} // namespace kessel::initial

#endif
