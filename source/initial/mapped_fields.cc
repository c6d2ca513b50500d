#include <deal.II/base/exceptions.h>
#include <deal.II/numerics/rtree.h>

#include <kessel/initial/mapped_fields.h>
#include <kessel/network/vtk_io.h>

#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace kessel::initial
{
  namespace bgi = boost::geometry::index;

  namespace
  {
    /// Linear interpolation of @p values at @p z on the nodes @p nodes.
    double
    interpolate(const std::vector<double> &nodes,
                const std::vector<double> &values,
                const double               z)
    {
      if (nodes.size() == 1 || z <= nodes.front())
        return values.front();
      if (z >= nodes.back())
        return values.back();
      const std::size_t k =
        std::upper_bound(nodes.begin(), nodes.end(), z) - nodes.begin() - 1;
      const double w = (z - nodes[k]) / (nodes[k + 1] - nodes[k]);
      return (1. - w) * values[k] + w * values[k + 1];
    }

    /// The points g' of g's branch within @p width (default: its radius)
    /// along the arc.
    template <typename F>
    void
    for_window(const network::Centerline &centerline,
               const CenterlineMap       &map,
               const unsigned int         g,
               const F                   &f,
               const double               width = -1.)
    {
      const auto        &branch = centerline.branches[map.branch_of[g]];
      const unsigned int o      = map.point_offset[map.branch_of[g]];
      const unsigned int i      = map.sample_of[g];
      const double       w      = width >= 0. ? width : branch.radius[i];
      unsigned int       first = i, last = i;
      while (first > 0 &&
             branch.arc_length[i] - branch.arc_length[first - 1] <= w)
        --first;
      while (last + 1 < branch.points.size() &&
             branch.arc_length[last + 1] - branch.arc_length[i] <= w)
        ++last;
      for (unsigned int j = first; j <= last; ++j)
        f(o + j);
    }

    /// f(s, g, z) for every centreline point g of every segment s of
    /// @p network, z its arc length from the segment's first point; a
    /// shared end sample belongs to the segment it starts.
    template <typename F>
    void
    for_segment_points(const network::Centerline    &centerline,
                       const network::VesselNetwork &network,
                       const CenterlineMap          &map,
                       const F                      &f)
    {
      std::vector<bool> found(map.n_points(), false);
      for (unsigned int s = 0; s < network.segments.size(); ++s)
        {
          const auto        &v      = network.segments[s];
          const auto        &branch = centerline.branches[v.branch];
          const unsigned int o      = map.point_offset[v.branch];
          for (std::size_t i = v.first_point; i <= v.last_point; ++i)
            {
              if (found[o + i] && i == v.last_point)
                continue;
              f(s,
                o + i,
                branch.arc_length[i] - branch.arc_length[v.first_point]);
              found[o + i] = true;
            }
        }
      for (unsigned int g = 0; g < map.n_points(); ++g)
        AssertThrow(found[g],
                    dealii::ExcMessage(
                      "Centreline point " + std::to_string(map.sample_of[g]) +
                      " of branch " +
                      std::to_string(centerline.branches[map.branch_of[g]].id) +
                      " lies in no segment of the 1D model."));
    }
  } // namespace



  CenterlineState
  sample_oned_solution(const network::Centerline                &centerline,
                       const network::VesselNetwork             &network,
                       const std::vector<oned::SegmentSolution> &segments,
                       const CenterlineMap                      &map)
  {
    AssertThrow(segments.size() == network.segments.size(),
                dealii::ExcMessage(
                  "The 1D solution has " + std::to_string(segments.size()) +
                  " segments, the network " +
                  std::to_string(network.segments.size()) + "."));
    CenterlineState state;
    state.flow.assign(map.n_points(), 0.);
    state.pressure.assign(map.n_points(), 0.);
    for_segment_points(
      centerline,
      network,
      map,
      [&](const unsigned int s, const unsigned int g, const double z) {
        state.flow[g]     = interpolate(segments[s].z, segments[s].flow, z);
        state.pressure[g] = interpolate(segments[s].z, segments[s].pressure, z);
      });
    return state;
  }



  void
  replace_segment_states(const network::Centerline    &centerline,
                         const network::VesselNetwork &network,
                         const CenterlineMap          &map,
                         const SegmentStates          &states,
                         CenterlineState              &state)
  {
    const std::size_t n = network.segments.size();
    AssertThrow(states.flow.size() == n && states.inlet_pressure.size() == n &&
                  states.outlet_pressure.size() == n,
                dealii::ExcMessage(
                  "Segment states: " + std::to_string(states.flow.size()) +
                  " flows, " + std::to_string(states.inlet_pressure.size()) +
                  " and " + std::to_string(states.outlet_pressure.size()) +
                  " pressures for " + std::to_string(n) + " segments."));
    for_segment_points(
      centerline,
      network,
      map,
      [&](const unsigned int s, const unsigned int g, const double z) {
        const auto  &v      = network.segments[s];
        const auto  &arc    = centerline.branches[v.branch].arc_length;
        const double length = arc[v.last_point] - arc[v.first_point];
        const double w      = length > 0. ? std::clamp(z / length, 0., 1.) : 0.;
        state.flow[g]       = states.flow[s];
        state.pressure[g] =
          (1. - w) * states.inlet_pressure[s] + w * states.outlet_pressure[s];
      });
  }



  std::vector<dealii::Tensor<1, 4>>
  mapped_fields(const network::VolumeMesh &mesh,
                const network::Centerline &centerline,
                const CenterlineMap       &map,
                const CenterlineState     &state)
  {
    const unsigned int n        = mesh.points.size();
    const unsigned int n_points = map.n_points();
    const auto         at       = [&](const unsigned int g) {
      struct Sample
      {
        double               area;
        dealii::Tensor<1, 3> tangent;
        double               arc;
      };
      const auto        &b = centerline.branches[map.branch_of[g]];
      const unsigned int i = map.sample_of[g];
      return Sample{b.area[i], b.tangent[i], b.arc_length[i]};
    };

    // The parabolic profile, rescaled to the 1D flow through the sections,
    // then blended at junctions.
    std::vector<dealii::Tensor<1, 4>> fields(n);
    for (unsigned int j = 0; j < n; ++j)
      {
        const unsigned int g = map.point[j];
        const auto         s = at(g);
        const double       u = map.wall[j] ? 0. :
                                             2. * state.flow[g] / s.area *
                                         (1. - map.radial[j] * map.radial[j]);
        for (unsigned int c = 0; c < 3; ++c)
          fields[j][c] = u * s.tangent[c];
        fields[j][3] = state.pressure[g];
      }
    // Flux of the profile through each point's plane (the point, normal to
    // its tangent), exact for the linear interpolant on the tetrahedra (for
    // hexahedra, their six corner tetrahedra) cut by the plane within 1.3
    // radii of the point.
    std::vector<std::vector<unsigned int>> cells_of(n_points);
    const unsigned int                     v = mesh.vertices_per_cell;
    for (unsigned int c = 0; c < mesh.n_cells(); ++c)
      for (unsigned int a = 0; a < v; ++a)
        {
          auto &list = cells_of[map.point[mesh.cells[v * c + a]]];
          if (list.empty() || list.back() != c)
            list.push_back(c);
        }
    // The tetrahedra of a cell: itself, or the six of a hexahedron
    // (deal.II's lexicographic vertex order).
    static const unsigned int hex_tets[6][4] = {{0, 1, 3, 7},
                                                {0, 1, 5, 7},
                                                {0, 2, 3, 7},
                                                {0, 2, 6, 7},
                                                {0, 4, 5, 7},
                                                {0, 4, 6, 7}};
    static const unsigned int one_tet[1][4]  = {{0, 1, 2, 3}};
    std::vector<double>       diameter(n_points, 0.);
    for (unsigned int g = 0; g < n_points; ++g)
      {
        for (const unsigned int c : cells_of[g])
          for (unsigned int a = 0; a < v; ++a)
            for (unsigned int b = a + 1; b < v; ++b)
              diameter[g] =
                std::max(diameter[g],
                         mesh.points[mesh.cells[v * c + a]].distance(
                           mesh.points[mesh.cells[v * c + b]]));
        if (cells_of[g].empty())
          diameter[g] =
            centerline.branches[map.branch_of[g]].radius[map.sample_of[g]];
      }
    std::vector<unsigned int> stamp(mesh.n_cells(),
                                    std::numeric_limits<unsigned int>::max());
    const auto                plane_flux = [&](const unsigned int g) {
      const auto             s = at(g);
      const auto            &branch = centerline.branches[map.branch_of[g]];
      const dealii::Point<3> x0 = branch.points[map.sample_of[g]];
      const double           reach = 1.3 * branch.radius[map.sample_of[g]];
      double                 flux = 0.;
      // Centreline samples may be closer than the cells: the cells of the
      // points within the largest diameter of the point's own cells (a cell
      // cut by the plane has a node that close to it).
      std::vector<unsigned int> cells;
      for_window(
        centerline,
        map,
        g,
        [&](const unsigned int k) {
          for (const unsigned int c : cells_of[k])
            if (stamp[c] != g)
              {
                stamp[c] = g;
                cells.push_back(c);
              }
        },
        diameter[g]);
      using Cut = std::pair<dealii::Point<3>, double>;
      for (const unsigned int c : cells)
        {
          // Most cells of the window lie on one side of the plane.
          double cell_phi[8];
          bool   below = false, above = false;
          for (unsigned int a = 0; a < v; ++a)
            {
              cell_phi[a] =
                (mesh.points[mesh.cells[v * c + a]] - x0) * s.tangent;
              (cell_phi[a] < 0. ? below : above) = true;
            }
          if (!(below && above))
            continue;
          for (unsigned int t = 0; t < (v == 8 ? 6u : 1u); ++t)
            {
              unsigned int ids[4];
              double       phi[4];
              for (unsigned int a = 0; a < 4; ++a)
                {
                  const unsigned int local =
                    v == 8 ? hex_tets[t][a] : one_tet[t][a];
                  ids[a] = mesh.cells[v * c + local];
                  phi[a] = cell_phi[local];
                }
              // Edge crossings: position and u.t, with the edge's corners.
              std::array<Cut, 4>                           cut;
              std::array<std::pair<unsigned, unsigned>, 4> edge;
              unsigned int                                 n_cut = 0;
              for (unsigned int a = 0; a < 4; ++a)
                for (unsigned int b = a + 1; b < 4; ++b)
                  if ((phi[a] < 0.) != (phi[b] < 0.))
                    {
                      const double w = phi[a] / (phi[a] - phi[b]);
                      double       u = 0.;
                      for (unsigned int k = 0; k < 3; ++k)
                        u += ((1. - w) * fields[ids[a]][k] +
                              w * fields[ids[b]][k]) *
                             s.tangent[k];
                      edge[n_cut]  = {a, b};
                      cut[n_cut++] = {mesh.points[ids[a]] +
                                        w * (mesh.points[ids[b]] -
                                             mesh.points[ids[a]]),
                                      u};
                    }
              if (n_cut < 3 || cut[0].first.distance(x0) > reach)
                continue;
              if (n_cut == 4)
                {
                  // A quadrilateral: its corners in cyclic order, the edge
                  // opposite to the first one (no shared corner) third.
                  const auto shares = [&](const unsigned i, const unsigned j) {
                    return edge[i].first == edge[j].first ||
                           edge[i].first == edge[j].second ||
                           edge[i].second == edge[j].first ||
                           edge[i].second == edge[j].second;
                  };
                  for (unsigned int k = 1; k < 4; ++k)
                    if (!shares(0, k))
                      {
                        std::swap(cut[k], cut[2]);
                        std::swap(edge[k], edge[2]);
                      }
                }
              for (unsigned int k = 1; k + 1 < n_cut; ++k)
                {
                  const double area =
                    0.5 *
                    dealii::cross_product_3d(cut[k].first - cut[0].first,
                                             cut[k + 1].first - cut[0].first)
                      .norm();
                  flux += area *
                          (cut[0].second + cut[k].second + cut[k + 1].second) /
                          3.;
                }
            }
        }
      return flux;
    };
    // Each point's nodes scale by the ratio of the 1D flow to the plane
    // flux. The planes are cut at stations about half a cell apart along
    // each branch (centrelines are often sampled more finely than the
    // mesh); a ratio out of [0.5, 2] (an incomplete plane at an end or a
    // junction) is dropped. Between valid stations the ratio is
    // interpolated linearly in arc length, beyond the last one held.
    std::vector<double> scale(n_points, 1.);
    for (unsigned int b = 0; b < centerline.branches.size(); ++b)
      {
        const auto                            &branch = centerline.branches[b];
        const unsigned int                     o      = map.point_offset[b];
        const unsigned int                     m      = branch.points.size();
        std::vector<std::pair<double, double>> valid; // (arc, ratio)
        double last = -std::numeric_limits<double>::infinity();
        for (unsigned int i = 0; i < m; ++i)
          {
            const unsigned int g = o + i;
            if (!map.active[g] ||
                (i + 1 < m && branch.arc_length[i] - last < 0.5 * diameter[g]))
              continue;
            last           = branch.arc_length[i];
            const double f = plane_flux(g);
            if (std::abs(f) > 0. && state.flow[g] / f >= 0.5 &&
                state.flow[g] / f <= 2.)
              valid.emplace_back(last, state.flow[g] / f);
          }
        if (valid.empty())
          continue;
        std::vector<double> arcs, ratios;
        for (const auto &[a, r] : valid)
          {
            arcs.push_back(a);
            ratios.push_back(r);
          }
        for (unsigned int i = 0; i < m; ++i)
          scale[o + i] = interpolate(arcs, ratios, branch.arc_length[i]);
      }
    for (unsigned int j = 0; j < n; ++j)
      for (unsigned int c = 0; c < 3; ++c)
        fields[j][c] *= scale[map.point[j]];

    // Junctions: smooth the velocity near every branch start with a
    // parent, walls held at zero.
    std::vector<std::pair<dealii::Point<3>, double>> junctions;
    for (const auto &branch : centerline.branches)
      if (branch.parent >= 0)
        {
          const dealii::Point<3> x = branch.points.front();
          const double r = centerline.branches[branch.parent].radius.back();
          if (std::none_of(junctions.begin(), junctions.end(), [&](auto &j) {
                return j.first.distance(x) < 1e-9 * r;
              }))
            junctions.emplace_back(x, r);
        }
    if (!junctions.empty())
      {
        std::vector<unsigned int> blend;
        for (unsigned int j = 0; j < n; ++j)
          if (!map.wall[j] &&
              std::any_of(junctions.begin(), junctions.end(), [&](auto &J) {
                return mesh.points[j].distance(J.first) < J.second;
              }))
            blend.push_back(j);
        const NodeGraph                  &graph = map.graph;
        std::vector<dealii::Tensor<1, 3>> updated(blend.size());
        for (unsigned int sweep = 0; sweep < 5; ++sweep)
          {
            for (std::size_t b = 0; b < blend.size(); ++b)
              {
                const unsigned int   j = blend[b];
                dealii::Tensor<1, 3> sum;
                for (unsigned int c = 0; c < 3; ++c)
                  sum[c] = fields[j][c];
                for (unsigned int k = graph.offsets[j];
                     k < graph.offsets[j + 1];
                     ++k)
                  for (unsigned int c = 0; c < 3; ++c)
                    sum[c] += fields[graph.neighbours[k]][c];
                updated[b] =
                  sum / (1. + graph.offsets[j + 1] - graph.offsets[j]);
              }
            for (std::size_t b = 0; b < blend.size(); ++b)
              for (unsigned int c = 0; c < 3; ++c)
                fields[blend[b]][c] = updated[b][c];
          }
      }
    return fields;
  }



  struct NodalFunction::Index
  {
    bgi::rtree<std::pair<dealii::Point<3>, unsigned int>, bgi::linear<16>> tree;
  };



  NodalFunction::NodalFunction(const std::vector<dealii::Point<3>>     &nodes,
                               const std::vector<dealii::Tensor<1, 4>> &values)
    : dealii::Function<3>(4)
    , index(std::make_unique<Index>())
    , data(values)
  {
    AssertThrow(nodes.size() == values.size() && !nodes.empty(),
                dealii::ExcMessage("NodalFunction: one value per node."));
    std::vector<std::pair<dealii::Point<3>, unsigned int>> entries;
    for (unsigned int i = 0; i < nodes.size(); ++i)
      entries.emplace_back(nodes[i], i);
    index->tree = decltype(index->tree)(entries.begin(), entries.end());
  }



  NodalFunction::~NodalFunction() = default;



  void
  NodalFunction::vector_value(const dealii::Point<3> &p,
                              dealii::Vector<double> &values) const
  {
    std::vector<std::pair<dealii::Point<3>, unsigned int>> hit;
    index->tree.query(bgi::nearest(p, 1), std::back_inserter(hit));
    for (unsigned int c = 0; c < 4; ++c)
      values[c] = data[hit.front().second][c];
  }



  double
  NodalFunction::value(const dealii::Point<3> &p,
                       const unsigned int      component) const
  {
    dealii::Vector<double> v(4);
    vector_value(p, v);
    return v[component];
  }



  void
  write_map(const std::string                       &filename,
            const network::VolumeMesh               &mesh,
            const network::Centerline               &centerline,
            const CenterlineMap                     &map,
            const std::vector<dealii::Tensor<1, 4>> &fields)
  {
    vtkNew<vtkPoints> points;
    for (const auto &p : mesh.points)
      points->InsertNextPoint(p[0], p[1], p[2]);
    vtkNew<vtkUnstructuredGrid> grid;
    grid->SetPoints(points);
    grid->Allocate(mesh.n_cells());
    const unsigned int v = mesh.vertices_per_cell;
    for (unsigned int c = 0; c < mesh.n_cells(); ++c)
      {
        vtkIdType ids[8];
        for (unsigned int i = 0; i < v; ++i)
          ids[i] = mesh.cells[v * c + (v == 8 ? network::vtk_hex_order[i] : i)];
        grid->InsertNextCell(v == 4 ? VTK_TETRA : VTK_HEXAHEDRON, v, ids);
      }
    vtkNew<vtkIntArray> id, branch;
    id->SetName("CenterlineId");
    branch->SetName("BranchId");
    vtkNew<vtkDoubleArray> radial, area, pressure, tangent, velocity;
    radial->SetName("RadialCoordinate");
    area->SetName("SectionArea");
    pressure->SetName("pressure");
    tangent->SetName("Tangent");
    tangent->SetNumberOfComponents(3);
    velocity->SetName("velocity");
    velocity->SetNumberOfComponents(3);
    for (unsigned int j = 0; j < mesh.points.size(); ++j)
      {
        const unsigned int g = map.point[j];
        const auto        &b = centerline.branches[map.branch_of[g]];
        const unsigned int i = map.sample_of[g];
        id->InsertNextValue(g);
        branch->InsertNextValue(b.id);
        radial->InsertNextValue(map.radial[j]);
        area->InsertNextValue(b.area[i]);
        tangent->InsertNextTuple3(b.tangent[i][0],
                                  b.tangent[i][1],
                                  b.tangent[i][2]);
        velocity->InsertNextTuple3(fields[j][0], fields[j][1], fields[j][2]);
        pressure->InsertNextValue(fields[j][3]);
      }
    for (vtkDataArray *a :
         std::initializer_list<vtkDataArray *>{id.GetPointer(),
                                               branch.GetPointer(),
                                               radial.GetPointer(),
                                               area.GetPointer(),
                                               tangent.GetPointer(),
                                               velocity.GetPointer(),
                                               pressure.GetPointer()})
      grid->GetPointData()->AddArray(a);
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetInputData(grid);
    network::write_vtk_xml(writer, filename);
  }
} // namespace kessel::initial
