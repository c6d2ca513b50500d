#include <deal.II/base/exceptions.h>

#include <kessel/network/centerline.h>
#include <kessel/network/vtk_io.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace kessel::network
{
  double
  Branch::length() const
  {
    return arc_length.empty() ? 0. : arc_length.back();
  }



  unsigned int
  Centerline::inlet_branch() const
  {
    for (unsigned int b = 0; b < branches.size(); ++b)
      if (branches[b].parent < 0)
        return b;
    AssertThrow(false,
                dealii::ExcMessage("The centreline has no inlet branch."));
    return 0;
  }



  std::vector<unsigned int>
  Centerline::outlet_branches() const
  {
    std::vector<unsigned int> outlets;
    for (unsigned int b = 0; b < branches.size(); ++b)
      if (branches[b].children.empty())
        outlets.push_back(b);
    return outlets;
  }



  void
  internal::compute_tangents(Branch &branch)
  {
    const std::size_t n = branch.points.size();
    branch.tangent.clear();
    for (std::size_t k = 0; k < n; ++k)
      {
        const auto           a = branch.points[k > 0 ? k - 1 : 0];
        const auto           b = branch.points[k + 1 < n ? k + 1 : n - 1];
        dealii::Tensor<1, 3> t = b - a;
        branch.tangent.push_back(t.norm() > 0. ? t / t.norm() : t);
      }
  }



  Centerline
  read_centerline(const std::string                     &filename,
                  const std::optional<dealii::Point<3>> &inlet_hint)
  {
    const vtkSmartPointer<vtkPolyData> data =
      read_polydata(filename, "centreline file");
    AssertThrow(data != nullptr && data->GetNumberOfPoints() > 1,
                dealii::ExcMessage(filename +
                                   " holds no points: is it a VTK XML "
                                   "PolyData (.vtp) centreline?"));
    vtkPointData *point_data = data->GetPointData();
    if (point_data->GetArray("BranchId") == nullptr &&
        (data->GetCellData()->GetArray("GroupIds") != nullptr ||
         point_data->GetArray("GroupIds") != nullptr))
      return internal::read_grouped_centerline(data, filename, inlet_hint);
    auto array = [&](const char *name, const bool required) {
      vtkDataArray *a = point_data->GetArray(name);
      AssertThrow(a != nullptr || !required,
                  dealii::ExcMessage(
                    filename + " has no point array '" + name +
                    "': a VMTK/SimVascular centreline with its branches "
                    "split is needed (BranchId, or the grouped layout of "
                    "vmtkbranchextractor: GroupIds, CenterlineIds, TractIds, "
                    "Blanking)."));
      return a;
    };
    vtkDataArray *branch_id = array("BranchId", true);
    vtkDataArray *area      = array("CenterlineSectionArea", false);
    vtkDataArray *radius    = array("MaximumInscribedSphereRadius", false);
    AssertThrow(area != nullptr || radius != nullptr,
                dealii::ExcMessage(filename +
                                   " has neither CenterlineSectionArea nor "
                                   "MaximumInscribedSphereRadius."));

    // The centreline as a graph (SimVascular stores 2-point line cells,
    // VMTK polylines; both are consecutive point pairs), traversed from the
    // inlet: the end point with the smallest Path (arc length from the
    // inlet), or the first end point without Path.
    const vtkIdType                     n_points = data->GetNumberOfPoints();
    std::vector<std::vector<vtkIdType>> neighbours(n_points);
    vtkCellArray                       *lines = data->GetLines();
    AssertThrow(lines != nullptr && lines->GetNumberOfCells() > 0,
                dealii::ExcMessage(filename + " has no lines."));
    vtkNew<vtkIdList> ids;
    lines->InitTraversal();
    while (lines->GetNextCell(ids))
      for (vtkIdType i = 0; i + 1 < ids->GetNumberOfIds(); ++i)
        {
          neighbours[ids->GetId(i)].push_back(ids->GetId(i + 1));
          neighbours[ids->GetId(i + 1)].push_back(ids->GetId(i));
        }
    vtkDataArray                       *path        = array("Path", false);
    vtkIdType                           inlet       = -1;
    const std::vector<dealii::Point<3>> coordinates = points_of(data);
    for (vtkIdType p = 0; p < n_points; ++p)
      if (neighbours[p].size() == 1 &&
          (inlet < 0 ||
           (path != nullptr && path->GetTuple1(p) < path->GetTuple1(inlet)) ||
           (path == nullptr && inlet_hint &&
            coordinates[p].distance(*inlet_hint) <
              coordinates[inlet].distance(*inlet_hint))))
        inlet = p;
    AssertThrow(inlet >= 0,
                dealii::ExcMessage(filename + ": the centreline has no end "
                                              "point (is it closed?)."));

    // Breadth-first from the inlet: distance along the tree, and for every
    // point the last branch upstream of it (links parent -> child branch).
    std::vector<double>    distance(n_points, -1.);
    std::vector<int>       upstream(n_points, -1);
    std::vector<vtkIdType> queue{inlet};
    std::map<int, std::vector<std::pair<double, vtkIdType>>> branch_points;
    std::set<std::pair<int, int>>                            links;
    auto point      = [&](const vtkIdType p) { return coordinates[p]; };
    distance[inlet] = 0.;
    for (std::size_t q = 0; q < queue.size(); ++q)
      {
        const vtkIdType p = queue[q];
        const int       b = static_cast<int>(branch_id->GetTuple1(p));
        if (b >= 0)
          {
            branch_points[b].emplace_back(distance[p], p);
            if (upstream[p] >= 0 && upstream[p] != b)
              links.insert({upstream[p], b});
          }
        const int passed_on = b >= 0 ? b : upstream[p];
        for (const vtkIdType n : neighbours[p])
          if (distance[n] < 0.)
            {
              distance[n] = distance[p] + point(p).distance(point(n));
              upstream[n] = passed_on;
              queue.push_back(n);
            }
      }
    AssertThrow(!branch_points.empty(),
                dealii::ExcMessage(filename +
                                   ": every point has BranchId -1."));
    for (auto &[b, points] : branch_points)
      std::sort(points.begin(), points.end());

    Centerline         centerline;
    std::map<int, int> index_of;
    for (const auto &[id, points] : branch_points)
      {
        Branch branch;
        branch.id = id;
        double s  = 0.;
        for (std::size_t k = 0; k < points.size(); ++k)
          {
            const vtkIdType        id_k = points[k].second;
            const dealii::Point<3> p    = point(id_k);
            if (k > 0)
              s += p.distance(branch.points.back());
            branch.points.push_back(p);
            branch.arc_length.push_back(s);
            branch.distance_from_inlet.push_back(points[k].first);
            if (path != nullptr)
              branch.path.push_back(path->GetTuple1(id_k));
            // One of the two arrays is present; the other follows from it.
            const double A = area != nullptr ? area->GetTuple1(id_k) : 0.;
            const double r =
              radius != nullptr ? radius->GetTuple1(id_k) : std::sqrt(A / M_PI);
            branch.radius.push_back(r);
            branch.area.push_back(area != nullptr ? A : M_PI * r * r);
          }
        internal::compute_tangents(branch);
        index_of[id] = centerline.branches.size();
        centerline.branches.push_back(branch);
      }
    for (const auto &[parent, child] : links)
      {
        auto &c = centerline.branches[index_of[child]];
        AssertThrow(c.parent < 0 || c.parent == index_of[parent],
                    dealii::ExcMessage(filename + ": branch " +
                                       std::to_string(child) +
                                       " has two upstream branches."));
        c.parent = index_of[parent];
        centerline.branches[index_of[parent]].children.push_back(
          index_of[child]);
      }
    return centerline;
  }


  void
  write_centerline(const Centerline &centerline, const std::string &filename)
  {
    vtkNew<vtkPoints>      points;
    vtkNew<vtkCellArray>   lines;
    vtkNew<vtkIntArray>    branch_id;
    vtkNew<vtkDoubleArray> area, radius, path, normal;
    branch_id->SetName("BranchId");
    area->SetName("CenterlineSectionArea");
    radius->SetName("MaximumInscribedSphereRadius");
    path->SetName("Path");
    normal->SetName("CenterlineSectionNormal");
    normal->SetNumberOfComponents(3);
    // VMTK's remaining arrays: no bifurcation regions (every point is on
    // a branch), CenterlineId one component per inlet-to-outlet line (1 on
    // the branches it runs through), GlobalNodeId the point index.
    vtkNew<vtkIntArray> bifurcation_id, centerline_id, global_id;
    bifurcation_id->SetName("BifurcationId");
    centerline_id->SetName("CenterlineId");
    global_id->SetName("GlobalNodeId");
    const auto outlets = centerline.outlet_branches();
    centerline_id->SetNumberOfComponents(outlets.size());
    std::vector<std::vector<int>> on_line(centerline.branches.size(),
                                          std::vector<int>(outlets.size(), 0));
    for (std::size_t k = 0; k < outlets.size(); ++k)
      for (int b = outlets[k]; b >= 0; b = centerline.branches[b].parent)
        on_line[b][k] = 1;
    std::vector<vtkIdType> last(centerline.branches.size(), -1);
    // Parents before children: branches in breadth-first order.
    std::vector<unsigned int> order{centerline.inlet_branch()};
    for (std::size_t i = 0; i < order.size(); ++i)
      for (const int c : centerline.branches[order[i]].children)
        order.push_back(c);
    for (const unsigned int b : order)
      {
        const Branch &branch   = centerline.branches[b];
        vtkIdType     previous = branch.parent >= 0 ? last[branch.parent] : -1;
        for (std::size_t k = 0; k < branch.points.size(); ++k)
          {
            const auto     &p  = branch.points[k];
            const vtkIdType id = points->InsertNextPoint(p[0], p[1], p[2]);
            branch_id->InsertNextValue(branch.id);
            bifurcation_id->InsertNextValue(-1);
            global_id->InsertNextValue(id);
            for (std::size_t c = 0; c < outlets.size(); ++c)
              centerline_id->InsertNextValue(on_line[b][c]);
            area->InsertNextValue(branch.area[k]);
            radius->InsertNextValue(branch.radius[k]);
            path->InsertNextValue(branch.distance_from_inlet[k]);
            normal->InsertNextTuple3(branch.tangent[k][0],
                                     branch.tangent[k][1],
                                     branch.tangent[k][2]);
            if (previous >= 0)
              {
                const vtkIdType line[2] = {previous, id};
                lines->InsertNextCell(2, line);
              }
            previous = id;
          }
        last[b] = previous;
      }
    vtkNew<vtkPolyData> data;
    data->SetPoints(points);
    data->SetLines(lines);
    for (vtkDataArray *a : {static_cast<vtkDataArray *>(branch_id),
                            static_cast<vtkDataArray *>(area),
                            static_cast<vtkDataArray *>(radius),
                            static_cast<vtkDataArray *>(path),
                            static_cast<vtkDataArray *>(normal),
                            static_cast<vtkDataArray *>(bifurcation_id),
                            static_cast<vtkDataArray *>(centerline_id),
                            static_cast<vtkDataArray *>(global_id)})
      data->GetPointData()->AddArray(a);
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(data);
    write_vtk_xml(writer, filename);
  }
} // namespace kessel::network
