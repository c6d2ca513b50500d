#include <deal.II/base/exceptions.h>

#include <kessel/network/volume_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace kessel::network
{
  namespace
  {
    /// Local vertex indices of the faces of a tetrahedron and of a
    /// hexahedron in deal.II's lexicographic numbering (face vertices in
    /// lexicographic order too).
    const std::vector<std::vector<unsigned int>> tet_faces = {{0, 1, 2},
                                                              {0, 1, 3},
                                                              {0, 2, 3},
                                                              {1, 2, 3}};
    const std::vector<std::vector<unsigned int>> hex_faces = {{0, 2, 4, 6},
                                                              {1, 3, 5, 7},
                                                              {0, 1, 4, 5},
                                                              {2, 3, 6, 7},
                                                              {0, 1, 2, 3},
                                                              {4, 5, 6, 7}};

    double
    tet_volume(const dealii::Point<3> &a,
               const dealii::Point<3> &b,
               const dealii::Point<3> &c,
               const dealii::Point<3> &d)
    {
      return dealii::cross_product_3d(b - a, c - a) * (d - a) / 6.;
    }

    /// Corner Jacobian columns of a hexahedron at corner (i, j, k).
    std::array<dealii::Tensor<1, 3>, 3>
    hex_corner_edges(const VolumeMesh  &mesh,
                     const unsigned int cell,
                     const unsigned int corner)
    {
      const unsigned int                 *v = &mesh.cells[8 * cell];
      std::array<dealii::Tensor<1, 3>, 3> e;
      for (unsigned int d = 0; d < 3; ++d)
        {
          const unsigned int other = corner ^ (1u << d);
          e[d]                     = mesh.points[v[std::max(corner, other)]] -
                 mesh.points[v[std::min(corner, other)]];
        }
      return e;
    }
  } // namespace



  Surface
  VolumeMesh::boundary_surface() const
  {
    Surface surface;
    surface.points = points;
    surface.faces  = faces;
    for (unsigned int f = 0; f < n_boundary_faces(); ++f)
      {
        const unsigned int *v = &boundary_faces[vertices_per_face * f];
        if (vertices_per_face == 3)
          surface.triangles.push_back({{v[0], v[1], v[2]}});
        else
          {
            // Lexicographic quad 0 1 / 2 3: triangles (0,1,3) and (0,3,2).
            surface.triangles.push_back({{v[0], v[1], v[3]}});
            surface.triangles.push_back({{v[0], v[3], v[2]}});
            surface.face_id.push_back(boundary_face_id[f]);
          }
        surface.face_id.push_back(boundary_face_id[f]);
      }
    return surface;
  }



  double
  cell_volume(const VolumeMesh &mesh, const unsigned int cell)
  {
    const unsigned int *v = &mesh.cells[mesh.vertices_per_cell * cell];
    if (mesh.vertices_per_cell == 4)
      return tet_volume(mesh.points[v[0]],
                        mesh.points[v[1]],
                        mesh.points[v[2]],
                        mesh.points[v[3]]);
    // Trilinear hexahedron: det J is of degree <= 2 in each direction, so
    // the 2x2x2 Gauss rule integrates it exactly.
    const double g      = 0.5 / std::sqrt(3.);
    double       volume = 0.;
    for (unsigned int q = 0; q < 8; ++q)
      {
        const double         xi[3] = {0.5 + ((q & 1) ? g : -g),
                                      0.5 + ((q & 2) ? g : -g),
                                      0.5 + ((q & 4) ? g : -g)};
        dealii::Tensor<2, 3> J;
        for (unsigned int i = 0; i < 8; ++i)
          for (unsigned int d = 0; d < 3; ++d)
            {
              double dphi = 1.;
              for (unsigned int e = 0; e < 3; ++e)
                {
                  const bool upper = (i >> e) & 1;
                  dphi *= (e == d) ? (upper ? 1. : -1.) :
                                     (upper ? xi[e] : 1. - xi[e]);
                }
              for (unsigned int c = 0; c < 3; ++c)
                J[c][d] += mesh.points[v[i]][c] * dphi;
            }
        volume += dealii::determinant(J) / 8.;
      }
    return volume;
  }



  namespace
  {
    double
    cell_quality(const VolumeMesh &mesh, const unsigned int cell)
    {
      const unsigned int *v = &mesh.cells[mesh.vertices_per_cell * cell];
      if (mesh.vertices_per_cell == 4)
        {
          // Mean ratio 12 (3V)^(2/3) / sum of squared edge lengths.
          double sum = 0.;
          for (unsigned int i = 0; i < 4; ++i)
            for (unsigned int j = i + 1; j < 4; ++j)
              sum += mesh.points[v[i]].distance_square(mesh.points[v[j]]);
          const double V = cell_volume(mesh, cell);
          return V <= 0. ? 0. : 12. * std::cbrt(9. * V * V) / sum;
        }
      // Smallest scaled Jacobian at the corners.
      double q = 1.;
      for (unsigned int corner = 0; corner < 8; ++corner)
        {
          const auto   e = hex_corner_edges(mesh, cell, corner);
          const double l = e[0].norm() * e[1].norm() * e[2].norm();
          q              = std::min(
            q, l > 0. ? dealii::cross_product_3d(e[0], e[1]) * e[2] / l : 0.);
        }
      return q;
    }
  } // namespace



  MeshStatistics
  compute_statistics(const VolumeMesh &mesh)
  {
    MeshStatistics s;
    s.cells       = mesh.n_cells();
    s.nodes       = mesh.points.size();
    s.min_quality = 1e300;
    s.max_quality = 0.;
    s.min_edge    = 1e300;
    // Vertex pairs of the edges (deal.II numbering; hexahedra: along x,
    // y, z).
    static const std::vector<std::array<unsigned int, 2>> tet_edges = {
      {{0, 1}}, {{0, 2}}, {{0, 3}}, {{1, 2}}, {{1, 3}}, {{2, 3}}};
    static const std::vector<std::array<unsigned int, 2>> hex_edges = {{{0, 1}},
                                                                       {{2, 3}},
                                                                       {{4, 5}},
                                                                       {{6, 7}},
                                                                       {{0, 2}},
                                                                       {{1, 3}},
                                                                       {{4, 6}},
                                                                       {{5, 7}},
                                                                       {{0, 4}},
                                                                       {{1, 5}},
                                                                       {{2, 6}},
                                                                       {{3,
                                                                         7}}};
    const auto &edges = mesh.vertices_per_cell == 4 ? tet_edges : hex_edges;
    for (unsigned int c = 0; c < mesh.n_cells(); ++c)
      {
        s.volume += cell_volume(mesh, c);
        const double q        = cell_quality(mesh, c);
        s.min_quality         = std::min(s.min_quality, q);
        s.max_quality         = std::max(s.max_quality, q);
        const unsigned int *v = &mesh.cells[mesh.vertices_per_cell * c];
        for (const auto &[a, b] : edges)
          {
            const double l = mesh.points[v[a]].distance(mesh.points[v[b]]);
            s.min_edge     = std::min(s.min_edge, l);
            s.max_edge     = std::max(s.max_edge, l);
          }
      }
    s.faces = mesh.boundary_surface().face_geometry();
    return s;
  }



  void
  check_mesh(const VolumeMesh &mesh, const std::string &source)
  {
    AssertThrow(mesh.n_cells() > 0,
                dealii::ExcMessage(source + " has no cells."));
    AssertThrow(mesh.vertices_per_cell == 4 || mesh.vertices_per_cell == 8,
                dealii::ExcMessage(source + ": only tetrahedra and "
                                            "hexahedra are supported."));
    for (const unsigned int v : mesh.cells)
      AssertThrow(v < mesh.points.size(),
                  dealii::ExcMessage(source + ": a cell refers to point " +
                                     std::to_string(v) + " of " +
                                     std::to_string(mesh.points.size()) + "."));
    std::vector<double> volumes(mesh.n_cells());
    double              largest = 0.;
    for (unsigned int c = 0; c < mesh.n_cells(); ++c)
      {
        volumes[c] = cell_volume(mesh, c);
        largest    = std::max(largest, std::abs(volumes[c]));
      }
    for (unsigned int c = 0; c < mesh.n_cells(); ++c)
      {
        const double V = volumes[c];
        AssertThrow(V > 1e-12 * largest,
                    dealii::ExcMessage(source + ": cell " + std::to_string(c) +
                                       (V < -1e-12 * largest ?
                                          " is inverted (volume " :
                                          " is degenerate (volume ") +
                                       std::to_string(V) + " cm^3)."));
      }

    // Boundary faces = faces of exactly one cell; each must be tagged.
    // Keys are the sorted vertex indices (the 4th is unused for triangles).
    using Key          = std::array<unsigned int, 4>;
    const auto &local  = mesh.vertices_per_cell == 4 ? tet_faces : hex_faces;
    auto        key_of = [](const unsigned int *v, const unsigned int n) {
      Key                key = {{0, 0, 0, 0}};
      const unsigned int m   = std::min(n, 4u);
      std::copy(v, v + m, key.begin());
      std::sort(key.begin(), key.begin() + m);
      return key;
    };
    std::vector<Key> cell_faces;
    cell_faces.reserve(mesh.n_cells() * local.size());
    for (unsigned int c = 0; c < mesh.n_cells(); ++c)
      for (const auto &f : local)
        {
          unsigned int v[4];
          for (unsigned int i = 0; i < f.size(); ++i)
            v[i] = mesh.cells[mesh.vertices_per_cell * c + f[i]];
          cell_faces.push_back(key_of(v, f.size()));
        }
    std::sort(cell_faces.begin(), cell_faces.end());
    // The faces that occur once.
    std::vector<Key> boundary;
    for (std::size_t i = 0; i < cell_faces.size();)
      {
        std::size_t j = i + 1;
        while (j < cell_faces.size() && cell_faces[j] == cell_faces[i])
          ++j;
        if (j == i + 1)
          boundary.push_back(cell_faces[i]);
        i = j;
      }
    auto occurs = [&](const Key &key) {
      const auto range =
        std::equal_range(cell_faces.begin(), cell_faces.end(), key);
      return range.second - range.first;
    };

    std::vector<Key> tagged;
    unsigned int     n_bad = 0, first_bad = 0;
    bool             interior = false;
    for (unsigned int f = 0; f < mesh.n_boundary_faces(); ++f)
      {
        AssertThrow(mesh.faces.count(mesh.boundary_face_id[f]) != 0,
                    dealii::ExcMessage(
                      source + ": face id " +
                      std::to_string(mesh.boundary_face_id[f]) +
                      " has no name."));
        const Key key = key_of(&mesh.boundary_faces[mesh.vertices_per_face * f],
                               mesh.vertices_per_face);
        const auto n  = occurs(key);
        if (n != 1)
          {
            if (n_bad++ == 0)
              {
                first_bad = f;
                interior  = n > 1;
              }
            continue;
          }
        tagged.push_back(key);
      }
    AssertThrow(n_bad == 0,
                dealii::ExcMessage(
                  source + ": " + std::to_string(n_bad) + " of " +
                  std::to_string(mesh.n_boundary_faces()) +
                  " tagged boundary faces are not boundary faces of the "
                  "cells; the first, " +
                  std::to_string(first_bad) + " of face " +
                  std::to_string(mesh.boundary_face_id[first_bad]) + ", is " +
                  (interior ? "an interior face." :
                              "not a face of any cell.")));
    std::sort(tagged.begin(), tagged.end());
    const auto twice = std::adjacent_find(tagged.begin(), tagged.end());
    AssertThrow(twice == tagged.end(),
                dealii::ExcMessage(source + ": a boundary face (points " +
                                   std::to_string((*twice)[0]) + ", " +
                                   std::to_string((*twice)[1]) + ", " +
                                   std::to_string((*twice)[2]) +
                                   ") is tagged twice."));
    const std::size_t untagged = boundary.size() - tagged.size();
    AssertThrow(untagged == 0,
                dealii::ExcMessage(source + ": " + std::to_string(untagged) +
                                   " boundary faces of the mesh belong to no "
                                   "named face (every boundary face needs a "
                                   "wall, inlet or outlet id)."));
  }
} // namespace kessel::network
