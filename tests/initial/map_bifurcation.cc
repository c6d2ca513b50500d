// The 1D-to-3D map on the built-in Y-bifurcation (see map_test.h): three
// stations on the parent, three on each daughter.
#include "map_test.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  check_map(R"(
subsection Built-in model
  set Model           = bifurcation
  set Radius          = 0.5
  set Length          = 4
  set Daughter radius = 0.4
  set Daughter length = 3
end
subsection Meshing
  set Edge size = 0.12
end
subsection Navier-Stokes
  subsection Mesh
    set Source = bifurcation
  end
end
)",
            "outlet_left: RCR 400 1e-4 2000 0; outlet_right: RCR 500 1e-4 "
            "2500 0",
            {{0, 0.25},
             {0, 0.5},
             {0, 0.75},
             {1, 0.3},
             {1, 0.6},
             {1, 0.85},
             {2, 0.3},
             {2, 0.6},
             {2, 0.85}});
}
