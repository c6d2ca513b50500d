// Where the membrane wall's Young's modulus and thickness vary: per face,
// or a point field of a surface file.
#include <kessel/network/vtk_io.h>
#include <kessel/threed/wall_properties.h>

#include <vtkCell.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkGenericCell.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStaticCellLocator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

namespace kessel::threed
{
  struct WallPropertyField::Surface
  {
    vtkSmartPointer<vtkPolyData>          data;
    vtkSmartPointer<vtkStaticCellLocator> locator;
    /// file: the arrays; per face: the face id of each cell.
    vtkDataArray             *modulus = nullptr, *thickness = nullptr;
    std::vector<unsigned int> cell_face;
    mutable double            largest_distance = 0.;

    /// The closest point of the surface to @p x: its cell, interpolation
    /// weights and distance (cm).
    vtkIdType
    closest(const dealii::Point<3> &x,
            std::vector<double>    &weights,
            double                 &distance) const
    {
      double                 y[3] = {x[0], x[1], x[2]}, c[3], dist2 = 0.;
      vtkIdType              cell = -1;
      int                    sub  = 0;
      vtkNew<vtkGenericCell> generic;
      locator->FindClosestPoint(y, c, generic, cell, sub, dist2);
      AssertThrow(cell >= 0,
                  dealii::ExcMessage("Wall properties: empty surface."));
      vtkCell *face = data->GetCell(cell);
      weights.assign(face->GetNumberOfPoints(), 0.);
      double pc[3], d2 = 0.;
      face->EvaluatePosition(c, nullptr, sub, pc, d2, weights.data());
      distance = std::sqrt(dist2);
      return cell;
    }

    std::pair<double, double>
    interpolate(const dealii::Point<3> &x,
                const double            cm_per_unit,
                const bool              on_wall) const
    {
      std::vector<double> w;
      double              distance = 0.;
      const vtkIdType     cell     = closest(x, w, distance);
      if (on_wall)
        largest_distance = std::max(largest_distance, distance);
      vtkCell *face = data->GetCell(cell);
      double   E = 0., h = 0.;
      for (vtkIdType k = 0; k < face->GetNumberOfPoints(); ++k)
        {
          const vtkIdType p = face->GetPointId(k);
          E += w[k] * modulus->GetComponent(p, 0);
          h += w[k] * thickness->GetComponent(p, 0);
        }
      return {E, h * cm_per_unit};
    }
  };



  WallPropertyField::WallPropertyField(const WallParameters      &wall,
                                       const network::VolumeMesh &mesh)
    : wall(wall)
  {
    using P = WallParameters::Properties;
    std::set<unsigned int> walls;
    for (const auto &[id, info] : mesh.faces)
      if (info.type == network::FaceType::wall)
        {
          walls.insert(id);
          by_face[id] = {wall.youngs_modulus, wall.thickness};
        }
    if (wall.properties == P::uniform)
      return;
    surface = std::make_unique<Surface>();
    if (wall.properties == P::per_face)
      {
        for (const auto &[name, values] : wall.face_properties)
          {
            const auto it = std::find_if(mesh.faces.begin(),
                                         mesh.faces.end(),
                                         [&](const auto &face) {
                                           return face.second.name == name &&
                                                  walls.count(face.first);
                                         });
            AssertThrow(it != mesh.faces.end(),
                        dealii::ExcMessage("Wall/Face properties: '" + name +
                                           "' is not a wall face of the "
                                           "mesh."));
            by_face[it->first] = values;
          }
        // The wall faces as a surface, for nearest().
        vtkNew<vtkPoints> points;
        for (const auto &x : mesh.points)
          points->InsertNextPoint(x[0], x[1], x[2]);
        vtkNew<vtkCellArray> cells;
        const unsigned int   nv = mesh.vertices_per_face;
        for (unsigned int f = 0; f < mesh.n_boundary_faces(); ++f)
          if (walls.count(mesh.boundary_face_id[f]))
            {
              // Quads as two triangles (any split: only the face id is
              // asked).
              const unsigned int *v = &mesh.boundary_faces[nv * f];
              const std::vector<std::array<unsigned int, 3>> triangles =
                nv == 3 ?
                  std::vector<std::array<unsigned int, 3>>{{v[0], v[1], v[2]}} :
                  std::vector<std::array<unsigned int, 3>>{{v[0], v[1], v[3]},
                                                           {v[0], v[3], v[2]}};
              for (const auto &t : triangles)
                {
                  const vtkIdType ids[3] = {t[0], t[1], t[2]};
                  cells->InsertNextCell(3, ids);
                  surface->cell_face.push_back(mesh.boundary_face_id[f]);
                }
            }
        surface->data = vtkSmartPointer<vtkPolyData>::New();
        surface->data->SetPoints(points);
        surface->data->SetPolys(cells);
      }
    else
      {
        const std::string &file = wall.properties_file;
        surface->data = network::read_polydata(file, "wall properties file");
        for (auto [array, name] :
             {std::pair{&surface->modulus, wall.modulus_array},
              std::pair{&surface->thickness, wall.thickness_array}})
          {
            *array = surface->data->GetPointData()->GetArray(name.c_str());
            AssertThrow(*array != nullptr,
                        dealii::ExcMessage("The wall properties file '" + file +
                                           "' has no point array '" + name +
                                           "'."));
            for (vtkIdType p = 0; p < (*array)->GetNumberOfTuples(); ++p)
              AssertThrow((*array)->GetComponent(p, 0) > 0.,
                          dealii::ExcMessage(
                            "The wall properties file '" + file +
                            "': point array '" + name + "' has a value " +
                            std::to_string((*array)->GetComponent(p, 0)) +
                            " at point " + std::to_string(p) +
                            " (must be positive)."));
          }
        AssertThrow(surface->data->GetNumberOfCells() > 0,
                    dealii::ExcMessage("The wall properties file '" + file +
                                       "' has no cells."));
        // Its points in cm, like the mesh's.
        vtkPoints *points = surface->data->GetPoints();
        for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p)
          {
            double x[3];
            points->GetPoint(p, x);
            for (double &c : x)
              c *= wall.cm_per_unit;
            points->SetPoint(p, x);
          }
      }
    surface->locator = vtkSmartPointer<vtkStaticCellLocator>::New();
    surface->locator->SetDataSet(surface->data);
    surface->locator->BuildLocator();
  }



  WallPropertyField::~WallPropertyField() = default;



  std::pair<double, double>
  WallPropertyField::at(const dealii::Point<3> &x,
                        const unsigned int      face_id) const
  {
    if (wall.properties == WallParameters::Properties::file)
      return surface->interpolate(x, wall.cm_per_unit, true);
    const auto it = by_face.find(face_id);
    return it == by_face.end() ?
             std::pair{wall.youngs_modulus, wall.thickness} :
             it->second;
  }



  std::pair<double, double>
  WallPropertyField::nearest(const dealii::Point<3> &x) const
  {
    switch (wall.properties)
      {
        case WallParameters::Properties::uniform:
          return {wall.youngs_modulus, wall.thickness};
        case WallParameters::Properties::file:
          return surface->interpolate(x, wall.cm_per_unit, false);
        default:
          {
            std::vector<double> w;
            double              distance = 0.;
            return at(x, surface->cell_face[surface->closest(x, w, distance)]);
          }
      }
  }



  double
  WallPropertyField::largest_distance() const
  {
    return surface ? surface->largest_distance : 0.;
  }
} // namespace kessel::threed
