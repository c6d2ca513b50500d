// The cohort analysis (kessel periodicity --cohort) on a handful of the
// Vascular Model Repository models of data/vmr-cohort, chosen for what
// breaks analyses: coronary outlets next to an aortic RCR (0002_0001), 100
// and 144 resistance outlets (0005_1001, 0082_0001), fast RCRs (0064_0001,
// tau/T 0.04-0.06, two inflow caps), fast RCRs sampled 20 times per cycle
// (0099_0001, where the mean of the sampled limit cycle is off the exact
// mean by up to 6e-4), cap names with '-' and a stored cycle that stops 1.7
// sampling intervals short of T (0075_1001), flows positive into the model
// (0164_0001), and a model without results (reported, not skipped).
//
// Checked against quantities computed here from the files themselves, with
// the test's own CSV reading and trapezoidal rule: the periodic mean cap
// pressure of an RCR is Po + (Rp + Rd) mean Q, of a resistance Po + R
// mean Q, of a coronary P_v + (Ra1 + Ra2 + Rv1) mean Q; the asymptotic
// error |mean p - periodic mean| / periodic mean; tau/T of an RCR Rd C / T.
// The coronary time constant (an eigenvalue of its 2x2 flow-driven system)
// is checked against the decay of a 0D simulation of svZeroDSolver's
// CORONARY block with Kessel's 0D solver.

#include <kessel/lumped/simulator.h>
#include <kessel/lumped/svzerod_reader.h>
#include <kessel/periodicity/cohort.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

namespace
{
  namespace fs = std::filesystem;

  /// The stored cycle's columns, read here without Kessel's table reader.
  std::map<std::string, std::vector<double>>
  read_columns(const std::string &file)
  {
    std::ifstream                              in(file);
    std::string                                line, cell;
    std::vector<std::string>                   header;
    std::map<std::string, std::vector<double>> columns;
    std::getline(in, line);
    std::istringstream h(line);
    while (std::getline(h, cell, ','))
      header.push_back(cell);
    while (std::getline(in, line))
      {
        std::istringstream r(line);
        for (std::size_t k = 0; std::getline(r, cell, ','); ++k)
          columns[header[k]].push_back(std::stod(cell));
      }
    return columns;
  }

  /// Mean over [t_0, t_0 + T] of the samples, closed periodically.
  double
  periodic_mean(const std::vector<double> &t,
                const std::vector<double> &v,
                const double               T)
  {
    double integral = 0.;
    for (std::size_t i = 0; i < t.size(); ++i)
      {
        const double t1 = i + 1 < t.size() ? t[i + 1] : t[0] + T;
        const double v1 = i + 1 < t.size() ? v[i + 1] : v[0];
        integral += 0.5 * (v[i] + v1) * (t1 - t[i]);
      }
    return integral / T;
  }

