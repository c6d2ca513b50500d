// Wall time of the 1D-to-3D map on a large mesh (issue 8's benchmark; the
// paper reports "a few seconds" for O(1e6) nodes):
//   make -C build map-benchmark && build/map-benchmark [REFINEMENTS [L]]
// The built-in hexahedral cylinder (R = 1 cm, length L, default 20 cm)
// refined REFINEMENTS times (default 4: 43,329 nodes; 5: 337,025; 6:
// 2,658,561; the length stretches the cells, it does not add any), its exact
// centreline, a synthetic 1D state (Q = 50 cm^3/s, p linear along the axis);
// prints the node count and the wall time of map_centerline() (seeds, region
// growing, local projection, radial coordinate) and mapped_fields() (profile,
// exact plane fluxes, blending) on one core. (Correctness is tested in
// tests/initial.)
#include <deal.II/base/timer.h>
#include <deal.II/grid/tria.h>

#include <kessel/initial/centerline_map.h>
#include <kessel/initial/mapped_fields.h>
#include <kessel/network/builtin_models.h>
#include <kessel/network/triangulation.h>

#include <cstdlib>
#include <iomanip>
#include <iostream>

int
main(int argc, char **argv)
{
  const unsigned int refinements = argc > 1 ? std::atoi(argv[1]) : 4;
  kessel::network::BuiltinGeometry geometry;
  geometry.model  = "cylinder";
  geometry.radius = 1.;
  geometry.length = argc > 2 ? std::atof(argv[2]) : 20.;
  dealii::Timer            timer;
  dealii::Triangulation<3> tria;
  kessel::network::make_hex_cylinder(geometry, refinements, tria);
  const auto mesh =
    kessel::network::volume_mesh_from_triangulation(tria, geometry.faces());
  tria.clear();
  std::cout << "mesh: " << mesh.points.size() << " nodes, " << mesh.n_cells()
            << " hexahedra (" << std::fixed << std::setprecision(2)
            << timer.wall_time() << " s to build)\n";
  const auto centerline = geometry.centerline();

  timer.restart();
  const auto   map      = kessel::initial::map_centerline(mesh, centerline);
  const double map_time = timer.wall_time();
  kessel::initial::CenterlineState state;
  for (unsigned int g = 0; g < map.n_points(); ++g)
    {
      const auto &b = centerline.branches[map.branch_of[g]];
      state.flow.push_back(50.);
      state.pressure.push_back(1e5 - 10. * b.arc_length[map.sample_of[g]]);
    }
  timer.restart();
  const auto fields =
    kessel::initial::mapped_fields(mesh, centerline, map, state);
  const double field_time = timer.wall_time();
  std::cout << "map_centerline: " << map_time << " s (" << map.n_seeds
            << " seeds, " << map.n_layers
            << " layers); mapped_fields: " << field_time << " s; total "
            << map_time + field_time << " s for " << mesh.points.size()
            << " nodes\n";
}
