#ifndef KESSEL_NETWORK_VTK_IO_H
#define KESSEL_NETWORK_VTK_IO_H

#include <deal.II/base/point.h>

#include <vtkPointSet.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLWriter.h>

#include <string>
#include <vector>

namespace kessel::network
{
  /// VTK's (and gmsh's) vertex order of a hexahedron and of a quad against
  /// deal.II's lexicographic one; each map is its own inverse.
  inline constexpr unsigned int vtk_hex_order[8]  = {0, 1, 3, 2, 4, 5, 7, 6};
  inline constexpr unsigned int vtk_quad_order[4] = {0, 1, 3, 2};

  /// Throws "The <what> '<filename>' does not exist." if it does not.
  void
  require_file(const std::string &filename, const std::string &what);

  /// Reads a VTK XML PolyData file (require_file() first).
  vtkSmartPointer<vtkPolyData>
  read_polydata(const std::string &filename, const std::string &what);

  /// The points of @p data as deal.II points.
  std::vector<dealii::Point<3>>
  points_of(vtkPointSet *data);

  /// Runs @p writer (its input set) into a string and writes that to
  /// @p filename atomically.
  void
  write_vtk_xml(vtkXMLWriter *writer, const std::string &filename);
} // namespace kessel::network

#endif