  /// The slow coronary time constant from a 0D run with constant inflow:
  /// the late decay rate of the inlet pressure towards its steady value.
  double
  coronary_decay_time(const nlohmann::json &c, const double Q)
  {
    std::ostringstream json;
    json.precision(17);
    json << R"({"simulation_parameters": {"number_of_cardiac_cycles": 16,
      "number_of_time_pts_per_cardiac_cycle": 401, "steady_initial": false,
      "output_all_cycles": true, "absolute_tolerance": 1e-7},
      "boundary_conditions": [
        {"bc_name": "IN", "bc_type": "FLOW", "bc_values": {"Q": [)"
         << Q << ',' << Q << R"(], "t": [0.0, 1.0]}},
        {"bc_name": "COR", "bc_type": "CORONARY", "bc_values": {"Ra1": )"
         << c["Ra1"].get<double>() << ", \"Ra2\": " << c["Ra2"].get<double>()
         << ", \"Rv1\": " << c["Rv1"].get<double>()
         << ", \"Ca\": " << c["Ca"].get<double>()
         << ", \"Cc\": " << c["Cc"].get<double>()
         << R"(, "P_v": 0.0, "Pim": [0.0, 0.0], "t": [0.0, 1.0]}}],
      "vessels": [{"vessel_id": 0, "vessel_name": "v",
        "zero_d_element_type": "BloodVessel",
        "zero_d_element_values": {"R_poiseuille": 1.0},
        "boundary_conditions": {"inlet": "IN", "outlet": "COR"}}]})";
    auto model = kessel::lumped::parse_svzerod_json(json.str(), "coronary");
    const auto results =
      kessel::lumped::simulate(*model,
                               kessel::lumped::StartDerivative::consistent);
    const unsigned int p =
      model->network.pressure_index(model->vessels[0].outlet_connection);
    const double steady = (c["Ra1"].get<double>() + c["Ra2"].get<double>() +
                           c["Rv1"].get<double>()) *
                          Q;
    // ln|P - P_steady| between t = 6 s and 12 s: the fast mode (0.1 s) has
    // long gone, round-off is still far away.
    double t0 = 0., t1 = 0., e0 = 0., e1 = 0.;
    for (std::size_t k = 0; k < results.times.size(); ++k)
      {
        const double t = results.times[k];
        const double e = std::abs(results.y[k][p] - steady);
        if (t0 == 0. && t >= 6.)
          t0 = t, e0 = e;
        if (t1 == 0. && t >= 12.)
          t1 = t, e1 = e;
      }
    return (t1 - t0) / std::log(e0 / e1);
  }
} // namespace

int
main()
{
  using namespace kessel::periodicity;
  const std::string source = std::string(KESSEL_DATA) + "/vmr-cohort/";
  const std::vector<std::string> models = {"0002_0001",
                                           "0005_1001",
                                           "0064_0001",
                                           "0075_1001",
                                           "0082_0001",
                                           "0099_0001",
                                           "0164_0001"};
  fs::remove_all("cohort");
  fs::create_directories("cohort");
  for (const auto &m : models)
    for (const std::string suffix : {"_bc.json", "_caps.csv"})
      fs::copy_file(source + m + suffix, "cohort/" + m + suffix);
  // A model whose results are missing.
  fs::copy_file(source + "0002_0001_bc.json", "cohort/9999_0001_bc.json");

  std::ostringstream log;
  const auto         cohort = analyse_cohort("cohort", 0.01, log);
  std::cout << std::fixed;
  double max_mean_difference = 0., max_error_difference = 0.,
         max_tau_difference = 0., max_sampled_difference = 0.;
  unsigned int n_outlets = 0;
  for (const auto &row : cohort)
    {
      std::cout << "== " << row.model << " (" << row.category << ")";
      if (!row.error.empty())
        {
          std::cout << ": not analysed, reported: "
                    << (row.error.find("no results file") != std::string::npos ?
                          "yes" :
                          "NO")
                    << '\n';
          continue;
        }
      std::cout << ": " << row.n_samples << " samples, " << row.n_rcr
                << " RCR, " << row.n_resistance << " resistance, "
                << row.n_coronary << " coronary outlets\n"
                << std::setprecision(3) << "   tau/T min " << row.tau_min
                << ", mean " << row.tau_mean << ", max " << row.tau_max
                << "; largest asymptotic error " << 100. * row.max_error
                << " % at " << row.worst_outlet
                << "; periodic at 1 %: " << (row.periodic ? "yes" : "no")
                << "; cycles still needed " << std::setprecision(2)
                << row.cycles_needed << ", from rest " << row.cycles_from_rest
                << (row.analysis.flows_reversed ?
                      "; flows read as positive into the model" :
                      "")
                << '\n';

      // The same quantities from the files, computed here.
      std::ifstream  bc_file("cohort/" + row.model + "_bc.json");
      nlohmann::json bc;
      bc_file >> bc;
      auto         columns = read_columns("cohort/" + row.model + "_caps.csv");
      const double T       = bc["period_s"].get<double>();
      const auto  &t       = columns["time"];
      // Mass conservation: the outlets' net outflow is positive.
      double net = 0.;
      for (const std::string type : {"rcr", "resistance", "coronary"})
        if (bc.contains(type))
          for (const auto &[cap, v] : bc[type].items())
            for (const double q : columns["Q_" + cap])
              net += q;
      const double sign    = net < 0. ? -1. : 1.;
      double       tau_sum = 0., worst = 0.;
      unsigned int n = 0;
      for (const std::string type : {"rcr", "resistance", "coronary"})
        if (bc.contains(type))
          for (const auto &[cap, v] : bc[type].items())
            {
              double R = 0., P0 = 0., tau = 0.;
              if (type == "rcr")
                R   = v["Rp"].get<double>() + v["Rd"].get<double>(),
                P0  = v["Po"].get<double>(),
                tau = v["Rd"].get<double>() * v["C"].get<double>();
              else if (type == "resistance")
                R = v["R"].get<double>(), P0 = v["Po"].get<double>();
              else
                R = v["Ra1"].get<double>() + v["Ra2"].get<double>() +
                    v["Rv1"].get<double>(),
                P0 = v["P_v"].get<double>();
              std::vector<double> q = columns["Q_" + cap];
              for (double &x : q)
                x *= sign;
              const double periodic = P0 + R * periodic_mean(t, q, T);
              const double mean_p   = periodic_mean(t, columns["p_" + cap], T);
              const double error    = std::abs(mean_p - periodic) / periodic;
              worst                 = std::isfinite(error) && error > 0. ?
                                        std::max(worst, error) :
                                        1e300;
              const OutletAnalysis *o = nullptr;
              for (const auto &a : row.analysis.outlets)
                if (a.name == cap)
                  o = &a;
              if (o == nullptr)
                {
                  std::cout << "   outlet " << cap << " MISSING\n";
                  continue;
                }
              const auto &m = o->cycles.back();
              // NaN counts as a failure: max() would drop it.
              const auto worse = [](double &largest, const double d) {
                largest = std::isfinite(d) ? std::max(largest, d) : 1e300;
              };
              worse(max_mean_difference,
                    std::abs(m.mean_pressure_periodic - periodic) / periodic);
              worse(max_error_difference, std::abs(m.asymptotic_error - error));
              if (type == "coronary")
                tau = o->model.time_constant(); // checked by a 0D run below
              tau_sum += tau;
              worse(max_tau_difference,
                    std::abs(o->tau_over_T - tau / T) / (tau / T + 1e-300));
              // The mean of the limit cycle's samples, as before the means
              // were exact.
              if (o->model.has_periodic_pressure() && type == "rcr")
                {
                  const auto &c        = o->last_cycle_periodic_pressure;
                  const auto &s        = o->last_cycle_times;
                  double      integral = 0.;
                  for (std::size_t i = 0; i + 1 < s.size(); ++i)
                    integral += 0.5 * (c[i] + c[i + 1]) * (s[i + 1] - s[i]);
                  const double sampled = integral / T;
                  max_sampled_difference =
                    std::max(max_sampled_difference,
                             std::abs(std::abs(mean_p - sampled) / sampled -
                                      error));
                }
              ++n;
            }
      n_outlets += n;
      std::cout << "   outlets " << n << " of " << row.analysis.outlets.size()
                << "; model tau/T (mean) matches: "
                << (std::abs(tau_sum / n / T - row.tau_mean) <=
                        1e-12 * (row.tau_mean + 1.) ?
                      "yes" :
                      "NO")
                << "; largest error matches: "
                << (std::abs(worst - row.max_error) <= 1e-12 ? "yes" : "NO")
                << '\n';
    }
  std::cout << std::scientific << std::setprecision(0);
  std::cout << n_outlets << " outlets: periodic mean pressures within 1e-12 "
            << "of Po + R mean Q: "
            << (max_mean_difference <= 1e-12 ? "yes" : "NO")
            << "; asymptotic errors within 1e-12: "
            << (max_error_difference <= 1e-12 ? "yes" : "NO")
            << "; RCR tau/T within 1e-12 of Rd C / T: "
            << (max_tau_difference <= 1e-12 ? "yes" : "NO") << '\n';
  std::cout << "the mean of the sampled limit cycle would move an asymptotic "
               "error by more than 1e-4: "
            << (max_sampled_difference > 1e-4 ? "yes" : "no") << '\n';

  // The coronary time constant against a 0D simulation's decay.
  std::ifstream  bc_file(source + "0002_0001_bc.json");
  nlohmann::json bc;
  bc_file >> bc;
  for (const std::string cap : {"LAD_b2", "RCA"})
    {
      const auto                            &c = bc["coronary"][cap];
      kessel::lumped::CoronaryBC::Parameters p;
      p.Ra                  = c["Ra1"].get<double>();
      p.Ram                 = c["Ra2"].get<double>();
      p.Rv                  = c["Rv1"].get<double>();
      p.Ca                  = c["Ca"].get<double>();
      p.Cim                 = c["Cc"].get<double>();
      const double tau      = OutletModel::make_coronary(p).time_constant();
      const double observed = coronary_decay_time(c, 1.0);
      std::cout << std::fixed << std::setprecision(3) << "coronary " << cap
                << ": slow time constant " << tau
                << " s, from the decay of a 0D run " << observed
                << " s, within 0.1 %: "
                << (std::abs(observed - tau) <= 1e-3 * tau ? "yes" : "NO")
                << '\n';
    }

  std::cout << "\n";
  print_cohort_summary(cohort, 0.01, std::cout);
}
