// The surrogate-Newton outlet step with a deformable wall: the RCR pipe of
// parameters/rcr-pipe.prm (R 1 cm, L 10 cm) with a soft membrane (E 1e6,
// h 0.05, nu 0.5: its compliance 8.4e-4, half the RCR's C = 1.65e-3, Rd C
// = 2 s = 2 T), from rest, until periodic to 1 %. The log's star network
// with the wall at its centre predicts more cycles from rest than the
// rigid one; the wall's pressure V/C_w is shot with the capacitor, and the
// run is periodic within 3 cycles (73.8 % after cycle 1, 0.005 % after the
// step; the truth, an independent analysis of the outlet history it wrote,
// agrees). The wall's compliance is checked
// against the tethered 16-gon less the clamped rims' shear layers (as in
// cmm_inflation).

#include <kessel/base/table.h>
#include <kessel/periodicity/analysis.h>
#include <kessel/periodicity/outlet_models.h>

#include "threed_test.h"

#include <regex>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostringstream                       log;
  run_shipped("rcr-pipe.prm", log, [](dealii::ParameterHandler &prm) {
    prm.enter_subsection("Navier-Stokes");
    prm.set("Time step", "0.02");
    prm.set("Outlet conditions", "outlet: RCR 121 1.65e-3 1212 0");
    prm.set("Run until periodic", true);
    prm.set("Periodicity tolerance", "1e-2");
    prm.set("Maximum number of cardiac cycles", "8");
    prm.set("Outlet state acceleration", "surrogate-newton");
    prm.enter_subsection("Wall");
    prm.set("Wall model", "cmm");
    prm.set("Young's modulus", "1e6");
    prm.set("Thickness", "0.05");
    prm.leave_subsection();
    prm.enter_subsection("Output");
    prm.set("Fields every", "0");
    prm.leave_subsection();
    prm.leave_subsection();
  });
  const std::string text = log.str();
  std::ofstream("results/run.log") << text;
  std::smatch rigid, wall, done;
  AssertThrow(
    std::regex_search(text,
                      rigid,
                      std::regex("star network of the watched outlets\\): "
                                 "slowest time constant ([0-9.]+) s.*about "
                                 "([0-9]+) cycles")) &&
      std::regex_search(text,
                        wall,
                        std::regex("With the wall's compliance ([0-9.e+-]+) "
                                   "cm\\^5/dyn at its centre: slowest time "
                                   "constant ([0-9.]+) s.*about ([0-9]+) "
                                   "cycles")) &&
      std::regex_search(text,
                        done,
                        std::regex("Periodic after ([0-9]+) cardiac cycles")),
    dealii::ExcMessage("the log lacks the predictions or the verdict"));
  const double       compliance = std::stod(wall[1]);
  const unsigned int from_rest  = std::stoi(wall[3]);
  const unsigned int cycles     = std::stoi(done[1]);

  // The tethered 16-gon less the rims' layers l = R sqrt(5 (1 - nu) / 12).
  const double R = 1., L = 10., E = 1e6, h = 0.05, nu = 0.5;
  const double layer    = R * std::sqrt(5. * (1. - nu) / 12.);
  const double tethered = 16. * std::sin(M_PI / 8.) * R * R * R *
                          (L - 2. * layer) * (1. - nu * nu) *
                          std::cos(M_PI / 16.) / (E * h);

  // The truth: the outlet history analysed independently.
  const auto history = kessel::base::Table::read("results/outlets.csv");
  const auto models =
    kessel::periodicity::read_outlet_models("results/outlet_bcs.json");
  const auto analysis =
    kessel::periodicity::analyse(history.column("time"),
                                 {{"outlet",
                                   models.outlets.at("outlet"),
                                   history.column("Q_outlet"),
                                   history.column("p_outlet")}},
                                 models.period,
                                 1e-2,
                                 0.);
  const auto &last = analysis.outlets[0].cycles.back();
  std::cout << std::fixed << std::setprecision(1)
            << "wall compliance within 5 % of the tethered 16-gon's with "
               "the rims' shear layers: "
            << (std::abs(compliance / tethered - 1.) < 0.05 ? "yes" : "NO")
            << "\nthe wall lengthens the predicted slowest time constant "
               "(rigid star "
            << std::stod(rigid[1]) << " s, with the wall " << std::stod(wall[2])
            << " s) and the cycles from rest: "
            << (from_rest > static_cast<unsigned int>(std::stoi(rigid[2])) ?
                  "yes" :
                  "NO")
            << "\nwith the wall's pressure shot, periodic after at most 3 "
               "cycles: "
            << (cycles <= 3 ? "yes" : "NO") << " (from rest about " << from_rest
            << "); the independent analysis of outlets.csv finds the last "
               "cycle converged: "
            << (last.converged ? "yes" : "NO") << '\n';
}
