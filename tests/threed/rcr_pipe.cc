// parameters/rcr-pipe.prm as shipped (a pipe with one RCR outlet, three
// cycles): (1) the cap pressure follows the RCR driven by the recorded
// outlet flow, integrated here independently of the solver's exact step
// formula (RK4 on the piecewise-linear flow) from the capacitor pressure
// that outlet_bcs.json gives for t = 0; (2) once periodic, the asymptotic
// error of the periodicity toolkit, fed with outlets.csv and
// outlet_bcs.json only, is below 0.1 %.

#include <kessel/base/table.h>
#include <kessel/periodicity/analysis.h>
#include <kessel/periodicity/outlet_models.h>

#include "threed_test.h"
#include <nlohmann/json.hpp>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostringstream                       log;
  run_shipped("rcr-pipe.prm", log);

  const auto  table = kessel::base::Table::read("results/outlets.csv");
  const auto &t = table.column("time"), &q = table.column("Q_outlet"),
             &p = table.column("p_outlet");
  std::ifstream json_file("results/outlet_bcs.json");
  const auto    json = nlohmann::json::parse(json_file);
  const auto   &rcr  = json.at("rcr").at("outlet");
  const double  Rp = rcr.at("Rp"), C = rcr.at("C"), Rd = rcr.at("Rd"),
               Po = rcr.at("Po");
  double pc       = rcr.at("Pc0");

  // C dPc/dt = Q - (Pc - Po)/Rd, P = Pc + Rp Q; Q linear over each step.
  double largest = 0., mean = 0.;
  for (std::size_t k = 1; k < t.size(); ++k)
    {
      const unsigned int m    = 20;
      const double       h    = (t[k] - t[k - 1]) / m;
      const auto         flow = [&](const double s) {
        return q[k - 1] + (q[k] - q[k - 1]) * s / (t[k] - t[k - 1]);
      };
      const auto f = [&](const double s, const double x) {
        return (flow(s) - (x - Po) / Rd) / C;
      };
      for (unsigned int i = 0; i < m; ++i)
        {
          const double s  = i * h;
          const double k1 = f(s, pc), k2 = f(s + h / 2, pc + h / 2 * k1),
                       k3 = f(s + h / 2, pc + h / 2 * k2),
                       k4 = f(s + h, pc + h * k3);
          pc += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        }
      largest = std::max(largest, std::abs(pc + Rp * q[k] - p[k]));
      mean += p[k] / (t.size() - 1);
    }
  std::cout << std::fixed << std::setprecision(3)
            << "cap pressure against the RCR driven by the recorded flow: "
               "largest difference "
            << 100. * largest / mean << " % of the mean pressure, within 1 %: "
            << (largest < 0.01 * mean ? "yes" : "NO") << '\n';

  const auto models =
    kessel::periodicity::read_outlet_models("results/outlet_bcs.json");
  kessel::periodicity::OutletHistory outlet{"outlet",
                                            models.outlets.at("outlet"),
                                            q,
                                            p};
  const auto                         analysis =
    kessel::periodicity::analyse(t, {outlet}, models.period, 1e-3, 0.);
  for (const auto &c : analysis.outlets[0].cycles)
    std::cout << "cycle " << c.cycle << ": mean flow " << std::setprecision(4)
              << c.mean_flow << " cm^3/s, mean pressure "
              << std::setprecision(1) << c.mean_pressure
              << " dyn/cm^2, asymptotic error below 0.1 %: "
              << (c.asymptotic_error < 1e-3 ? "yes" : "no") << '\n';
  std::cout << "periodic in the last cycle: "
            << (analysis.outlets[0].cycles.back().asymptotic_error < 1e-3 ?
                  "yes" :
                  "NO")
            << '\n';
}
