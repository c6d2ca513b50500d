// Step 2 of the centreline extraction (centerline_extraction.h): shortest
// paths through the lumen from the inlet cap's centre to every outlet cap's
// centre, the edge cost favouring the medial axis.

#include <deal.II/base/exceptions.h>

#include <kessel/network/centerline_extraction.h>

#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

namespace kessel::network::internal
{
  namespace
  {
    bool
    starts_with(const std::string &name, const std::string &prefix)
    {
      std::string lower = name;
      std::transform(lower.begin(), lower.end(), lower.begin(), [](char c) {
        return std::tolower(static_cast<unsigned char>(c));
      });
      return lower.rfind(prefix, 0) == 0;
    }
  } // namespace


  MedialPaths
  medial_paths(const VolumeMesh        &mesh,
               const MeshSections      &sections,
               const CenterlineOptions &options)
  {
    MedialPaths result;
    const auto &points   = mesh.points;
    result.wall_distance = sections.vertex_wall_distances();
    const auto &d        = result.wall_distance;

    // The caps, the inlet first.
    const auto geometry = mesh.boundary_surface().face_geometry();
    std::vector<unsigned int> caps;
    std::string               names;
    for (const auto &[id, info] : mesh.faces)
      if (info.type == FaceType::cap && geometry.count(id))
        {
          caps.push_back(id);
          names += (names.empty() ? "" : ", ") + info.name;
        }
    AssertThrow(caps.size() >= 2,
                dealii::ExcMessage(
                  "Centreline: the mesh needs an inlet and at least one "
                  "outlet cap; its caps are: " +
                  (names.empty() ? std::string("none") : names) +
                  ". Name the faces (a .mdl or `id name cap` table)."));
    auto inlet = caps.end();
    if (!options.inlet.empty())
      {
        inlet = std::find_if(caps.begin(), caps.end(), [&](unsigned int id) {
          return mesh.faces.at(id).name == options.inlet;
        });
        AssertThrow(inlet != caps.end(),
                    dealii::ExcMessage("Centreline: no inlet cap '" +
                                       options.inlet +
                                       "'; the caps are: " + names + "."));
      }
    else
      {
        inlet = std::find_if(caps.begin(), caps.end(), [&](unsigned int id) {
          return starts_with(mesh.faces.at(id).name, "inlet") ||
                 starts_with(mesh.faces.at(id).name, "inflow");
        });
        if (inlet == caps.end())
          inlet =
            std::max_element(caps.begin(),
                             caps.end(),
                             [&](unsigned int a, unsigned int b) {
                               return geometry.at(a).area < geometry.at(b).area;
                             });
      }
    std::iter_swap(caps.begin(), inlet);

    // Each cap's centre vertex: the one farthest from the wall, on the cap
    // or (a cap without interior vertices) in the volume next to it.
    std::vector<std::vector<unsigned int>> cap_vertices(caps.size());
    for (unsigned int f = 0; f < mesh.n_boundary_faces(); ++f)
      for (std::size_t c = 0; c < caps.size(); ++c)
        if (mesh.boundary_face_id[f] == caps[c])
          for (unsigned int v = 0; v < mesh.vertices_per_face; ++v)
            cap_vertices[c].push_back(
              mesh.boundary_faces[mesh.vertices_per_face * f + v]);
    std::vector<unsigned int> centre(caps.size());
    for (std::size_t c = 0; c < caps.size(); ++c)
      {
        const auto  &g      = geometry.at(caps[c]);
        const double radius = std::sqrt(g.area / M_PI);
        centre[c]           = *std::max_element(cap_vertices[c].begin(),
                                      cap_vertices[c].end(),
                                      [&](unsigned int a, unsigned int b) {
                                        return d[a] < d[b];
                                      });
        if (d[centre[c]] < 0.3 * radius)
          {
            double best = -1.;
            for (std::size_t i = 0; i < points.size(); ++i)
              if (points[i].distance(g.centroid) < radius && d[i] > best)
                {
                  best      = d[i];
                  centre[c] = i;
                }
          }
        result.cap_centroid.push_back(g.centroid);
        result.cap_normal.push_back(g.normal / g.normal.norm());
        if (c == 0)
          result.inlet = mesh.faces.at(caps[c]).name;
        else
          result.outlets.push_back(mesh.faces.at(caps[c]).name);
      }

    for (std::size_t c = 0; c < caps.size(); ++c)
      for (std::size_t e = 0; e < c; ++e)
        AssertThrow(centre[c] != centre[e],
                    dealii::ExcMessage(
                      "Centreline: the caps '" + mesh.faces.at(caps[e]).name +
                      "' and '" + mesh.faces.at(caps[c]).name +
                      "' have the same centre vertex: the mesh is too coarse "
                      "at them."));

    // The edge graph, an edge costing length / d^p.
    std::vector<std::pair<unsigned int, unsigned int>> edges;
    edges.reserve(12 * mesh.n_cells());
    for (const auto &t : sections.tetrahedra())
      for (unsigned int i = 0; i < 4; ++i)
        for (unsigned int j = 0; j < 4; ++j)
          if (i != j)
            edges.emplace_back(t[i], t[j]);
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    const double        d_max = *std::max_element(d.begin(), d.end());
    std::vector<double> weight(edges.size());
    for (std::size_t e = 0; e < edges.size(); ++e)
      {
        const auto [a, b] = edges[e];
        weight[e] =
          points[a].distance(points[b]) /
          std::pow(0.5 * (d[a] + d[b]) + 1e-3 * d_max, options.medial_power);
      }
    using Graph = boost::compressed_sparse_row_graph<boost::directedS,
                                                     boost::no_property,
                                                     boost::no_property>;
    const Graph               graph(boost::edges_are_sorted,
                      edges.begin(),
                      edges.end(),
                      points.size());
    std::vector<double>       distance(points.size());
    std::vector<unsigned int> predecessor(points.size());
    const auto                edge_weight = boost::make_function_property_map<
      boost::graph_traits<Graph>::edge_descriptor>(
      [&](const boost::graph_traits<Graph>::edge_descriptor &e) {
        return weight[boost::get(boost::edge_index, graph, e)];
      });
    boost::dijkstra_shortest_paths(
      graph,
      centre[0],
      boost::weight_map(edge_weight)
        .distance_map(boost::make_iterator_property_map(
          distance.begin(), boost::get(boost::vertex_index, graph)))
        .predecessor_map(boost::make_iterator_property_map(
          predecessor.begin(), boost::get(boost::vertex_index, graph))));

    for (std::size_t c = 1; c < caps.size(); ++c)
      {
        AssertThrow(
          distance[centre[c]] < std::numeric_limits<double>::max() / 2,
          dealii::ExcMessage(
            "Centreline: the outlet cap '" + mesh.faces.at(caps[c]).name +
            "' cannot be reached through the lumen from the inlet "
            "cap '" +
            result.inlet + "' (the mesh is in more than one piece)."));
        std::vector<unsigned int> path{centre[c]};
        while (path.back() != centre[0])
          path.push_back(predecessor[path.back()]);
        std::reverse(path.begin(), path.end());
        result.paths.push_back(path);
      }
    return result;
  }
} // namespace kessel::network::internal
