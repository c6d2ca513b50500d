#include <deal.II/base/exceptions.h>

#include <kessel/network/gmsh_session.h>
#include <kessel/network/mesher.h>
#include <kessel/network/surface_cleanup.h>

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <map>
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
    prm.declare_entry("Remesh surface",
                      "false",
                      dealii::Patterns::Bool(),
                      "Remesh a given surface at the Edge size [cm] instead "
                      "of keeping its triangles: edges shorter than a tenth "
                      "of it are collapsed and every face is meshed again "
                      "on the surface (faces and names kept, the geometry "
                      "moves by less than a tenth of an edge). Segmented "
                      "surfaces carry edges of 1e-3 cm and less that make "
                      "sliver tetrahedra (quality < 0.01) when kept.");
    prm.leave_subsection();
  }



  void
  MeshingOptions::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Meshing");
    edge_size           = prm.get_double("Edge size");
    cap_size_factor     = prm.get_double("Cap size factor");
    optimize            = prm.get_bool("Optimize");
    remesh_surface      = prm.get_bool("Remesh surface");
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
      // (Not on remeshed patches: there it follows the facets' noise.)
      gmsh::option::setNumber("Mesh.MeshSizeFromCurvature",
                              options.remesh_surface ?
                                0 :
                                options.elements_per_circle);
      if (options.remesh_surface)
        // MeshAdapt: the default (Frontal-Delaunay) leaves poor triangles
        // on the parametrised patches (quality 0.05 against 0.12).
        gmsh::option::setNumber("Mesh.Algorithm", 1);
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
        // A failed remesh aborts the process unless gmsh is told not to;
        // then generate() returns and the missing tetrahedra say it.
        if (options.remesh_surface)
          gmsh::option::setNumber("General.AbortOnError", 0);
        gmsh::model::mesh::generate(3);
      }
    catch (...)
      {
        throw_gmsh_error("mesh " + source);
      }
    VolumeMesh mesh;
    try
      {
        mesh = extract_gmsh_mesh(source);
      }
    catch (const dealii::ExceptionBase &)
      {
        if (!options.remesh_surface)
          throw;
        throw_gmsh_error("remesh " + source +
                         " (try another Edge size, or Remesh surface = "
                         "false)");
      }
    check_mesh(mesh, "the mesh of " + source);
    return mesh;
  }



  VolumeMesh
  mesh_surface(const Surface &given, const MeshingOptions &options)
  {
    // An open surface (a face missing, a hole) bounds no volume: say where.
    {
      std::map<std::pair<unsigned int, unsigned int>, unsigned int> edges;
      for (std::size_t t = 0; t < given.triangles.size(); ++t)
        for (unsigned int k = 0; k < 3; ++k)
          {
            const unsigned int a = given.triangles[t][k];
            const unsigned int b = given.triangles[t][(k + 1) % 3];
            ++edges[{std::min(a, b), std::max(a, b)}];
          }
      std::map<unsigned int, unsigned int> open_edges;
      for (std::size_t t = 0; t < given.triangles.size(); ++t)
        for (unsigned int k = 0; k < 3; ++k)
          {
            const unsigned int a = given.triangles[t][k];
            const unsigned int b = given.triangles[t][(k + 1) % 3];
            if (edges[{std::min(a, b), std::max(a, b)}] == 1)
              ++open_edges[given.face_id[t]];
          }
      if (!open_edges.empty())
        {
          std::string where;
          for (const auto &[id, n] : open_edges)
            where += (where.empty() ? "" : ", ") +
                     (given.faces.count(id) ? given.faces.at(id).name :
                                              "face " + std::to_string(id)) +
                     " (" + std::to_string(n) + ")";
          AssertThrow(false,
                      dealii::ExcMessage(
                        "The surface is not closed: edges of only one "
                        "triangle on " +
                        where +
                        ". A face (a cap?) is missing or the surface has a "
                        "hole."));
        }
    }
    AssertThrow(given.enclosed_volume() > 0.,
                dealii::ExcMessage(
                  "The surface encloses a non-positive volume: is it closed "
                  "and are its triangles oriented outwards?"));
    AssertThrow(!options.remesh_surface || options.edge_size > 0.,
                dealii::ExcMessage("Meshing/Remesh surface needs a positive "
                                   "Edge size [cm], the size to remesh at."));
    const Surface surface =
      options.remesh_surface ?
        collapse_short_edges(given, 0.1 * options.edge_size) :
        given;
    GmshSession session("surface");
    // gmsh tags start at 1; face id f becomes surface tag f + 1, triangle
    // t element tag t + 1.
    std::set<unsigned int> ids(surface.face_id.begin(), surface.face_id.end());
    std::vector<int>       surfaces, caps;
    std::map<unsigned int, std::vector<int>> entities_of_face;
    try
      {
        for (const unsigned int id : ids)
          gmsh::model::addDiscreteEntity(2, id + 1);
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
        if (options.remesh_surface)
          {
            // Patches gmsh can parametrise (a wall with holes is not one),
            // split by angle but never across the face rims just made;
            // then their parametrisations, on which generate() remeshes.
            // (gmsh must not abort the process if this fails either.)
            gmsh::option::setNumber("General.AbortOnError", 0);
            gmsh::model::mesh::classifySurfaces(40. * M_PI / 180.,
                                                true,
                                                true,
                                                M_PI);
            gmsh::model::mesh::createGeometry();
          }
        // Each gmsh surface belongs to the face of its triangles (their
        // element tags survive the classification).
        gmsh::vectorpair entities;
        gmsh::model::getEntities(entities, 2);
        for (const auto &[dim, tag] : entities)
          {
            std::vector<std::size_t> element_tags, element_nodes;
            gmsh::model::mesh::getElementsByType(2,
                                                 element_tags,
                                                 element_nodes,
                                                 tag);
            if (element_tags.empty())
              continue;
            const unsigned int id = surface.face_id.at(element_tags[0] - 1);
            entities_of_face[id].push_back(tag);
            surfaces.push_back(tag);
            if (surface.faces.at(id).type == FaceType::cap)
              caps.push_back(tag);
          }
        const int loop   = gmsh::model::geo::addSurfaceLoop(surfaces);
        const int volume = gmsh::model::geo::addVolume({loop});
        gmsh::model::geo::synchronize();
        // Physical tags start at 1 too: face id f is physical group f + 1.
        for (const auto &[id, tags] : entities_of_face)
          {
            gmsh::model::addPhysicalGroup(2, tags, id + 1);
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
