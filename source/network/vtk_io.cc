#include <deal.II/base/exceptions.h>

#include <kessel/base/atomic_file.h>
#include <kessel/network/vtk_io.h>

#include <vtkXMLPolyDataReader.h>

#include <filesystem>

namespace kessel::network
{
  void
  require_file(const std::string &filename, const std::string &what)
  {
    AssertThrow(std::filesystem::exists(filename),
                dealii::ExcMessage("The " + what + " '" + filename +
                                   "' does not exist."));
  }



  vtkSmartPointer<vtkPolyData>
  read_polydata(const std::string &filename, const std::string &what)
  {
    require_file(filename, what);
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(filename.c_str());
    reader->Update();
    return reader->GetOutput();
  }



  std::vector<dealii::Point<3>>
  points_of(vtkPointSet *data)
  {
    std::vector<dealii::Point<3>> points(data->GetNumberOfPoints());
    for (vtkIdType p = 0; p < data->GetNumberOfPoints(); ++p)
      {
        double x[3];
        data->GetPoint(p, x);
        points[p] = dealii::Point<3>(x[0], x[1], x[2]);
      }
    return points;
  }



  void
  write_vtk_xml(vtkXMLWriter *writer, const std::string &filename)
  {
    writer->SetWriteToOutputString(true);
    writer->Write();
    base::AtomicFile file(filename);
    file.stream() << writer->GetOutputString();
    file.commit();
  }
} // namespace kessel::network
