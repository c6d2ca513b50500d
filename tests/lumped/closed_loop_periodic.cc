// A closed loop (svZeroDSolver's closedLoopHeart_singleVessel: heart and
// pulmonary circulation, an aorta, a closed-loop RCR back to the heart) run
// until periodic by the whole loop's criterion: the limit cycle by shooting
// after cycle 1, each cycle's distance to it, the stop when it is below
// 1e-4, and the cycle count predicted from the slowest Floquet multiplier
// against the one run. (A .cc test so that every run has a fresh output
// directory: a run until periodic checkpoints every cycle.)
#include <kessel/apps/run.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>

int
main()
{
  const auto dir = std::filesystem::temp_directory_path() /
                   ("kessel-closed-loop-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string prm = (dir / "run.prm").string();
  {
    std::ofstream out(prm);
    out << "set Output directory = " << (dir / "results").string() << '\n'
        << "subsection Lumped\n"
        << "  set Input file = " KESSEL_SOURCE_DIR
           "/tests/lumped/svzerod_cases/closedLoopHeart_singleVessel.json\n"
        << "  set Run until periodic = true\n"
        << "  set Periodicity tolerance = 1e-4\n"
        << "end\n";
  }
  const int status = kessel::apps::run_parameter_file(prm, std::cout);
  std::cout << "exit status " << status << ", closed_loop_periodicity.csv "
            << (std::filesystem::exists(dir / "results" /
                                        "closed_loop_periodicity.csv") ?
                  "written" :
                  "MISSING")
            << '\n';
  std::filesystem::remove_all(dir);
}
