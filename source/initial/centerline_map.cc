#include <deal.II/base/exceptions.h>
#include <deal.II/numerics/rtree.h>

#include <kessel/initial/centerline_map.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace kessel::initial
{
  namespace bgi = boost::geometry::index;

  NodeGraph
  node_graph(const network::VolumeMesh &mesh)
  {
    const unsigned int n = mesh.points.size();
    const unsigned int v = mesh.vertices_per_cell;
    NodeGraph          graph;
    graph.offsets.assign(n + 1, 0);
    for (const unsigned int i : mesh.cells)
      graph.offsets[i + 1] += v - 1;
    for (unsigned int i = 0; i < n; ++i)
      graph.offsets[i + 1] += graph.offsets[i];
    graph.neighbours.resize(graph.offsets[n]);
    std::vector<unsigned int> fill(graph.offsets.begin(),
                                   graph.offsets.end() - 1);
    for (unsigned int c = 0; c < mesh.n_cells(); ++c)
      for (unsigned int a = 0; a < v; ++a)
        for (unsigned int b = 0; b < v; ++b)
          if (a != b)
            {
              const unsigned int i        = mesh.cells[v * c + a];
              graph.neighbours[fill[i]++] = mesh.cells[v * c + b];
            }
    // Sort and remove duplicates row by row, compacting in place.
    unsigned int out = 0;
    for (unsigned int i = 0; i < n; ++i)
      {
        const auto begin = graph.neighbours.begin() + graph.offsets[i];
        const auto end   = graph.neighbours.begin() + graph.offsets[i + 1];
        std::sort(begin, end);
        const auto last  = std::unique(begin, end);
        const auto count = last - begin;
        graph.offsets[i] = out;
        std::copy(begin, last, graph.neighbours.begin() + out);
        out += count;
      }
    graph.offsets[n] = out;
    graph.neighbours.resize(out);
    return graph;
  }



  CenterlineMap
  map_centerline(const network::VolumeMesh &mesh,
                 const network::Centerline &centerline)
  {
    const unsigned int n = mesh.points.size();
    AssertThrow(n > 0 && !centerline.branches.empty(),
                dealii::ExcMessage("The 1D-to-3D map needs a mesh and a "
                                   "centreline."));
    CenterlineMap map;
    for (unsigned int b = 0; b < centerline.branches.size(); ++b)
      {
        map.point_offset.push_back(map.branch_of.size());
        for (unsigned int i = 0; i < centerline.branches[b].points.size(); ++i)
          {
            map.branch_of.push_back(b);
            map.sample_of.push_back(i);
          }
      }
    const unsigned int n_points = map.n_points();
    const auto         x_of     = [&](const unsigned int g) {
      return centerline.branches[map.branch_of[g]].points[map.sample_of[g]];
    };
    const auto tangent_of = [&](const unsigned int g) {
      return centerline.branches[map.branch_of[g]].tangent[map.sample_of[g]];
    };

    // Side branches do not claim their parent's lumen.
    map.active.assign(n_points, true);
    for (unsigned int b = 0; b < centerline.branches.size(); ++b)
      {
        const auto &branch = centerline.branches[b];
        if (branch.parent < 0)
          continue;
        const auto  &parent   = centerline.branches[branch.parent];
        const double r_parent = parent.radius.back();
        if (branch.radius.front() >= 0.8 * r_parent)
          continue;
        for (unsigned int i = 0; i < branch.points.size(); ++i)
          if (branch.points[i].distance(branch.points.front()) < r_parent)
            map.active[map.point_offset[b] + i] = false;
      }

    // Lumped nodal volumes and wall nodes.
    map.volume.assign(n, 0.);
    for (unsigned int c = 0; c < mesh.n_cells(); ++c)
      {
        const double v = network::cell_volume(mesh, c) / mesh.vertices_per_cell;
        for (unsigned int a = 0; a < mesh.vertices_per_cell; ++a)
          map.volume[mesh.cells[mesh.vertices_per_cell * c + a]] += v;
      }
    map.wall.assign(n, false);
    for (unsigned int f = 0; f < mesh.n_boundary_faces(); ++f)
      {
        const auto info = mesh.faces.find(mesh.boundary_face_id[f]);
        if (info != mesh.faces.end() &&
            info->second.type == network::FaceType::wall)
          for (unsigned int a = 0; a < mesh.vertices_per_face; ++a)
            map.wall[mesh.boundary_faces[mesh.vertices_per_face * f + a]] =
              true;
      }

    // Seeds: the node nearest to each active point (the nearer point wins
    // a node claimed twice).
    constexpr unsigned int none = std::numeric_limits<unsigned int>::max();
    map.point.assign(n, none);
    std::vector<double> seed_distance(n, std::numeric_limits<double>::max());
    {
      std::vector<std::pair<dealii::Point<3>, unsigned int>> nodes;
      nodes.reserve(n);
      for (unsigned int i = 0; i < n; ++i)
        nodes.emplace_back(mesh.points[i], i);
      const bgi::rtree<std::pair<dealii::Point<3>, unsigned int>,
                       bgi::linear<16>>
        tree(nodes.begin(), nodes.end());
      std::vector<std::pair<dealii::Point<3>, unsigned int>> hit;
      for (unsigned int g = 0; g < n_points; ++g)
        if (map.active[g])
          {
            hit.clear();
            tree.query(bgi::nearest(x_of(g), 1), std::back_inserter(hit));
            const unsigned int i = hit.front().second;
            const double       d = mesh.points[i].distance(x_of(g));
            if (d < seed_distance[i])
              {
                seed_distance[i] = d;
                map.point[i]     = g;
              }
          }
    }
    std::vector<unsigned int> layer;
    for (unsigned int i = 0; i < n; ++i)
      if (map.point[i] != none)
        layer.push_back(i);
    map.n_seeds = layer.size();

    // Region growing: a node of the next layer takes the point of its
    // nearest neighbour in the current layer; the layer is marked only
    // once complete, so that nodes of the same layer never feed each other.
    map.graph                       = node_graph(mesh);
    const NodeGraph          &graph = map.graph;
    std::vector<unsigned int> in_layer(n, none);
    for (const unsigned int i : layer)
      in_layer[i] = 0;
    std::vector<unsigned int> next;
    std::vector<double>       best(n, std::numeric_limits<double>::max());
    while (!layer.empty())
      {
        next.clear();
        for (const unsigned int i : layer)
          for (unsigned int k = graph.offsets[i]; k < graph.offsets[i + 1]; ++k)
            {
              const unsigned int j = graph.neighbours[k];
              if (in_layer[j] != none && in_layer[j] <= map.n_layers)
                continue;
              if (in_layer[j] == none)
                {
                  in_layer[j] = map.n_layers + 1;
                  next.push_back(j);
                }
              const double d = mesh.points[j].distance(mesh.points[i]);
              if (d < best[j])
                {
                  best[j]      = d;
                  map.point[j] = map.point[i];
                }
            }
        ++map.n_layers;
        layer.swap(next);
      }
    --map.n_layers;
    for (unsigned int i = 0; i < n; ++i)
      AssertThrow(map.point[i] != none,
                  dealii::ExcMessage(
                    "The 1D-to-3D map: mesh node " + std::to_string(i) +
                    " is not connected to any node near the centreline."));

    // The growth fixes the branch (the topology); within it, move each
    // node's point along the branch to the nearest active sample, so that
    // a point's nodes form a thin section instead of a layered staircase.
    for (unsigned int i = 0; i < n; ++i)
      {
        unsigned int g = map.point[i];
        const auto   o = map.point_offset[map.branch_of[g]];
        const auto   m = centerline.branches[map.branch_of[g]].points.size();
        for (bool moved = true; moved;)
          {
            moved           = false;
            const double d0 = mesh.points[i].distance(x_of(g));
            for (const int step : {-1, 1})
              {
                const long k = static_cast<long>(g) + step;
                if (k >= static_cast<long>(o) && k < static_cast<long>(o + m) &&
                    map.active[k] && mesh.points[i].distance(x_of(k)) < d0)
                  {
                    g     = k;
                    moved = true;
                    break;
                  }
              }
          }
        map.point[i] = g;
      }

    // Junctions: the fronts of the parent and its children meet somewhere
    // in the junction; there the nearest active point of those branches
    // decides (within two parent radii of the junction point, where no
    // other vessel can be nearer).
    for (unsigned int b = 0; b < centerline.branches.size(); ++b)
      {
        const auto &parent = centerline.branches[b];
        if (parent.children.empty())
          continue;
        const dealii::Point<3>    junction = parent.points.back();
        const double              zone     = 2. * parent.radius.back();
        std::vector<unsigned int> family{b}, candidates;
        for (const int c : parent.children)
          family.push_back(c);
        for (const unsigned int f : family)
          for (unsigned int i = 0; i < centerline.branches[f].points.size();
               ++i)
            {
              const unsigned int g = map.point_offset[f] + i;
              if (map.active[g] && x_of(g).distance(junction) < 2. * zone)
                candidates.push_back(g);
            }
        for (unsigned int i = 0; i < n; ++i)
          if (mesh.points[i].distance(junction) < zone &&
              std::find(family.begin(),
                        family.end(),
                        map.branch_of[map.point[i]]) != family.end())
            {
              double d = std::numeric_limits<double>::max();
              for (const unsigned int g : candidates)
                if (mesh.points[i].distance(x_of(g)) < d)
                  {
                    d            = mesh.points[i].distance(x_of(g));
                    map.point[i] = g;
                  }
            }
      }

    // Distance to the tangent line; its largest value per point.
    map.distance.resize(n);
    std::vector<double> largest(n_points, 0.);
    for (unsigned int i = 0; i < n; ++i)
      {
        const unsigned int         g = map.point[i];
        const dealii::Tensor<1, 3> t = tangent_of(g);
        const dealii::Tensor<1, 3> e = mesh.points[i] - x_of(g);
        map.distance[i]              = (e - (e * t) * t).norm();
        largest[g]                   = std::max(largest[g], map.distance[i]);
      }
    // Section radius: the largest distance within one radius along the
    // branch (a point's own nodes are a thin, noisy slab).
    std::vector<double> section_radius(n_points, 0.);
    for (unsigned int b = 0; b < centerline.branches.size(); ++b)
      {
        const auto        &branch = centerline.branches[b];
        const unsigned int o      = map.point_offset[b];
        for (unsigned int i = 0; i < branch.points.size(); ++i)
          {
            const double w = branch.radius[i];
            for (unsigned int j = i;
                 j < branch.points.size() &&
                 branch.arc_length[j] - branch.arc_length[i] <= w;
                 ++j)
              section_radius[o + i] =
                std::max(section_radius[o + i], largest[o + j]);
            for (int j = i;
                 j >= 0 && branch.arc_length[i] - branch.arc_length[j] <= w;
                 --j)
              section_radius[o + i] =
                std::max(section_radius[o + i], largest[o + j]);
          }
      }
    map.radial.resize(n);
    for (unsigned int i = 0; i < n; ++i)
      {
        const double R = section_radius[map.point[i]];
        map.radial[i] =
          map.wall[i] || R <= 0. ? 1. : std::min(1., map.distance[i] / R);
      }
    return map;
  }
} // namespace kessel::initial
