// Plane sections and wall distances of a tetrahedral mesh (see
// mesh_sections.h): the geometry behind kessel centerline.

#include <deal.II/base/exceptions.h>

#include <kessel/network/mesh_sections.h>

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <vtkCellType.h>
#include <vtkGenericCell.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStaticCellLocator.h>
#include <vtkStaticPointLocator.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace kessel::network
{
  namespace
  {
    namespace bg   = boost::geometry;
    namespace bgi  = boost::geometry::index;
    using BoxPoint = bg::model::point<double, 3, bg::cs::cartesian>;
    using Box      = bg::model::box<BoxPoint>;

    /// Closest point of the triangle (a, b, c) to p (Ericson, Real-Time
    /// Collision Detection, 5.1.5).
    dealii::Point<3>
    closest_on_triangle(const dealii::Point<3> &p,
                        const dealii::Point<3> &a,
                        const dealii::Point<3> &b,
                        const dealii::Point<3> &c)
    {
      const auto   ab = b - a, ac = c - a, ap = p - a;
      const double d1 = ab * ap, d2 = ac * ap;
      if (d1 <= 0. && d2 <= 0.)
        return a;
      const auto   bp = p - b;
      const double d3 = ab * bp, d4 = ac * bp;
      if (d3 >= 0. && d4 <= d3)
        return b;
      const double vc = d1 * d4 - d3 * d2;
      if (vc <= 0. && d1 >= 0. && d3 <= 0.)
        return a + (d1 / (d1 - d3)) * ab;
      const auto   cp = p - c;
      const double d5 = ab * cp, d6 = ac * cp;
      if (d6 >= 0. && d5 <= d6)
        return c;
      const double vb = d5 * d2 - d1 * d6;
      if (vb <= 0. && d2 >= 0. && d6 <= 0.)
        return a + (d2 / (d2 - d6)) * ac;
      const double va = d3 * d6 - d5 * d4;
      if (va <= 0. && (d4 - d3) >= 0. && (d5 - d6) >= 0.)
        return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
      const double denominator = 1. / (va + vb + vc);
      return a + (vb * denominator) * ab + (vc * denominator) * ac;
    }
  } // namespace


  struct MeshSections::Locators
  {
    /// The wall triangles by bounding box: nearest boxes first, so the
    /// exact distance needs only the triangles around the point (VTK's
    /// cell locator took 0.1 ms per point at a vessel's centre).
    bgi::rtree<std::pair<Box, unsigned int>, bgi::rstar<16>> wall_boxes;
    std::vector<std::array<unsigned int, 3>>                 wall_triangles;
    vtkSmartPointer<vtkUnstructuredGrid>                     grid;
    vtkSmartPointer<vtkStaticCellLocator>                    cells;

    vtkSmartPointer<vtkGenericCell>        cell;
    vtkSmartPointer<vtkPolyData>           wall_points;
    vtkSmartPointer<vtkStaticPointLocator> wall_vertices;
    std::vector<unsigned int>              wall_index;
    /// Wall triangles around each wall vertex (CSR).
    std::vector<unsigned int> triangles_of_offset, triangles_of;
  };


  MeshSections::MeshSections(const VolumeMesh &mesh)
    : vertices(mesh.points)
    , locators(std::make_unique<Locators>())
  {
    AssertThrow(mesh.vertices_per_cell == 4,
                dealii::ExcMessage(
                  "The centreline needs a tetrahedral mesh; this one has "
                  "hexahedra."));
    const unsigned int n = mesh.n_cells();
    tets.resize(n);
    for (unsigned int c = 0; c < n; ++c)
      for (unsigned int v = 0; v < 4; ++v)
        tets[c][v] = mesh.cells[4 * c + v];

    // Face neighbours: sort the faces by their vertex triple and pair them.
    std::vector<std::pair<std::array<unsigned int, 3>, unsigned int>> faces;
    faces.reserve(4 * n);
    for (unsigned int c = 0; c < n; ++c)
      for (unsigned int f = 0; f < 4; ++f)
        {
          std::array<unsigned int, 3> key;
          for (unsigned int v = 0, k = 0; v < 4; ++v)
            if (v != f)
              key[k++] = tets[c][v];
          std::sort(key.begin(), key.end());
          faces.emplace_back(key, 4 * c + f);
        }
    std::sort(faces.begin(), faces.end());
    neighbours.assign(4 * n, -1);
    for (std::size_t i = 0; i + 1 < faces.size(); ++i)
      if (faces[i].first == faces[i + 1].first)
        {
          neighbours[faces[i].second]     = faces[i + 1].second / 4;
          neighbours[faces[i + 1].second] = faces[i].second / 4;
          ++i;
        }
    stamp.assign(n, 0);

    vtkNew<vtkPoints> points;
    points->SetNumberOfPoints(vertices.size());
    for (std::size_t i = 0; i < vertices.size(); ++i)
      points->SetPoint(i, vertices[i][0], vertices[i][1], vertices[i][2]);

    locators->grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    locators->grid->SetPoints(points);
    locators->grid->Allocate(n);
    for (const auto &t : tets)
      {
        const vtkIdType ids[4] = {t[0], t[1], t[2], t[3]};
        locators->grid->InsertNextCell(VTK_TETRA, 4, ids);
      }
    locators->cells = vtkSmartPointer<vtkStaticCellLocator>::New();
    locators->cells->SetDataSet(locators->grid);
    locators->cells->BuildLocator();

    {
      std::vector<std::pair<Box, unsigned int>> boxes;
      for (unsigned int f = 0; f < mesh.n_boundary_faces(); ++f)
        {
          const auto info = mesh.faces.find(mesh.boundary_face_id[f]);
          if (info != mesh.faces.end() && info->second.type == FaceType::cap)
            continue;
          std::array<unsigned int, 3> t;
          Box                         box;
          bg::assign_inverse(box);
          for (unsigned int v = 0; v < 3; ++v)
            {
              t[v]          = mesh.boundary_faces[3 * f + v];
              const auto &x = vertices[t[v]];
              bg::expand(box, BoxPoint(x[0], x[1], x[2]));
            }
          boxes.emplace_back(box, locators->wall_triangles.size());
          locators->wall_triangles.push_back(t);
        }
      locators->wall_boxes =
        bgi::rtree<std::pair<Box, unsigned int>, bgi::rstar<16>>(boxes);
    }
    AssertThrow(!locators->wall_triangles.empty(),
                dealii::ExcMessage("The mesh has no wall faces (every face "
                                   "is a cap): name its walls."));
    locators->cell = vtkSmartPointer<vtkGenericCell>::New();

    std::vector<bool> on_wall(vertices.size(), false);
    for (const auto &t : locators->wall_triangles)
      for (const unsigned int v : t)
        on_wall[v] = true;
    vtkNew<vtkPoints> wall_vertices;
    for (std::size_t i = 0; i < vertices.size(); ++i)
      if (on_wall[i])
        {
          wall_vertices->InsertNextPoint(vertices[i][0],
                                         vertices[i][1],
                                         vertices[i][2]);
          locators->wall_index.push_back(i);
        }
    locators->wall_points = vtkSmartPointer<vtkPolyData>::New();
    locators->wall_points->SetPoints(wall_vertices);
    locators->wall_vertices = vtkSmartPointer<vtkStaticPointLocator>::New();
    locators->wall_vertices->SetDataSet(locators->wall_points);
    locators->wall_vertices->BuildLocator();

    std::vector<int> wall_number(vertices.size(), -1);
    for (std::size_t k = 0; k < locators->wall_index.size(); ++k)
      wall_number[locators->wall_index[k]] = k;
    locators->triangles_of_offset.assign(locators->wall_index.size() + 1, 0);
    for (const auto &t : locators->wall_triangles)
      for (const unsigned int v : t)
        ++locators->triangles_of_offset[wall_number[v] + 1];
    for (std::size_t k = 0; k < locators->wall_index.size(); ++k)
      locators->triangles_of_offset[k + 1] += locators->triangles_of_offset[k];
    locators->triangles_of.resize(locators->triangles_of_offset.back());
    std::vector<unsigned int> fill(locators->triangles_of_offset.begin(),
                                   locators->triangles_of_offset.end() - 1);
    for (unsigned int i = 0; i < locators->wall_triangles.size(); ++i)
      for (const unsigned int v : locators->wall_triangles[i])
        locators->triangles_of[fill[wall_number[v]]++] = i;
  }


  MeshSections::~MeshSections() = default;


  double
  MeshSections::wall_distance(const dealii::Point<3> &p) const
  {
    return closest_wall_point(p).second;
  }


  std::pair<dealii::Point<3>, double>
  MeshSections::closest_wall_point(const dealii::Point<3> &p) const
  {
    const BoxPoint   x(p[0], p[1], p[2]);
    dealii::Point<3> best_point;
    double           best = std::numeric_limits<double>::max();
    auto             test = [&](const std::pair<Box, unsigned int> &value) {
      const auto &t = locators->wall_triangles[value.second];
      const auto  q =
        closest_on_triangle(p, vertices[t[0]], vertices[t[1]], vertices[t[2]]);
      const double d = p.distance(q);
      if (d < best)
        {
          best       = d;
          best_point = q;
        }
    };
    // Boxes in order of their distance until one is farther than the
    // best triangle: exact. Should 64 not reach that, every box within the
    // bound is tested.
    unsigned int n    = 0;
    bool         done = false;
    for (auto it = locators->wall_boxes.qbegin(bgi::nearest(x, 64));
         it != locators->wall_boxes.qend();
         ++it, ++n)
      {
        if (bg::comparable_distance(x, it->first) > best * best)
          {
            done = true;
            break;
          }
        test(*it);
      }
    if (!done && n == 64)
      {
        std::vector<std::pair<Box, unsigned int>> found;
        const Box ball(BoxPoint(p[0] - best, p[1] - best, p[2] - best),
                       BoxPoint(p[0] + best, p[1] + best, p[2] + best));
        locators->wall_boxes.query(bgi::intersects(ball),
                                   std::back_inserter(found));
        for (const auto &value : found)
          test(value);
      }
    return {best_point, best};
  }


  std::pair<dealii::Point<3>, double>
  MeshSections::nearest_wall_vertex(const dealii::Point<3> &p) const
  {
    double          x[3] = {p[0], p[1], p[2]};
    const vtkIdType w    = locators->wall_vertices->FindClosestPoint(x);
    // The nearest point of the triangles around the nearest vertex: the
    // wall's nearest point but for badly shaped triangles, and without the
    // vertex distance's bumps (h^2 / (6 d)) that move a centre by a tenth
    // of a radius on a coarse segmented surface.
    dealii::Point<3> best_point = vertices[locators->wall_index[w]];
    double           best       = p.distance(best_point);
    for (unsigned int k = locators->triangles_of_offset[w];
         k < locators->triangles_of_offset[w + 1];
         ++k)
      {
        const auto &t = locators->wall_triangles[locators->triangles_of[k]];
        const auto  q = closest_on_triangle(p,
                                           vertices[t[0]],
                                           vertices[t[1]],
                                           vertices[t[2]]);
        if (p.distance(q) < best)
          {
            best       = p.distance(q);
            best_point = q;
          }
      }
    return {best_point, best};
  }


  std::vector<double>
  MeshSections::vertex_wall_distances() const
  {
    std::vector<double> d(vertices.size());
    for (std::size_t i = 0; i < vertices.size(); ++i)
      {
        double          x[3] = {vertices[i][0], vertices[i][1], vertices[i][2]};
        const vtkIdType v    = locators->wall_vertices->FindClosestPoint(x);
        d[i] = vertices[i].distance(vertices[locators->wall_index[v]]);
      }
    return d;
  }


  std::pair<dealii::Point<3>, bool>
  MeshSections::inscribed_centre(const dealii::Point<3>     &p,
                                 const dealii::Tensor<1, 3> &normal) const
  {
    const double d0 = nearest_wall_vertex(p).second;
    if (d0 <= 0.)
      return {p, false};
    const dealii::Tensor<1, 3> a  = std::abs(normal[0]) < 0.9 ?
                                      dealii::Tensor<1, 3>({1., 0., 0.}) :
                                      dealii::Tensor<1, 3>({0., 1., 0.});
    dealii::Tensor<1, 3>       e1 = a - (a * normal) * normal;
    e1 /= e1.norm();
    const dealii::Tensor<1, 3> e2    = dealii::cross_product_3d(normal, e1);
    const double               limit = 1.0 * d0;
    // In a circle the line from the nearest wall point through any point
    // passes through the centre: two such lines meet there. A few of these
    // steps find the centre of a smooth section; a compass search takes
    // over where they do not climb (ridges of the distance).
    dealii::Point<3> x        = p;
    double           best     = d0;
    auto             in_plane = [&](const dealii::Tensor<1, 3> &v) {
      return dealii::Tensor<1, 3>({v * e1, v * e2, 0.});
    };
    bool polish = true;
    for (unsigned int iteration = 0; iteration < 4; ++iteration)
      {
        const auto [q1, d1] = nearest_wall_vertex(x);
        auto u1             = in_plane(x - q1);
        if (u1.norm() < 1e-12 * d0)
          break;
        u1 /= u1.norm();
        const dealii::Point<3> y = x + 0.25 * d1 * (u1[0] * e1 + u1[1] * e2);
        const auto [q2, d2]      = nearest_wall_vertex(y);
        auto u2                  = in_plane(y - q2);
        if (u2.norm() < 1e-12 * d0)
          break;
        u2 /= u2.norm();
        // q1 + a u1 = q2 + b u2 in the plane's coordinates.
        const auto   a1 = in_plane(q1 - p), a2 = in_plane(q2 - p);
        const double det = -u1[0] * u2[1] + u1[1] * u2[0];
        if (std::abs(det) < 0.05)
          break;
        const double           r0 = a2[0] - a1[0], r1 = a2[1] - a1[1];
        const double           a = (-r0 * u2[1] + r1 * u2[0]) / det;
        const auto             c = a1 + a * u1;
        const dealii::Point<3> z = p + c[0] * e1 + c[1] * e2;
        if (z.distance(p) > limit)
          break;
        const double dz = nearest_wall_vertex(z).second;
        if (dz <= best * (1. + 1e-9))
          break;
        const double moved = z.distance(x);
        x                  = z;
        best               = dz;
        if (moved < 2e-3 * d0)
          {
            polish = false;
            break;
          }
      }
    for (double step = 0.05 * d0; polish && step > 1e-2 * d0;)
      {
        bool moved = false;
        for (unsigned int k = 0; k < 8 && !moved; ++k)
          {
            const double phi = (k < 4 ? 2 * k : 2 * (k - 4) + 1) * M_PI / 4.;
            const dealii::Point<3> y =
              x + step * (std::cos(phi) * e1 + std::sin(phi) * e2);
            if (y.distance(p) > limit)
              continue;
            const double d = nearest_wall_vertex(y).second;
            if (d > best)
              {
                best  = d;
                x     = y;
                moved = true;
              }
          }
        if (!moved)
          step *= 0.5;
      }
    return {x, x.distance(p) < 0.9 * limit};
  }


  MeshSections::Section
  MeshSections::cut(const dealii::Point<3>     &p,
                    const dealii::Tensor<1, 3> &normal) const
  {
    Section         section;
    double          x[3] = {p[0], p[1], p[2]}, pcoords[3], weights[4];
    const vtkIdType seed =
      locators->cells->FindCell(x, 0., locators->cell, pcoords, weights);
    if (seed < 0)
      return section;
    section.found = true;
    if (++current_stamp == 0)
      {
        std::fill(stamp.begin(), stamp.end(), 0u);
        current_stamp = 1;
      }

    // A basis of the plane to order a quadrilateral cut.
    const dealii::Tensor<1, 3> a  = std::abs(normal[0]) < 0.9 ?
                                      dealii::Tensor<1, 3>({1., 0., 0.}) :
                                      dealii::Tensor<1, 3>({0., 1., 0.});
    dealii::Tensor<1, 3>       e1 = a - (a * normal) * normal;
    e1 /= e1.norm();
    const dealii::Tensor<1, 3> e2 = dealii::cross_product_3d(normal, e1);

    dealii::Tensor<1, 3>     moment;
    std::deque<unsigned int> queue{static_cast<unsigned int>(seed)};
    stamp[seed] = current_stamp;
    while (!queue.empty())
      {
        const unsigned int t = queue.front();
        queue.pop_front();
        double s[4];
        bool   above[4];
        for (unsigned int v = 0; v < 4; ++v)
          {
            s[v]     = (vertices[tets[t][v]] - p) * normal;
            above[v] = s[v] >= 0.;
          }
        const unsigned int n_above = above[0] + above[1] + above[2] + above[3];
        if (n_above == 0 || n_above == 4)
          continue;

        // The cut polygon: one point on every edge that crosses the plane.
        dealii::Point<3> polygon[4];
        unsigned int     m = 0;
        for (unsigned int i = 0; i < 4; ++i)
          for (unsigned int j = i + 1; j < 4; ++j)
            if (above[i] != above[j])
              {
                const auto &xi = vertices[tets[t][i]];
                const auto &xj = vertices[tets[t][j]];
                polygon[m++]   = xi + (s[i] / (s[i] - s[j])) * (xj - xi);
              }
        dealii::Point<3> mean;
        for (unsigned int k = 0; k < m; ++k)
          mean += polygon[k] / m;
        if (m == 4)
          std::sort(polygon, polygon + 4, [&](const auto &u, const auto &w) {
            return std::atan2((u - mean) * e2, (u - mean) * e1) <
                   std::atan2((w - mean) * e2, (w - mean) * e1);
          });
        for (unsigned int k = 1; k + 1 < m; ++k)
          {
            const double area =
              0.5 *
              std::abs(dealii::cross_product_3d(polygon[k] - polygon[0],
                                                polygon[k + 1] - polygon[0]) *
                       normal);
            section.area += area;
            moment += area * (polygon[0] + polygon[k] + polygon[k + 1]) / 3.;
          }
        for (unsigned int k = 0; k < m; ++k)
          section.extent = std::max(section.extent, polygon[k].distance(p));

        // On across every face that the plane crosses.
        for (unsigned int f = 0; f < 4; ++f)
          {
            const int nb = neighbours[4 * t + f];
            if (nb < 0 || stamp[nb] == current_stamp)
              continue;
            const unsigned int face_above = n_above - above[f];
            if (face_above == 0 || face_above == 3)
              continue;
            stamp[nb] = current_stamp;
            queue.push_back(nb);
          }
      }
    if (section.area > 0.)
      section.centroid = dealii::Point<3>(moment / section.area);
    else
      section.centroid = p;
    return section;
  }
} // namespace kessel::network
