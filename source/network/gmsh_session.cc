#include <deal.II/base/exceptions.h>

#include <kessel/network/gmsh_session.h>
#include <kessel/network/vtk_io.h>

#include <gmsh.h>

#include <unordered_map>

namespace kessel::network
{
  namespace
  {
    bool in_use = false;
  }



  GmshSession::GmshSession(const std::string &model_name)
  {
    AssertThrow(!in_use, dealii::ExcMessage("gmsh is already in use."));
    gmsh::initialize(0, nullptr, false);
    in_use = true;
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.Verbosity", 1);
    // Errors thrown inside gmsh's OpenMP regions terminate the process.
    gmsh::option::setNumber("General.NumThreads", 1);
    gmsh::option::setNumber("Mesh.MaxNumThreads2D", 1);
    gmsh::option::setNumber("Mesh.MaxNumThreads3D", 1);
    gmsh::model::add(model_name);
  }



  GmshSession::~GmshSession()
  {
    gmsh::finalize();
    in_use = false;
  }


  void
  throw_gmsh_error(const std::string &what)
  {
    std::string error;
    gmsh::logger::getLastError(error);
    throw dealii::ExcMessage("gmsh failed to " + what +
                             (error.empty() ? "." : ": " + error));
  }



  VolumeMesh
  extract_gmsh_mesh(const std::string &source)
  {
    // gmsh's hexahedron and quad numbering are VTK's.
    VolumeMesh mesh;
    try
      {
        std::vector<std::size_t> tags;
        std::vector<double>      coordinates, parametric;
        gmsh::model::mesh::getNodes(tags, coordinates, parametric);
        std::unordered_map<std::size_t, unsigned int> index;
        for (std::size_t i = 0; i < tags.size(); ++i)
          {
            index[tags[i]] = i;
            mesh.points.emplace_back(coordinates[3 * i],
                                     coordinates[3 * i + 1],
                                     coordinates[3 * i + 2]);
          }
        std::vector<std::size_t> elements, nodes;
        // gmsh element types: 4 tetrahedron, 5 hexahedron, 2 triangle,
        // 3 quadrangle.
        gmsh::model::mesh::getElementsByType(4, elements, nodes);
        if (elements.empty())
          {
            gmsh::model::mesh::getElementsByType(5, elements, nodes);
            mesh.vertices_per_cell = 8;
            mesh.vertices_per_face = 4;
          }
        AssertThrow(!elements.empty(),
                    dealii::ExcMessage(source +
                                       " has no tetrahedra or hexahedra."));
        const unsigned int nc = mesh.vertices_per_cell;
        for (std::size_t e = 0; e < elements.size(); ++e)
          for (unsigned int i = 0; i < nc; ++i)
            mesh.cells.push_back(
              index.at(nodes[nc * e + (nc == 8 ? vtk_hex_order[i] : i)]));
        gmsh::vectorpair groups;
        gmsh::model::getPhysicalGroups(groups, 2);
        AssertThrow(!groups.empty(),
                    dealii::ExcMessage(
                      source + " has no physical surfaces: the faces (wall, "
                               "inlet, outlets) must be physical groups."));
        const unsigned int nf = mesh.vertices_per_face;
        for (const auto &[dim, tag] : groups)
          {
            std::string name;
            gmsh::model::getPhysicalName(dim, tag, name);
            if (name.empty())
              name = "face_" + std::to_string(tag);
            mesh.faces[tag] = FaceInfo{name, face_type_from_name(name)};
            std::vector<int> entities;
            gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
            for (const int entity : entities)
              {
                // gmsh 4.8 fills, but does not clear, non-empty vectors.
                elements.clear();
                nodes.clear();
                gmsh::model::mesh::getElementsByType(nf == 3 ? 2 : 3,
                                                     elements,
                                                     nodes,
                                                     entity);
                for (std::size_t e = 0; e < elements.size(); ++e)
                  {
                    for (unsigned int i = 0; i < nf; ++i)
                      mesh.boundary_faces.push_back(index.at(
                        nodes[nf * e + (nf == 4 ? vtk_quad_order[i] : i)]));
                    mesh.boundary_face_id.push_back(tag);
                  }
              }
          }
      }
    catch (const dealii::ExceptionBase &)
      {
        throw;
      }
    catch (...)
      {
        throw_gmsh_error("read the mesh of " + source);
      }
    return mesh;
  }
} // namespace kessel::network
