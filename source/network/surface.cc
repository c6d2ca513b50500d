#include <deal.II/base/exceptions.h>

#include <kessel/base/text_file.h>
#include <kessel/network/surface.h>
#include <kessel/network/vtk_io.h>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace kessel::network
{
  FaceType
  face_type_from_name(const std::string &name)
  {
    return name.rfind("wall", 0) == 0 ||
               name.find("_wall") != std::string::npos ?
             FaceType::wall :
             FaceType::cap;
  }



  namespace
  {
    FaceType
    parse_face_type(const std::string &type,
                    const std::string &name,
                    const std::string &source)
    {
      if (type.empty())
        return face_type_from_name(name);
      if (type == "wall")
        return FaceType::wall;
      if (type == "cap" || type == "inlet" || type == "outlet")
        return FaceType::cap;
      AssertThrow(false,
                  dealii::ExcMessage(source + ": face '" + name +
                                     "' has type '" + type +
                                     "'; expected wall or cap."));
      return FaceType::wall;
    }



    unsigned int
    parse_face_id(const std::string &text, const std::string &source)
    {
      std::size_t end = 0;
      long        id  = -1;
      try
        {
          id = std::stol(text, &end);
        }
      catch (const std::exception &)
        {
          end = 0;
        }
      AssertThrow(end == text.size() && end > 0 && id >= 0,
                  dealii::ExcMessage(source + ": '" + text +
                                     "' is not a face id (a non-negative "
                                     "integer)."));
      return static_cast<unsigned int>(id);
    }



    void
    insert_face(FaceTable         &table,
                const unsigned int id,
                const FaceInfo    &info,
                const std::string &source)
    {
      AssertThrow(!info.name.empty(),
                  dealii::ExcMessage(source + ": face " + std::to_string(id) +
                                     " has no name."));
      AssertThrow(table.count(id) == 0,
                  dealii::ExcMessage(source + ": face id " +
                                     std::to_string(id) + " is named twice."));
      for (const auto &[other, other_info] : table)
        AssertThrow(other_info.name != info.name,
                    dealii::ExcMessage(source + ": the name '" + info.name +
                                       "' is given to faces " +
                                       std::to_string(other) + " and " +
                                       std::to_string(id) + "."));
      table[id] = info;
    }
  } // namespace



  FaceTable
  read_face_table(const std::string &filename)
  {
    const std::string text = base::read_text_file(filename, "face-name file");
    FaceTable         table;
    if (text.find("<model") != std::string::npos ||
        text.find("<?xml") != std::string::npos)
      {
        // SimVascular .mdl: model/timestep/model_element/faces/face.
        boost::property_tree::ptree tree;
        std::istringstream          in(text);
        try
          {
            boost::property_tree::read_xml(in, tree);
          }
        catch (const std::exception &e)
          {
            AssertThrow(false,
                        dealii::ExcMessage(filename +
                                           " is not valid XML: " + e.what()));
          }
        const auto faces =
          tree.get_child_optional("model.timestep.model_element.faces");
        AssertThrow(faces,
                    dealii::ExcMessage(filename +
                                       " has no <faces> element (expected a "
                                       "SimVascular .mdl file)."));
        for (const auto &[tag, face] : *faces)
          if (tag == "face")
            {
              FaceInfo info;
              info.name = face.get<std::string>("<xmlattr>.name", "");
              info.type =
                parse_face_type(face.get<std::string>("<xmlattr>.type", ""),
                                info.name,
                                filename);
              insert_face(table,
                          parse_face_id(face.get<std::string>("<xmlattr>.id",
                                                              ""),
                                        filename),
                          info,
                          filename);
            }
      }
    else
      {
        std::istringstream in(text);
        std::string        line;
        unsigned int       line_number = 0;
        while (std::getline(in, line))
          {
            ++line_number;
            line = line.substr(0, line.find('#'));
            std::istringstream words(line);
            std::string        id, name, type, extra;
            if (!(words >> id))
              continue;
            const std::string where =
              filename + ", line " + std::to_string(line_number);
            AssertThrow(words >> name,
                        dealii::ExcMessage(where + ": expected 'id name "
                                                   "[wall|cap]'."));
            words >> type;
            AssertThrow(!(words >> extra),
                        dealii::ExcMessage(where + ": unexpected '" + extra +
                                           "'."));
            insert_face(table,
                        parse_face_id(id, where),
                        FaceInfo{name, parse_face_type(type, name, where)},
                        where);
          }
      }
    AssertThrow(!table.empty(),
                dealii::ExcMessage(filename + " names no faces."));
    return table;
  }



  FaceTable
  parse_face_table(const std::string &text)
  {
    FaceTable          table;
    std::istringstream in(text);
    std::string        item;
    while (std::getline(in, item, ','))
      {
        item.erase(0, item.find_first_not_of(" \t"));
        item.erase(item.find_last_not_of(" \t") + 1);
        if (item.empty())
          continue;
        const std::string where = "Face names entry '" + item + "'";
        const auto        colon = item.find(':');
        AssertThrow(colon != std::string::npos,
                    dealii::ExcMessage(where +
                                       ": expected 'id: name[:wall|cap]'."));
        std::string id   = item.substr(0, colon);
        std::string rest = item.substr(colon + 1);
        auto        trim = [](std::string &s) {
          s.erase(0, s.find_first_not_of(" \t"));
          s.erase(s.find_last_not_of(" \t") + 1);
        };
        trim(id);
        std::string type;
        if (const auto c = rest.find(':'); c != std::string::npos)
          {
            type = rest.substr(c + 1);
            rest = rest.substr(0, c);
            trim(type);
          }
        trim(rest);
        insert_face(table,
                    parse_face_id(id, where),
                    FaceInfo{rest, parse_face_type(type, rest, where)},
                    where);
      }
    return table;
  }



  FaceInfo
  unnamed_face(const unsigned int id, const FaceGeometry &geometry)
  {
    return FaceInfo{"face_" + std::to_string(id),
                    geometry.max_normal_deviation < 5. * M_PI / 180. ?
                      FaceType::cap :
                      FaceType::wall};
  }



  std::map<unsigned int, FaceGeometry>
  Surface::face_geometry() const
  {
    std::map<unsigned int, FaceGeometry>         geometry;
    std::map<unsigned int, dealii::Tensor<1, 3>> weighted_centroid;
    std::vector<dealii::Tensor<1, 3>>            unit_normal(triangles.size());
    for (std::size_t t = 0; t < triangles.size(); ++t)
      {
        const auto &a = points[triangles[t][0]];
        const auto &b = points[triangles[t][1]];
        const auto &c = points[triangles[t][2]];
        const auto  n = 0.5 * dealii::cross_product_3d(b - a, c - a);
        auto       &g = geometry[face_id[t]];
        g.area += n.norm();
        g.normal += n;
        ++g.n_triangles;
        weighted_centroid[face_id[t]] += n.norm() * (a + b + c) / 3.;
        unit_normal[t] = n.norm() > 0. ? n / n.norm() : n;
      }
    for (auto &[id, g] : geometry)
      {
        g.centroid = dealii::Point<3>(weighted_centroid[id] / g.area);
        if (g.normal.norm() > 0.)
          g.normal /= g.normal.norm();
      }
    for (std::size_t t = 0; t < triangles.size(); ++t)
      {
        auto        &g         = geometry[face_id[t]];
        const double c         = std::clamp(unit_normal[t] * g.normal, -1., 1.);
        g.max_normal_deviation = std::max(g.max_normal_deviation, std::acos(c));
      }
    return geometry;
  }



  double
  Surface::enclosed_volume() const
  {
    double volume = 0.;
    for (const auto &t : triangles)
      volume += dealii::cross_product_3d(points[t[1]] - points[t[0]],
                                         points[t[2]] - points[t[0]]) *
                (points[t[0]] - dealii::Point<3>()) / 6.;
    return volume;
  }



  unsigned int
  Surface::face_id_of(const std::string &name) const
  {
    std::string known;
    for (const auto &[id, info] : faces)
      {
        if (info.name == name)
          return id;
        known += (known.empty() ? "" : ", ") + info.name;
      }
    AssertThrow(false,
                dealii::ExcMessage("There is no face '" + name +
                                   "'; the faces are: " + known + "."));
    return 0;
  }



  Surface
  read_surface(const std::string &filename, const FaceTable &faces)
  {
    const vtkSmartPointer<vtkPolyData> data =
      read_polydata(filename, "surface file");
    AssertThrow(data != nullptr && data->GetNumberOfPolys() > 0,
                dealii::ExcMessage(filename +
                                   " holds no polygons: is it a VTK XML "
                                   "PolyData (.vtp) surface?"));
    vtkDataArray *model_face_id = data->GetCellData()->GetArray("ModelFaceID");
    AssertThrow(model_face_id != nullptr,
                dealii::ExcMessage(
                  filename + " has no cell array 'ModelFaceID': Kessel needs "
                             "a surface whose faces (wall, inlet and outlet "
                             "caps) are numbered, as SimVascular writes it."));

    Surface surface;
    surface.points          = points_of(data);
    vtkCellArray     *polys = data->GetPolys();
    vtkNew<vtkIdList> ids;
    polys->InitTraversal();
    // Polygons come after vertices and lines in the cell numbering.
    const vtkIdType first_poly =
      data->GetNumberOfVerts() + data->GetNumberOfLines();
    for (vtkIdType c = 0; polys->GetNextCell(ids); ++c)
      {
        AssertThrow(ids->GetNumberOfIds() == 3,
                    dealii::ExcMessage(filename + ": polygon " +
                                       std::to_string(c) + " has " +
                                       std::to_string(ids->GetNumberOfIds()) +
                                       " points; only triangles are "
                                       "supported."));
        const double id = model_face_id->GetTuple1(first_poly + c);
        AssertThrow(id >= 0. && id == std::floor(id),
                    dealii::ExcMessage(filename + ": triangle " +
                                       std::to_string(c) + " has ModelFaceID " +
                                       std::to_string(id) +
                                       " (a non-negative integer is "
                                       "needed)."));
        surface.triangles.push_back(
          {{static_cast<unsigned int>(ids->GetId(0)),
            static_cast<unsigned int>(ids->GetId(1)),
            static_cast<unsigned int>(ids->GetId(2))}});
        surface.face_id.push_back(static_cast<unsigned int>(id));
      }

    // Names: from the table, checked against the faces present.
    const auto geometry = surface.face_geometry();
    for (const auto &[id, info] : faces)
      AssertThrow(geometry.count(id) != 0,
                  dealii::ExcMessage("The face names give face " +
                                     std::to_string(id) + " ('" + info.name +
                                     "'), but " + filename +
                                     " has no triangle with that "
                                     "ModelFaceID."));
    for (const auto &[id, g] : geometry)
      if (const auto f = faces.find(id); f != faces.end())
        surface.faces[id] = f->second;
      else
        surface.faces[id] = unnamed_face(id, g);
    return surface;
  }



  void
  write_surface(const Surface &surface, const std::string &filename)
  {
    vtkNew<vtkPoints> points;
    for (const auto &p : surface.points)
      points->InsertNextPoint(p[0], p[1], p[2]);
    vtkNew<vtkCellArray> polys;
    vtkNew<vtkIntArray>  face_id;
    face_id->SetName("ModelFaceID");
    for (std::size_t t = 0; t < surface.triangles.size(); ++t)
      {
        const vtkIdType ids[3] = {surface.triangles[t][0],
                                  surface.triangles[t][1],
                                  surface.triangles[t][2]};
        polys->InsertNextCell(3, ids);
        face_id->InsertNextValue(surface.face_id[t]);
      }
    vtkNew<vtkPolyData> data;
    data->SetPoints(points);
    data->SetPolys(polys);
    data->GetCellData()->AddArray(face_id);
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(data);
    write_vtk_xml(writer, filename);
  }
} // namespace kessel::network
