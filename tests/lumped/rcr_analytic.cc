// An RCR outlet driven by Q(t) = Q0 + Q1 sin(2 pi t / T) from a discharged
// capacitor, against the closed-form solution
//   P_c(t) = Rd Q0 (1 - e^{-t/tau})
//          + Rd Q1 / (1 + w^2 tau^2) (sin wt - w tau cos wt + w tau
//          e^{-t/tau}),
//   P(t)   = P_c(t) + Rp Q(t).
// Checks: relative error <= 1e-4 with 1000 steps per cycle, second-order
// convergence in dt, and the start-up error of svZeroDSolver's
// inconsistent start that the consistent start removes.

#include <kessel/lumped/simulator.h>
#include <kessel/lumped/svzerod_reader.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace
{
  constexpr double T = 1.0, Q0 = 5.0, Q1 = 4.0;       // s, cm^3/s
  constexpr double Rp = 121., Rd = 1212., C = 1.5e-4; // CGS
  constexpr double R_vessel = 100.;                   // dyn s/cm^5

  double
  exact_pressure(const double t)
  {
    const double w = 2. * M_PI / T, tau = Rd * C;
    const double Pc = Rd * Q0 * (1. - std::exp(-t / tau)) +
                      Rd * Q1 / (1. + w * w * tau * tau) *
                        (std::sin(w * t) - w * tau * std::cos(w * t) +
                         w * tau * std::exp(-t / tau));
    return Pc + Rp * (Q0 + Q1 * std::sin(w * t));
  }

  std::string
  model_json(const unsigned int points_per_cycle)
  {
    // The inflow table is much finer than any time step, so that its
    // interpolation error stays below the integrator's.
    std::ostringstream q, t;
    q.precision(17);
    t.precision(17);
    const unsigned int n = 8000;
    for (unsigned int i = 0; i <= n; ++i)
      {
        const double ti = T * i / n;
        q << (i ? "," : "") << Q0 + Q1 * std::sin(2. * M_PI * ti / T);
        t << (i ? "," : "") << ti;
      }
    std::ostringstream json;
    json.precision(17);
    json << R"({"simulation_parameters": {"number_of_cardiac_cycles": 3,
      "number_of_time_pts_per_cardiac_cycle": )"
         << points_per_cycle << R"(, "steady_initial": false,
      "output_all_cycles": true, "absolute_tolerance": 1e-10},
      "boundary_conditions": [
        {"bc_name": "INFLOW", "bc_type": "FLOW", "bc_values": {"Q": [)"
         << q.str() << "], \"t\": [" << t.str() << R"(]}},
        {"bc_name": "OUT", "bc_type": "RCR", "bc_values":
          {"Rp": )"
         << Rp << ", \"C\": " << C << ", \"Rd\": " << Rd << R"(, "Pd": 0.0}}],
      "vessels": [{"vessel_id": 0, "vessel_name": "v",
        "zero_d_element_type": "BloodVessel",
        "zero_d_element_values": {"R_poiseuille": )"
         << R_vessel << R"(},
        "boundary_conditions": {"inlet": "INFLOW", "outlet": "OUT"}}]})";
    return json.str();
  }

  /// Max over all stored times of |P - P_exact| / max |P_exact| at the RCR.
  double
  relative_error(const unsigned int                    steps_per_cycle,
                 const kessel::lumped::StartDerivative start,
                 const bool                            first_step_only = false)
  {
    auto model =
      kessel::lumped::parse_svzerod_json(model_json(steps_per_cycle + 1),
                                         "rcr_analytic");
    const auto         results = kessel::lumped::simulate(*model, start);
    const unsigned int pressure =
      model->network.pressure_index(model->vessels[0].outlet_connection);
    double max_error = 0., max_exact = 0.;
    for (std::size_t k = 0; k < results.times.size(); ++k)
      {
        const double exact = exact_pressure(results.times[k]);
        max_exact          = std::max(max_exact, std::abs(exact));
        if (first_step_only && k != 1)
          continue;
        max_error =
          std::max(max_error, std::abs(results.y[k][pressure] - exact));
      }
    return max_error / max_exact;
  }
} // namespace

int
main()
{
  using kessel::lumped::StartDerivative;
  std::cout << "RCR (tau/T = " << Rd * C / T
            << ") from rest, consistent start\n";
  std::cout << "steps/cycle  relative error   observed order\n";
  double previous = 0.;
  for (const unsigned int n : {50u, 100u, 200u, 400u})
    {
      const double e = relative_error(n, StartDerivative::consistent);
      std::cout << std::setw(11) << n << "  " << std::scientific
                << std::setprecision(1) << e;
      if (previous > 0.)
        std::cout << "   " << std::fixed << std::setprecision(1)
                  << std::log2(previous / e);
      std::cout << '\n';
      previous = e;
    }
  const double e1000 = relative_error(1000, StartDerivative::consistent);
  std::cout << "1000 steps/cycle: relative error <= 1e-4: "
            << (e1000 <= 1e-4 ? "yes" : "NO") << '\n';

  // svZeroDSolver's start from y = ydot = 0 with steady_initial false is
  // inconsistent (Q(0) = 0 instead of Q0): a start-up error in the first
  // step, which the consistent start does not have.
  const double inconsistent =
    relative_error(1000, StartDerivative::svzerod, true);
  const double consistent =
    relative_error(1000, StartDerivative::consistent, true);
  std::cout << "first-step error, zero derivative: above 1e-2: "
            << (inconsistent > 1e-2 ? "yes" : "no")
            << "; consistent start: below 1e-6: "
            << (consistent < 1e-6 ? "yes" : "no") << '\n';
}
