#include <deal.II/base/exceptions.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/manifold_lib.h>

#include <kessel/network/builtin_models.h>
#include <kessel/network/gmsh_session.h>
#include <kessel/network/triangulation.h>

#include <gmsh.h>

#include <cmath>
#include <functional>

namespace kessel::network
{
  namespace
  {
    using Curve = std::function<dealii::Point<3>(double)>;

    const char *aorta_branch_names[] = {"outlet_brachiocephalic",
                                        "outlet_left_carotid",
                                        "outlet_left_subclavian"};

    /// Appends a branch along @p curve (arc-length parametrised, s in
    /// [0, length]) with constant @p radius to @p centerline.
    unsigned int
    add_branch(Centerline  &centerline,
               const int    parent,
               const Curve &curve,
               const double length,
               const double radius,
               const double spacing)
    {
      Branch b;
      b.id     = centerline.branches.size();
      b.parent = parent;
      const double start =
        parent < 0 ? 0. :
                     centerline.branches[parent].distance_from_inlet.back();
      const unsigned int n = std::max(2., std::ceil(length / spacing));
      for (unsigned int k = 0; k <= n; ++k)
        {
          const double s = length * k / n;
          b.points.push_back(curve(s));
          b.arc_length.push_back(s);
          b.distance_from_inlet.push_back(start + s);
          b.radius.push_back(radius);
          b.area.push_back(M_PI * radius * radius);
          const double         h = 1e-6 * length;
          dealii::Tensor<1, 3> t =
            curve(std::min(s + h, length)) - curve(std::max(s - h, 0.));
          b.tangent.push_back(t / t.norm());
        }
      if (parent >= 0)
        centerline.branches[parent].children.push_back(b.id);
      centerline.branches.push_back(b);
      return b.id;
    }

    Curve
    line(const dealii::Point<3> &a, const dealii::Tensor<1, 3> &direction)
    {
      const dealii::Tensor<1, 3> d = direction / direction.norm();
      return [a, d](const double s) { return a + s * d; };
    }

    /// Arch centreline point at angle phi (rad) from its ascending end.
    dealii::Point<3>
    arch_point(const BuiltinGeometry &g, const double phi)
    {
      return dealii::Point<3>(g.arch_radius * (1. - std::cos(phi)),
                              0.,
                              g.ascending_length +
                                g.arch_radius * std::sin(phi));
    }

    dealii::Tensor<1, 3>
    daughter_direction(const BuiltinGeometry &g, const double sign)
    {
      const double a = g.angle * M_PI / 180.;
      return dealii::Tensor<1, 3>({sign * std::sin(a), 0., std::cos(a)});
    }

    /// Tree: where side branch @p k leaves the trunk axis, and its
    /// direction (the daughter angle from +z, turned by the golden angle
    /// from one branch to the next so that neighbours stay apart).
    dealii::Point<3>
    tree_branch_point(const BuiltinGeometry &g, const unsigned int k)
    {
      return dealii::Point<3>(0., 0., g.length * (k + 1.) / g.tree_outlets);
    }

    dealii::Tensor<1, 3>
    tree_branch_direction(const BuiltinGeometry &g, const unsigned int k)
    {
      const double a     = g.angle * M_PI / 180.;
      const double theta = k * M_PI * (3. - std::sqrt(5.));
      return dealii::Tensor<1, 3>({std::sin(a) * std::cos(theta),
                                   std::sin(a) * std::sin(theta),
                                   std::cos(a)});
    }

    std::string
    tree_outlet_name(const unsigned int k)
    {
      const std::string n = std::to_string(k + 1);
      return "outlet_" + std::string(n.size() < 2 ? 2 - n.size() : 0, '0') + n;
    }
  } // namespace



  bool
  is_builtin_model(const std::string &name)
  {
    return name == "cylinder" || name == "bifurcation" || name == "aorta" ||
           name == "tree";
  }



