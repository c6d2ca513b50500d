// The 1D-to-3D map on the built-in cylinder (see map_test.h): five
// stations along the pipe.
#include "map_test.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  check_map(R"(
subsection Built-in model
  set Model  = cylinder
  set Radius = 0.5
  set Length = 6
end
subsection Meshing
  set Edge size = 0.12
end
subsection Navier-Stokes
  subsection Mesh
    set Source = cylinder
  end
end
)",
            "outlet: RCR 400 1e-4 2000 0",
            {{0, 0.1}, {0, 0.3}, {0, 0.5}, {0, 0.7}, {0, 0.9}});
}
