// The periodic state of linear outlet networks (lumped::LinearOutlet, the
// one mechanism behind periodicity::OutletModel's RCR, resistance and
// coronary):
// - an RCR with a time-dependent distal pressure, flow samples at uneven
//   times (Pd's samples among them): the general cycle map reproduces the
//   RCR's own exact formula
//   (RCRParameters::periodic_capacitor_pressure + Rp Q) to round-off;
// - a coronary outlet (svZeroDSolver's CORONARY, with a pulsatile
//   intramyocardial pressure Pim(t)) driven by a pulsatile flow: its limit
//   cycle against Kessel's 0D solver running the CORONARY block for 30
//   cycles of 40,000 steps: within 1e-8 of the pressure range (measured
//   1.2e-9), and second order (the difference falls by 4 when the step is
//   halved; checked at two step sizes);
// - the coronary time constants from the eigenvalues of M against the
//   closed form of its 2x2 system.
#include <kessel/lumped/simulator.h>
#include <kessel/lumped/svzerod_reader.h>
#include <kessel/periodicity/outlet_model.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace
{
  double
  flow(const double t)
  {
    // A pulsatile outflow (cm^3/s), positive on average.
    return 3. + 2. * std::sin(2. * M_PI * t) + std::cos(6. * M_PI * t);
  }

  double
  pim(const double t)
  {
    // A ventricle-like intramyocardial pressure (dyn/cm^2).
    return 2.e4 * std::pow(std::sin(M_PI * t), 2);
  }

  /// The coronary inlet pressure over the last of 30 cycles of a 0D run
  /// with @p steps steps per cycle, at the 101 table times.
  std::vector<double>
  simulated(const kessel::lumped::CoronaryBC::Parameters &p,
            const unsigned int                            steps)
  {
    std::ostringstream json, q, t, pi;
    json.precision(17);
    q.precision(17);
    pi.precision(17);
    for (unsigned int k = 0; k <= 100; ++k)
      {
        q << (k ? "," : "") << flow(k / 100.);
        pi << (k ? "," : "") << pim(k / 100.);
        t << (k ? "," : "") << k / 100.;
      }
    json << R"({"simulation_parameters": {"number_of_cardiac_cycles": 30,
      "number_of_time_pts_per_cardiac_cycle": )"
         << steps + 1 << R"(, "steady_initial": false,
      "output_all_cycles": false, "absolute_tolerance": 1e-7},
      "boundary_conditions": [
        {"bc_name": "IN", "bc_type": "FLOW", "bc_values": {"Q": [)"
         << q.str() << "], \"t\": [" << t.str() << R"(]}},
        {"bc_name": "COR", "bc_type": "CORONARY", "bc_values": {"Ra1": )"
         << p.Ra << ", \"Ra2\": " << p.Ram << ", \"Rv1\": " << p.Rv
         << ", \"Ca\": " << p.Ca << ", \"Cc\": " << p.Cim
         << ", \"P_v\": " << p.Pv << ", \"Pim\": [" << pi.str() << "], \"t\": ["
         << t.str() << R"(]}}],
      "vessels": [{"vessel_id": 0, "vessel_name": "v",
        "zero_d_element_type": "BloodVessel",
        "zero_d_element_values": {"R_poiseuille": 0.0},
        "boundary_conditions": {"inlet": "IN", "outlet": "COR"}}]})";
    auto model = kessel::lumped::parse_svzerod_json(json.str(), "coronary");
    const auto results =
      kessel::lumped::simulate(*model,
                               kessel::lumped::StartDerivative::consistent);
    const unsigned int c =
      model->network.pressure_index(model->vessels[0].outlet_connection);
    std::vector<double> p_out;
    for (unsigned int k = 0; k <= 100; ++k)
      p_out.push_back(results.y[k * steps / 100][c]);
    return p_out;
  }
} // namespace

