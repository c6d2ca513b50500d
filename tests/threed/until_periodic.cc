// The self-stopping 3D run: parameters/rcr-pipe.prm with `Run until
// periodic` at a tolerance of 0.1 %. It must stop after the first cycle
// whose asymptotic error is below the tolerance (cycle 1 here: 9.3 % after
// cycle 0, 0.03 % after cycle 1, see rcr_pipe), not run its 300 steps or
// the maximum of cycles, and write the last cycle as periodic_cycle.csv;
// the stopping decision is checked against an independent analysis of the
// outlet history it wrote.

#include <kessel/base/table.h>
#include <kessel/periodicity/analysis.h>
#include <kessel/periodicity/outlet_models.h>

#include "threed_test.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostringstream                       log;
  run_shipped("rcr-pipe.prm", log, [](dealii::ParameterHandler &prm) {
    prm.enter_subsection("Navier-Stokes");
    prm.set("Run until periodic", true);
    prm.set("Periodicity tolerance", "1e-3");
    prm.set("Maximum number of cardiac cycles", "6");
    prm.leave_subsection();
  });

  const auto  history = kessel::base::Table::read("results/outlets.csv");
  const auto  cycle   = kessel::base::Table::read("results/periodic_cycle.csv");
  const auto &t       = history.column("time");
  const auto  models =
    kessel::periodicity::read_outlet_models("results/outlet_bcs.json");
  const auto analysis =
    kessel::periodicity::analyse(t,
                                 {{"outlet",
                                   models.outlets.at("outlet"),
                                   history.column("Q_outlet"),
                                   history.column("p_outlet")}},
                                 models.period,
                                 1e-3,
                                 0.);
  const auto &cycles = analysis.outlets[0].cycles;
  std::cout << std::fixed << std::setprecision(3)
            << "stopped at t = " << t.back() << " s after " << cycles.size()
            << " cycles\n";
  for (const auto &c : cycles)
    std::cout << "cycle " << c.cycle << ": converged "
              << (c.converged ? "yes" : "no") << '\n';
  std::cout << "stopped at the first converged cycle: "
            << (cycles.back().converged &&
                    std::none_of(cycles.begin(),
                                 cycles.end() - 1,
                                 [](const auto &c) { return c.converged; }) ?
                  "yes" :
                  "NO")
            << "\nperiodic_cycle.csv holds that cycle (t = "
            << cycle.column("time").front() << " to "
            << cycle.column("time").back() << " s, " << cycle.n_rows()
            << " rows): "
            << (cycle.n_rows() == 101 &&
                    std::abs(cycle.column("time").back() - t.back()) < 1e-12 ?
                  "yes" :
                  "NO")
            << "\nthe log says so: "
            << (log.str().find("Periodic after " +
                               std::to_string(cycles.size()) +
                               " cardiac cycles") != std::string::npos ?
                  "yes" :
                  "NO")
            << '\n';
}