  void
  BuiltinGeometry::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Built-in model");
    prm.declare_entry("Model",
                      "cylinder",
                      dealii::Patterns::Selection(
                        "cylinder|bifurcation|aorta|tree"),
                      "Built-in geometry: a straight cylinder, a "
                      "Y-bifurcation, an aorta-like arch with three "
                      "supra-aortic branches, or a tree of many outlets "
                      "(a trunk with Tree outlets - 1 side branches; inlet "
                      "at the origin, along +z).");
    prm.declare_entry("Radius",
                      "0.5",
                      dealii::Patterns::Double(0.),
                      "Radius of the cylinder, the bifurcation's parent, "
                      "the aorta and the tree's trunk [cm].");
    prm.declare_entry("Length",
                      "10",
                      dealii::Patterns::Double(0.),
                      "Length of the cylinder, of the bifurcation's "
                      "parent and of the tree's trunk [cm].");
    prm.declare_entry("Daughter radius",
                      "0.35",
                      dealii::Patterns::Double(0.),
                      "Radius of the bifurcation's daughters and of the "
                      "tree's side branches [cm].");
    prm.declare_entry("Daughter length",
                      "6",
                      dealii::Patterns::Double(0.),
                      "Length of the daughters (side branches) from the "
                      "parent's axis [cm].");
    prm.declare_entry("Daughter angle",
                      "30",
                      dealii::Patterns::Double(0., 80.),
                      "Angle between each daughter (side branch) and the "
                      "parent axis [degrees].");
    prm.declare_entry("Tree outlets",
                      "32",
                      dealii::Patterns::Integer(2, 200),
                      "Tree: outlets, the trunk's end and Tree outlets - 1 "
                      "side branches evenly spaced along it [-].");
    prm.declare_entry("Ascending length",
                      "5",
                      dealii::Patterns::Double(0.),
                      "Aorta: length of the ascending aorta [cm].");
    prm.declare_entry("Arch radius",
                      "3",
                      dealii::Patterns::Double(0.),
                      "Aorta: radius of the arch centreline [cm].");
    prm.declare_entry("Descending length",
                      "15",
                      dealii::Patterns::Double(0.),
                      "Aorta: length of the descending aorta [cm].");
    prm.declare_entry("Branch angles",
                      "60, 90, 115",
                      dealii::Patterns::List(dealii::Patterns::Double(0., 180.),
                                             3,
                                             3),
                      "Aorta: positions of the brachiocephalic, left carotid "
                      "and left subclavian arteries on the arch [degrees "
                      "from its ascending end].");
    prm.declare_entry("Branch radii",
                      "0.6, 0.35, 0.4",
                      dealii::Patterns::List(dealii::Patterns::Double(0.),
                                             3,
                                             3),
                      "Aorta: radii of the three branches [cm].");
    prm.declare_entry("Branch lengths",
                      "4, 4.5, 4",
                      dealii::Patterns::List(dealii::Patterns::Double(0.),
                                             3,
                                             3),
                      "Aorta: lengths of the three branches from the arch "
                      "centreline [cm].");
    prm.leave_subsection();
  }



  void
  BuiltinGeometry::parse_parameters(dealii::ParameterHandler &prm)
  {
    auto doubles = [&](const std::string &entry) {
      std::vector<double> v;
      for (const auto &s : dealii::Utilities::split_string_list(prm.get(entry)))
        v.push_back(dealii::Utilities::string_to_double(s));
      return v;
    };
    prm.enter_subsection("Built-in model");
    model             = prm.get("Model");
    radius            = prm.get_double("Radius");
    length            = prm.get_double("Length");
    daughter_radius   = prm.get_double("Daughter radius");
    daughter_length   = prm.get_double("Daughter length");
    tree_outlets      = prm.get_integer("Tree outlets");
    angle             = prm.get_double("Daughter angle");
    ascending_length  = prm.get_double("Ascending length");
    arch_radius       = prm.get_double("Arch radius");
    descending_length = prm.get_double("Descending length");
    branch_angles     = doubles("Branch angles");
    branch_radii      = doubles("Branch radii");
    branch_lengths    = doubles("Branch lengths");
    prm.leave_subsection();
    check();
    AssertThrow(model != "bifurcation" || daughter_radius <= radius,
                dealii::ExcMessage("Built-in model: the daughter radius must "
                                   "not exceed the parent radius."));
    for (unsigned int k = 0; k < 3; ++k)
      AssertThrow(model != "aorta" ||
                    (branch_radii[k] < radius &&
                     branch_lengths[k] > radius + branch_radii[k]),
                  dealii::ExcMessage("Built-in model: each aortic branch must "
                                     "be thinner than the aorta and longer "
                                     "than the aortic radius."));
  }



  void
  BuiltinGeometry::check() const
  {
    if (model != "tree")
      return;
    // The last side branch must leave the trunk wall below its end cap.
    const double a    = angle * M_PI / 180.;
    const double exit = length * (tree_outlets - 1.) / tree_outlets +
                        radius / std::tan(a) + daughter_radius / std::sin(a);
    AssertThrow(daughter_radius < radius &&
                  daughter_length > radius / std::sin(a) + daughter_radius &&
                  length / tree_outlets > 2. * daughter_radius / std::sin(a) &&
                  exit < length,
                dealii::ExcMessage(
                  "Built-in model: the tree's side branches must be thinner "
                  "than the trunk (Daughter radius < Radius), reach beyond "
                  "its wall (Daughter length), be spaced along it by more "
                  "than their width (Length / Tree outlets) and the last "
                  "must leave it below its end (it leaves at z = " +
                  std::to_string(exit) + " cm, the trunk ends at " +
                  std::to_string(length) + " cm)."));
  }



  FaceTable
  BuiltinGeometry::faces() const
  {
    FaceTable table;
    table[1]        = FaceInfo{"wall", FaceType::wall};
    unsigned int id = 2;
    for (const auto &[name, centre, r] : caps())
      table[id++] = FaceInfo{name, FaceType::cap};
    return table;
  }



  std::vector<std::tuple<std::string, dealii::Point<3>, double>>
  BuiltinGeometry::caps() const
  {
    std::vector<std::tuple<std::string, dealii::Point<3>, double>> c;
    c.emplace_back("inlet", dealii::Point<3>(), radius);
    if (model == "cylinder")
      c.emplace_back("outlet", dealii::Point<3>(0., 0., length), radius);
    else if (model == "bifurcation")
      for (const double sign : {-1., 1.})
        c.emplace_back(sign < 0 ? "outlet_left" : "outlet_right",
                       dealii::Point<3>(0., 0., length) +
                         daughter_length * daughter_direction(*this, sign),
                       daughter_radius);
    else if (model == "tree")
      {
        for (unsigned int k = 0; k + 1 < tree_outlets; ++k)
          c.emplace_back(tree_outlet_name(k),
                         tree_branch_point(*this, k) +
                           daughter_length * tree_branch_direction(*this, k),
                         daughter_radius);
        c.emplace_back("outlet_trunk",
                       dealii::Point<3>(0., 0., length),
                       radius);
      }
    else
      {
        for (unsigned int k = 0; k < 3; ++k)
          c.emplace_back(aorta_branch_names[k],
                         arch_point(*this, branch_angles[k] * M_PI / 180.) +
                           dealii::Tensor<1, 3>({0., 0., branch_lengths[k]}),
                         branch_radii[k]);
        c.emplace_back("outlet_descending",
                       dealii::Point<3>(2. * arch_radius,
                                        0.,
                                        ascending_length - descending_length),
                       radius);
      }
    return c;
  }



  Centerline
  BuiltinGeometry::centerline(const double spacing) const
  {
    Centerline                 c;
    const dealii::Point<3>     origin;
    const dealii::Tensor<1, 3> up({0., 0., 1.});
    if (model == "cylinder")
      add_branch(c, -1, line(origin, up), length, radius, spacing);
    else if (model == "tree")
      {
        // Trunk pieces between the branch points; each side branch and the
        // next piece are children of the piece before them.
        const double piece = length / tree_outlets;
        int trunk = add_branch(c, -1, line(origin, up), piece, radius, spacing);
        for (unsigned int k = 0; k + 1 < tree_outlets; ++k)
          {
            const int next = add_branch(c,
                                        trunk,
                                        line(tree_branch_point(*this, k), up),
                                        piece,
                                        radius,
                                        spacing);
            add_branch(c,
                       trunk,
                       line(tree_branch_point(*this, k),
                            tree_branch_direction(*this, k)),
                       daughter_length,
                       daughter_radius,
                       spacing);
            trunk = next;
          }
      }
    else if (model == "bifurcation")
      {
        add_branch(c, -1, line(origin, up), length, radius, spacing);
        for (const double sign : {-1., 1.})
          add_branch(c,
                     0,
                     line(dealii::Point<3>(0., 0., length),
                          daughter_direction(*this, sign)),
                     daughter_length,
                     daughter_radius,
                     spacing);
      }
    else
      {
        // The aorta from the inlet to each branch point, then on; each
        // supra-aortic branch is a child of the aortic piece before it.
        const double R    = arch_radius;
        auto         arch = [this, R](const double phi0) {
          return [this, R, phi0](const double s) {
            return arch_point(*this, phi0 + s / R);
          };
        };
        std::vector<double> phi = {0.};
        for (const double a : branch_angles)
          phi.push_back(a * M_PI / 180.);
        int aorta = add_branch(
          c,
          -1,
          [this, arch](const double s) {
            return s <= ascending_length ? dealii::Point<3>(0., 0., s) :
                                           arch(0.)(s - ascending_length);
          },
          ascending_length + R * phi[1],
          radius,
          spacing);
        for (unsigned int k = 0; k < 3; ++k)
          {
            const int piece =
              k < 2 ?
                add_branch(c,
                           aorta,
                           arch(phi[k + 1]),
                           R * (phi[k + 2] - phi[k + 1]),
                           radius,
                           spacing) :
                add_branch(
                  c,
                  aorta,
                  [this, arch, R, phi](const double s) {
                    const double on_arch = R * (M_PI - phi[3]);
                    return s <= on_arch ?
                             arch(phi[3])(s) :
                             dealii::Point<3>(2. * R,
                                              0.,
                                              ascending_length - (s - on_arch));
                  },
                  R * (M_PI - phi[3]) + descending_length,
                  radius,
                  spacing);
            add_branch(c,
                       aorta,
                       line(arch_point(*this, phi[k + 1]), up),
                       branch_lengths[k],
                       branch_radii[k],
                       spacing);
            aorta = piece;
          }
      }
    return c;
  }



  namespace
  {
    /// Builds the model in gmsh's OpenCASCADE kernel; returns the volume
    /// tag and sets one physical surface per face of faces().
    std::vector<int>
    build_occ_model(const BuiltinGeometry &g, int &volume)
    {
      namespace occ = gmsh::model::occ;
      gmsh::vectorpair parts;
      if (g.model == "cylinder")
        parts.emplace_back(3,
                           occ::addCylinder(0, 0, 0, 0, 0, g.length, g.radius));
      else if (g.model == "tree")
        {
          parts.emplace_back(
            3, occ::addCylinder(0, 0, 0, 0, 0, g.length, g.radius));
          for (unsigned int k = 0; k + 1 < g.tree_outlets; ++k)
            {
              const auto p = tree_branch_point(g, k);
              const auto d = g.daughter_length * tree_branch_direction(g, k);
              parts.emplace_back(
                3,
                occ::addCylinder(
                  p[0], p[1], p[2], d[0], d[1], d[2], g.daughter_radius));
            }
        }
      else if (g.model == "bifurcation")
        {
          parts.emplace_back(
            3, occ::addCylinder(0, 0, 0, 0, 0, g.length, g.radius));
          parts.emplace_back(3, occ::addSphere(0, 0, g.length, g.radius));
          for (const double sign : {-1., 1.})
            {
              const auto d = g.daughter_length * daughter_direction(g, sign);
              parts.emplace_back(
                3,
                occ::addCylinder(
                  0, 0, g.length, d[0], d[1], d[2], g.daughter_radius));
            }
        }
      else
        {
          const double R = g.arch_radius, La = g.ascending_length;
          parts.emplace_back(3, occ::addCylinder(0, 0, 0, 0, 0, La, g.radius));
          // A half torus about z in the x-y plane, turned into the x-z
          // plane (upper half) and moved onto the ends of the straight
          // parts.
          const int torus = occ::addTorus(0, 0, 0, R, g.radius, -1, M_PI);
          occ::rotate({{3, torus}}, 0, 0, 0, 1, 0, 0, M_PI / 2.);
          occ::translate({{3, torus}}, R, 0, La);
          parts.emplace_back(3, torus);
          parts.emplace_back(
            3,
            occ::addCylinder(
              2. * R, 0, La, 0, 0, -g.descending_length, g.radius));
          for (unsigned int k = 0; k < 3; ++k)
            {
              const auto p = arch_point(g, g.branch_angles[k] * M_PI / 180.);
              parts.emplace_back(3,
                                 occ::addCylinder(p[0],
                                                  p[1],
                                                  p[2],
                                                  0,
                                                  0,
                                                  g.branch_lengths[k],
                                                  g.branch_radii[k]));
            }
        }
      gmsh::vectorpair              fused = {parts[0]};
      std::vector<gmsh::vectorpair> map;
      if (parts.size() > 1)
        {
          occ::fuse({parts[0]},
                    gmsh::vectorpair(parts.begin() + 1, parts.end()),
                    fused,
                    map);
        }
      occ::synchronize();
      gmsh::vectorpair volumes;
      gmsh::model::getEntities(volumes, 3);
      AssertThrow(volumes.size() == 1,
                  dealii::ExcMessage("The built-in " + g.model +
                                     " is not one solid (check its "
                                     "parameters)."));
      volume = volumes[0].second;

      // Faces: the planar ones at the cap centres are the caps, the rest
      // is the wall.
      const auto                    caps  = g.caps();
      const FaceTable               table = g.faces();
      std::vector<std::vector<int>> members(caps.size());
      std::vector<int>              wall, cap_surfaces;
      gmsh::vectorpair              surfaces;
      gmsh::model::getBoundary({volumes[0]}, surfaces, false, false, false);
      for (const auto &[dim, tag] : surfaces)
        {
          double x, y, z;
          occ::getCenterOfMass(2, std::abs(tag), x, y, z);
          std::string type;
          gmsh::model::getType(2, std::abs(tag), type);
          int match = -1;
          for (unsigned int c = 0; c < caps.size(); ++c)
            if (type == "Plane" &&
                std::get<1>(caps[c]).distance(dealii::Point<3>(x, y, z)) <
                  1e-6 * (1. + std::get<2>(caps[c])))
              match = c;
          if (match >= 0)
            {
              members[match].push_back(std::abs(tag));
              cap_surfaces.push_back(std::abs(tag));
            }
          else
            wall.push_back(std::abs(tag));
        }
      gmsh::model::addPhysicalGroup(2, wall, 1);
      gmsh::model::setPhysicalName(2, 1, table.at(1).name);
      for (unsigned int c = 0; c < caps.size(); ++c)
        {
          AssertThrow(members[c].size() == 1,
                      dealii::ExcMessage("The built-in " + g.model + ": cap '" +
                                         std::get<0>(caps[c]) +
                                         "' was not found in the solid."));
          gmsh::model::addPhysicalGroup(2, members[c], c + 2);
          gmsh::model::setPhysicalName(2, c + 2, std::get<0>(caps[c]));
        }
      gmsh::model::addPhysicalGroup(3, {volume}, 1);
      return cap_surfaces;
    }
  } // namespace



  double
  BuiltinGeometry::exact_volume() const
  {
    if (model == "cylinder")
      return M_PI * radius * radius * length;
    GmshSession session("volume");
    int         volume = 0;
    double      mass   = 0.;
    try
      {
        build_occ_model(*this, volume);
        gmsh::model::occ::getMass(3, volume, mass);
      }
    catch (const dealii::ExceptionBase &)
      {
        throw;
      }
    catch (...)
      {
        throw_gmsh_error("build the " + model);
      }
    return mass;
  }



  VolumeMesh
  mesh_builtin(const BuiltinGeometry &geometry, const MeshingOptions &options)
  {
    AssertThrow(options.edge_size > 0.,
                dealii::ExcMessage("Meshing a built-in model needs a "
                                   "positive edge size [cm]."));
    geometry.check();
    GmshSession      session("builtin");
    int              volume = 0;
    std::vector<int> caps;
    try
      {
        caps = build_occ_model(geometry, volume);
      }
    catch (const dealii::ExceptionBase &)
      {
        throw;
      }
    catch (...)
      {
        throw_gmsh_error("build the " + geometry.model);
      }
    // A built-in model has exact geometry: nothing to remesh.
    MeshingOptions exact = options;
    exact.remesh_surface = false;
    VolumeMesh mesh =
      mesh_current_gmsh_model(exact, caps, "the built-in " + geometry.model);
    mesh.faces = geometry.faces();
    return mesh;
  }



  void
  make_hex_cylinder(const BuiltinGeometry    &geometry,
                    const unsigned int        refinements,
                    dealii::Triangulation<3> &tria)
  {
    AssertThrow(geometry.model == "cylinder",
                dealii::ExcMessage("Hexahedral meshes exist for the built-in "
                                   "cylinder only."));
    // deal.II's cylinder lies along x in [-L/2, L/2] with boundary ids 0
    // (hull), 1 (x = -L/2), 2 (x = L/2); turn x into z (a cyclic
    // permutation keeps the orientation) with the inlet at z = 0.
    dealii::GridGenerator::cylinder(tria,
                                    geometry.radius,
                                    geometry.length / 2.);
    const double half = geometry.length / 2.;
    dealii::GridTools::transform(
      [half](const dealii::Point<3> &p) {
        return dealii::Point<3>(p[1], p[2], p[0] + half);
      },
      tria);
    for (const auto &cell : tria.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary())
          face->set_boundary_id(face->boundary_id() == 0 ? 1 :
                                face->boundary_id() == 1 ? 2 :
                                                           3);
    tria.set_manifold(0,
                      dealii::CylindricalManifold<3>(dealii::Tensor<1, 3>(
                                                       {0., 0., 1.}),
                                                     dealii::Point<3>()));
    tria.refine_global(refinements);
  }
} // namespace kessel::network