int
main()
{
  using namespace kessel::periodicity;
  std::cout << std::scientific << std::setprecision(2);

  // 1. RCR with Pd(t), uneven samples.
  kessel::lumped::RCRParameters rcr;
  rcr.proximal_resistance = 800.;
  rcr.capacitance         = 2.e-4;
  rcr.distal_resistance   = 9000.;
  std::vector<double> times, q;
  for (unsigned int k = 0; k <= 80; ++k)
    {
      const double s = k / 80.;
      times.push_back(s + 0.03 * std::sin(2. * M_PI * s)); // uneven, [0, 1]
      q.push_back(flow(times.back()));
    }
  // Pd(t) with its samples among the flow samples (the RCR formula takes
  // Pd linear between flow samples, the general one between Pd's own).
  rcr.distal_pressure_table = kessel::base::TimeSeries(
    std::vector<double>{times[0], times[24], times[56], times[80]},
    {5000., 8000., 6000., 5000.},
    "Pd");
  rcr.distal_pressure = 5000.;
  const OutletModel rcr_model(rcr);
  auto              exact = rcr.periodic_capacitor_pressure(times, q);
  const auto general = rcr_model.linear_system().periodic_pressure(times, q);
  double     largest = 0.;
  for (std::size_t k = 0; k < q.size(); ++k)
    largest = std::max(largest,
                       std::abs(general[k] -
                                (exact[k] + rcr.proximal_resistance * q[k])) /
                         std::abs(general[k]));
  std::cout << "RCR with Pd(t), 81 uneven samples: the general cycle map "
            << (largest < 1e-12 ? "equals" : "DIFFERS FROM")
            << " the RCR's exact limit cycle to 1e-12 (relative)\n";

  // 2. A coronary outlet (tau/T about 0.5 and 0.05).
  kessel::lumped::CoronaryBC::Parameters p;
  p.Ra  = 2000.;
  p.Ram = 3000.;
  p.Rv  = 1000.;
  p.Ca  = 2.e-5;
  p.Cim = 4.e-4;
  p.Pv  = 500.;
  std::vector<double> tt, pimv;
  for (unsigned int k = 0; k <= 100; ++k)
    {
      tt.push_back(k / 100.);
      pimv.push_back(pim(k / 100.));
    }
  p.Pim                        = kessel::base::TimeSeries(tt, pimv, "Pim");
  const OutletModel   coronary = OutletModel::make_coronary(p);
  std::vector<double> qs;
  for (const double s : tt)
    qs.push_back(flow(s));
  const auto periodic = coronary.periodic_pressure(tt, qs);
  double     range = 0., low = 1e300, high = -1e300;
  for (const double v : periodic)
    low = std::min(low, v), high = std::max(high, v);
  range = high - low;
  std::vector<double> difference;
  for (const unsigned int steps : {20000u, 40000u})
    {
      const auto sim = simulated(p, steps);
      double     e   = 0.;
      for (std::size_t k = 0; k < sim.size(); ++k)
        e = std::max(e, std::abs(sim[k] - periodic[k]) / range);
      difference.push_back(e);
    }
  std::cout << "coronary limit cycle (pressure range " << std::fixed
            << std::setprecision(0) << range << " dyn/cm^2) vs 30 cycles of "
            << "the 0D CORONARY block: below 1e-8 of the range at 40,000 "
               "steps per cycle: "
            << (difference[1] < 1e-8 ? "yes" : "NO")
            << "; second order (ratio of the differences at 20,000 and 40,000 "
               "steps within 3.5-4.5): "
            << (difference[0] / difference[1] > 3.5 &&
                    difference[0] / difference[1] < 4.5 ?
                  "yes" :
                  "NO")
            << '\n';
  std::cout << std::scientific << std::setprecision(1) << "  (differences "
            << difference[0] << " and " << difference[1] << " of the range)\n";

  // 3. Time constants: eigenvalues of M against the closed form.
  const auto   tau = coronary.time_constants();
  const double G = 1. / p.Ram, Gv = 1. / p.Rv;
  const double tr   = -G / p.Ca - (G + Gv) / p.Cim;
  const double det  = G * Gv / (p.Ca * p.Cim);
  const double root = std::sqrt(tr * tr - 4. * det);
  const double slow = (root - tr) / (2. * det), fast = 2. / (root - tr);
  std::cout << std::setprecision(6) << "coronary time constants (s): " << tau[0]
            << ' ' << tau[1] << "; the closed form "
            << ((std::abs(tau[0] - slow) < 1e-12 * slow &&
                 std::abs(tau[1] - fast) < 1e-12 * fast) ?
                  "agrees" :
                  "DISAGREES")
            << " to 1e-12\n";
}
