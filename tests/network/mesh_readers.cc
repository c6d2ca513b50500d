// The volume-mesh readers on real SimVascular files and a gmsh mesh: cell
// and node counts, face names and types, and the mesh volume against the
// volume its own boundary encloses (divergence theorem); and the errors for
// a surface without ModelFaceID, an inverted cell and an untagged face.

#include <deal.II/base/exceptions.h>

#include <kessel/network/surface.h>
#include <kessel/network/volume_mesh.h>

#include "expect_error.h"
#include <gmsh.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <iomanip>
#include <iostream>

using namespace kessel::network;

void
summary(const VolumeMesh &mesh)
{
  const auto   s        = compute_statistics(mesh);
  const double enclosed = mesh.boundary_surface().enclosed_volume();
  std::cout << "  " << s.cells << " cells, " << s.nodes << " nodes, volume "
            << std::fixed << std::setprecision(4) << s.volume
            << " cm^3 (boundary encloses it within 1e-10: "
            << (std::abs(s.volume - enclosed) < 1e-10 * s.volume) << ")\n";
  for (const auto &[id, f] : s.faces)
    std::cout << "  face " << id << ' ' << mesh.faces.at(id).name << ' '
              << (mesh.faces.at(id).type == FaceType::cap ? "cap" : "wall")
              << ": " << f.n_triangles << " triangles, area " << f.area
              << " cm^2\n";
  std::cout << std::defaultfloat;
}

int
main()
{
  const std::string data = std::string(KESSEL_DATA);

  std::cout << "svFSI pipe, SimVascular mesh-complete directory\n";
  summary(read_volume_mesh(data + "/svfsi-pipe-rcr/mesh-complete"));

  std::cout << "SimVascular demo mesh, .vtu + surface .vtp + .mdl\n";
  const std::string demo = data + "/simvascular-demo/";
  summary(read_volume_mesh(demo + "demo-mesh.vtu",
                           demo + "demo-mesh-surface.vtp",
                           read_face_table(demo + "demo.mdl")));

  // A gmsh box with physical surfaces.
  {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::model::add("box");
    gmsh::model::occ::addBox(0, 0, 0, 2, 1, 1);
    gmsh::model::occ::synchronize();
    gmsh::vectorpair surfaces;
    gmsh::model::getEntities(surfaces, 2);
    std::vector<int> walls;
    for (const auto &[dim, tag] : surfaces)
      {
        double x, y, z;
        gmsh::model::occ::getCenterOfMass(dim, tag, x, y, z);
        if (std::abs(x) < 1e-12 || std::abs(x - 2.) < 1e-12)
          {
            const int id = x < 1. ? 2 : 3;
            gmsh::model::addPhysicalGroup(2, {tag}, id);
            gmsh::model::setPhysicalName(2, id, x < 1. ? "inlet" : "outlet");
          }
        else
          walls.push_back(tag);
      }
    gmsh::model::addPhysicalGroup(2, walls, 1);
    gmsh::model::setPhysicalName(2, 1, "wall");
    gmsh::model::addPhysicalGroup(3, {1}, 1);
    gmsh::option::setNumber("Mesh.MeshSizeMax", 0.25);
    gmsh::model::mesh::generate(3);
    gmsh::write("box.msh");
    gmsh::finalize();
  }
  std::cout << "gmsh box 2 x 1 x 1 cm, .msh with physical groups\n";
  const VolumeMesh box = read_volume_mesh("box.msh");
  const auto       s   = compute_statistics(box);
  std::cout << "  volume " << std::fixed << std::setprecision(10) << s.volume
            << " cm^3, faces";
  for (const auto &[id, f] : s.faces)
    std::cout << ' ' << id << ':' << box.faces.at(id).name << " area "
              << f.area;
  std::cout << std::defaultfloat << '\n';

  // Errors.
  {
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0, 0, 0);
    points->InsertNextPoint(1, 0, 0);
    points->InsertNextPoint(0, 1, 0);
    vtkNew<vtkCellArray> polys;
    const vtkIdType      ids[3] = {0, 1, 2};
    polys->InsertNextCell(3, ids);
    vtkNew<vtkPolyData> surface;
    surface->SetPoints(points);
    surface->SetPolys(polys);
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(surface);
    writer->SetFileName("no-face-id.vtp");
    writer->Write();
  }
  expect_error("surface without ModelFaceID",
               [] { read_surface("no-face-id.vtp"); });
  expect_error("missing mesh file", [] { read_volume_mesh("missing.msh"); });

  VolumeMesh inverted = box;
  std::swap(inverted.cells[4 * 7], inverted.cells[4 * 7 + 1]);
  expect_error("inverted cell", [&] { check_mesh(inverted, "box.msh"); });

  VolumeMesh untagged = box;
  for (unsigned int f = untagged.n_boundary_faces(); f-- > 0;)
    if (untagged.boundary_face_id[f] == 3)
      {
        untagged.boundary_faces.erase(untagged.boundary_faces.begin() + 3 * f,
                                      untagged.boundary_faces.begin() + 3 * f +
                                        3);
        untagged.boundary_face_id.erase(untagged.boundary_face_id.begin() + f);
      }
  expect_error("outlet faces untagged",
               [&] { check_mesh(untagged, "box.msh"); });

  expect_error("face table naming a face twice",
               [] { parse_face_table("1: wall, 2: inlet, 3: inlet"); });
}
