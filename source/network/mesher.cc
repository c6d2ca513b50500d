#include <deal.II/base/exceptions.h>

#include <kessel/network/gmsh_session.h>
#include <kessel/network/mesher.h>

#include <gmsh.h>

#include <algorithm>
#include <set>

namespace kessel::network
{
  void
  MeshingOptions::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Meshing");
    prm.declare_entry("Edge size",
                      "0",
                      dealii::Patterns::Double(0.),
                      "Target tetrahedron edge length [cm] in the volume (a "
                      "given surface keeps its triangles); built-in models "
                      "need a positive size.");
    prm.declare_entry("Cap size factor",
                      "1",
                      dealii::Patterns::Double(0.01, 1.),
                      "Edge length on and near the caps as a fraction of "
                      "the edge size [-], to resolve inflow and outflow "
                      "profiles.");
    prm.declare_entry("Elements per circle",
                      "48",
                      dealii::Patterns::Integer(0),
                      "With an edge size: refine curved surfaces of built-in "
                      "models to at least this many edges per full turn "
                      "[-] (0: off).");
    prm.declare_entry("Optimize",
                      "true",
                      dealii::Patterns::Bool(),
                      "Improve the tetrahedra with gmsh's optimiser.");
    prm.leave_subsection();
  }



  void
  MeshingOptions::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Meshing");
    edge_size           = prm.get_double("Edge size");
    cap_size_factor     = prm.get_double("Cap size factor");
    optimize            = prm.get_bool("Optimize");
    elements_per_circle = prm.get_integer("Elements per circle");
    prm.leave_subsection();
  }



  namespace
  {
    void
    set_sizes(const MeshingOptions &options, const std::vector<int> &caps)
    {
      gmsh::option::setNumber("Mesh.Algorithm3D", 1); // Delaunay
      gmsh::option::setNumber("Mesh.Optimize", options.optimize ? 1 : 0);

      if (options.edge_size <= 0.)
        return;
      const double h = options.edge_size;
      gmsh::option::setNumber("Mesh.MeshSizeMax", h);
      gmsh::option::setNumber("Mesh.MeshSizeMin", 0.);
      // Curved walls and circular cap rims: at least this many edges per
      // full turn (the area of a circle with n edges is too small by about
      // (2 pi / n)^2 / 6, 0.3 % for n = 48).
      gmsh::option::setNumber("Mesh.MeshSizeFromCurvature",
                              options.elements_per_circle);
      if (options.cap_size_factor < 1. && !caps.empty())
        {
          // Size hc on the caps, growing to h over a distance of 4 h.
          const double hc       = options.cap_size_factor * h;
          const int    distance = gmsh::model::mesh::field::add("Distance");
          gmsh::model::mesh::field::setNumbers(distance,
                                               "SurfacesList",
                                               std::vector<double>(caps.begin(),
                                                                   caps.end()));
          const int threshold = gmsh::model::mesh::field::add("Threshold");
          gmsh::model::mesh::field::setNumber(threshold, "InField", distance);
          gmsh::model::mesh::field::setNumber(threshold, "SizeMin", hc);
          gmsh::model::mesh::field::setNumber(threshold, "SizeMax", h);
          gmsh::model::mesh::field::setNumber(threshold, "DistMin", 0.);
          gmsh::model::mesh::field::setNumber(threshold, "DistMax", 4. * h);
          gmsh::model::mesh::field::setAsBackgroundMesh(threshold);
        }
    }
  } // namespace



  VolumeMesh
  mesh_current_gmsh_model(const MeshingOptions   &options,
                          const std::vector<int> &cap_surfaces,
                          const std::string      &source)
  {
    try
      {
        set_sizes(options, cap_surfaces);
        gmsh::model::mesh::generate(3);
      }
    catch (...)
      {
        throw_gmsh_error("mesh " + source);
      }
    VolumeMesh mesh = extract_gmsh_mesh(source);
    check_mesh(mesh, "the mesh of " + source);
    return mesh;
  }



  VolumeMesh
  mesh_surface(const Surface &surface, const MeshingOptions &options)
  {
    AssertThrow(surface.enclosed_volume() > 0.,
                dealii::ExcMessage(
                  "The surface encloses a non-positive volume: is it closed "
                  "and are its triangles oriented outwards?"));
    GmshSession session("surface");
    // gmsh tags start at 1; face id f becomes surface tag f + 1.
    std::set<unsigned int> ids(surface.face_id.begin(), surface.face_id.end());
    std::vector<int>       surfaces, caps;
    try
      {
        for (const unsigned int id : ids)
          {
            gmsh::model::addDiscreteEntity(2, id + 1);
            surfaces.push_back(id + 1);
            if (surface.faces.at(id).type == FaceType::cap)
              caps.push_back(id + 1);
          }
        // Every node to the first face using it (gmsh node tags 1-based).
        std::vector<int> owner(surface.points.size(), -1);
        for (std::size_t t = 0; t < surface.triangles.size(); ++t)
          for (const unsigned int v : surface.triangles[t])
            if (owner[v] < 0)
              owner[v] = surface.face_id[t];
        for (const unsigned int id : ids)
          {
            std::vector<std::size_t> node_tags;
            std::vector<double>      coordinates;
            for (std::size_t v = 0; v < surface.points.size(); ++v)
              if (owner[v] == static_cast<int>(id))
                {
                  node_tags.push_back(v + 1);
                  for (unsigned int d = 0; d < 3; ++d)
                    coordinates.push_back(surface.points[v][d]);
                }
            gmsh::model::mesh::addNodes(2, id + 1, node_tags, coordinates);
          }
        for (const unsigned int id : ids)
          {
            std::vector<std::size_t> element_tags, element_nodes;
            for (std::size_t t = 0; t < surface.triangles.size(); ++t)
              if (surface.face_id[t] == id)
                {
                  element_tags.push_back(t + 1);
                  for (const unsigned int v : surface.triangles[t])
                    element_nodes.push_back(v + 1);
                }
            gmsh::model::mesh::addElementsByType(id + 1,
                                                 2,
                                                 element_tags,
                                                 element_nodes);
          }
        // Boundary curves between the faces, so that the faces form a
        // closed shell that bounds a volume.
        gmsh::model::mesh::createTopology(false);
        const int loop   = gmsh::model::geo::addSurfaceLoop(surfaces);
        const int volume = gmsh::model::geo::addVolume({loop});
        gmsh::model::geo::synchronize();
        // Physical tags start at 1 too: face id f is physical group f + 1.
        for (const unsigned int id : ids)
          {
            gmsh::model::addPhysicalGroup(2,
                                          {static_cast<int>(id + 1)},
                                          id + 1);
            gmsh::model::setPhysicalName(2, id + 1, surface.faces.at(id).name);
          }
        gmsh::model::addPhysicalGroup(3, {volume}, 1);
      }
    catch (const dealii::ExceptionBase &)
      {
        throw;
      }
    catch (...)
      {
        throw_gmsh_error("build a model from the surface");
      }
    VolumeMesh mesh = mesh_current_gmsh_model(options, caps, "the surface");
    for (unsigned int &id : mesh.boundary_face_id)
      --id;
    mesh.faces = surface.faces;
    return mesh;
  }
} // namespace kessel::network
