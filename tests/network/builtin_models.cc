// The built-in models: gmsh tetrahedral meshes (volume against the exact
// volume, cap areas against pi r^2, named faces), the hexahedral cylinder,
// and the exact centrelines (topology, lengths, write/read round trip).

#include <deal.II/grid/tria.h>

#include <kessel/network/builtin_models.h>
#include <kessel/network/triangulation.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>

using namespace kessel::network;

void
report(const BuiltinGeometry &g, const VolumeMesh &mesh)
{
  const auto   s     = compute_statistics(mesh);
  const double exact = g.exact_volume();
  std::cout << std::scientific << std::setprecision(1) << "  volume "
            << std::fixed << std::setprecision(4) << exact
            << " cm^3, relative error "
            << (std::abs(s.volume - exact) / exact < 5e-3 ? "< 0.5 %" :
                                                            ">= 0.5 %")
            << ", min quality " << (s.min_quality > 0.05 ? "> 0.05" : "<= 0.05")
            << '\n';
  for (const auto &[name, centre, r] : g.caps())
    {
      const unsigned int id = [&] {
        for (const auto &[i, info] : mesh.faces)
          if (info.name == name)
            return i;
        return 0u;
      }();
      const auto  &f    = s.faces.at(id);
      const double area = M_PI * r * r;
      std::cout << "  cap " << id << ' ' << name << ": area error "
                << (std::abs(f.area - area) / area < 5e-3 ? "< 0.5 %" :
                                                            ">= 0.5 %")
                << ", centroid off by "
                << (f.centroid.distance(centre) < 1e-2 * r ? "< 1 % of r" :
                                                             ">= 1 % of r")
                << '\n';
    }
}

void
centerline_report(const Centerline &c)
{
  std::cout << "  centreline: " << c.branches.size() << " branches";
  for (const auto &b : c.branches)
    std::cout << " [" << b.id << ": parent " << b.parent << ", " << std::fixed
              << std::setprecision(4) << b.length() << " cm]";
  std::cout << '\n';
}

int
main()
{
  MeshingOptions options;
  for (const std::string model : {"cylinder", "bifurcation", "aorta"})
    {
      BuiltinGeometry g;
      g.model = model;
      // Short vessels keep the test fast: 48 edges per circle make the
      // meshes fine near the walls.
      options.edge_size = 0.3;
      g.length          = 3.;
      g.daughter_length = 2.;
      if (model == "aorta")
        {
          g.radius            = 1.2;
          g.ascending_length  = 2.;
          g.descending_length = 4.;
          g.branch_lengths    = {2.5, 2.5, 2.5};
        }
      std::cout << model << '\n';
      report(g, mesh_builtin(g, options));
      const Centerline c = g.centerline();
      centerline_report(c);
      write_centerline(c, model + "-centerline.vtp");
      const Centerline read  = read_centerline(model + "-centerline.vtp");
      double           worst = 0.;
      bool             same  = read.branches.size() == c.branches.size();
      for (unsigned int b = 0; same && b < c.branches.size(); ++b)
        {
          same = same && read.branches[b].parent == c.branches[b].parent &&
                 read.branches[b].points.size() == c.branches[b].points.size();
          worst = std::max(worst,
                           std::abs(read.branches[b].length() -
                                    c.branches[b].length()) /
                             c.branches[b].length());
        }
      std::cout << "  read back: same topology " << same
                << ", lengths within 1e-4 " << (worst < 1e-4) << '\n';
    }

  // The hexahedral cylinder converges to pi r^2 L at second order.
  BuiltinGeometry g;
  double          previous = 0.;
  for (unsigned int refinements = 0; refinements < 3; ++refinements)
    {
      dealii::Triangulation<3> tria;
      make_hex_cylinder(g, refinements, tria);
      const VolumeMesh mesh = volume_mesh_from_triangulation(tria, g.faces());
      check_mesh(mesh, "hex cylinder");
      const auto   s     = compute_statistics(mesh);
      const double exact = g.exact_volume();
      std::cout << "hex cylinder, " << refinements
                << " refinements: " << s.cells << " cells, volume error "
                << std::scientific << std::setprecision(2)
                << (exact - s.volume) / exact;
      if (refinements > 0)
        std::cout << " (order " << std::fixed << std::setprecision(1)
                  << std::log2(previous / (exact - s.volume)) << ')';
      previous = exact - s.volume;
      std::cout << ", faces";
      for (const auto &[id, f] : s.faces)
        std::cout << ' ' << id << ':' << mesh.faces.at(id).name << " area "
                  << std::fixed << std::setprecision(4) << f.area;
      std::cout << '\n';
    }
}
