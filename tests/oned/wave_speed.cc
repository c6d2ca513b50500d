// Wave speed: a small flow pulse enters a long uniform vessel (Olufsen wall,
// physiological stiffness) ending in its characteristic impedance; the
// pressure front must travel at c0 = sqrt((2/3)(Eh/r0)/rho) within 2 %.
// Rigid limit: the same vessel with walls 1e4 times stiffer, RCR outlet and
// dt = 1e-3 s still converges to the steady Poiseuille solution.

#include <deal.II/base/exceptions.h>

#include <kessel/lumped/generalized_alpha.h>
#include <kessel/oned/system.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <vector>

using namespace kessel;

namespace
{
  oned::Model
  vessel(const double length, const unsigned int n_elements, const double dt)
  {
    oned::Model m;
    m.name = "vessel_";
    oned::Material wall;
    wall.name           = "WALL";
    wall.k1             = 2.0e7;
    wall.k2             = -22.5267;
    wall.k3             = 8.65e5;
    m.materials["WALL"] = wall;
    oned::Segment s;
    s.name       = "seg0";
    s.length     = length;
    s.n_elements = n_elements;
    s.area_in = s.area_out = M_PI; // r0 = 1 cm
    s.material             = "WALL";
    s.outlet_condition     = "RESISTANCE";
    s.outlet_table         = "OUT";
    m.segments.push_back(s);
    m.options.time_step   = dt;
    m.options.inlet_table = "IN";
    return m;
  }
} // namespace

void
run()
{
  {
    // Pulse: 0 -> 1 -> 0 cm^3/s over 20 ms, then nothing (period 10 s).
    auto         m  = vessel(150., 600, 5e-5);
    const auto  &w  = m.materials["WALL"];
    const double S0 = M_PI;
    const double c0 = std::sqrt(2. / 3. * w.eh_over_r0(S0) / w.density);
    m.tables["IN"]  = {{0., 0.}, {0.01, 1.}, {0.02, 0.}, {10., 0.}};
    m.tables["OUT"] = {{0., w.density * c0 / S0}}; // matched impedance
    oned::System             system(m);
    auto                     state = system.initial_state();
    lumped::GeneralizedAlpha integrator(
      system, m.options.time_step, 0., 1e-10, 50);
    integrator.set_increment_tolerance(1e-12);
    // Arrival of half of the local pulse height at z = 30 cm and 110 cm
    // (the local height: viscous losses shrink the pulse as it travels).
    const unsigned int  k1 = 120, k2 = 440;
    std::vector<double> history1{0.}, history2{0.};
    const double        dt = m.options.time_step;
    for (unsigned int i = 0; i < 4000; ++i)
      {
        integrator.step(state, i * dt);
        history1.push_back(system.pressure(state.y, 0, k1));
        history2.push_back(system.pressure(state.y, 0, k2));
      }
    auto arrival = [&](const std::vector<double> &p) {
      const double half = 0.5 * *std::max_element(p.begin(), p.end());
      for (std::size_t i = 1; i < p.size(); ++i)
        if (p[i] >= half)
          return dt * (i - (p[i] - half) / (p[i] - p[i - 1]));
      return -1.;
    };
    const double t1     = arrival(history1);
    const double t2     = arrival(history2);
    const double peak   = *std::max_element(history1.begin(), history1.end());
    const double p_half = 0.5 * w.density * c0 / S0; // of rho c0 Q / S0
    const double speed  = 80. / (t2 - t1);
    std::cout << std::setprecision(4) << "c0 = " << c0 << " cm/s; measured "
              << speed << " cm/s; within 2 %: "
              << (std::abs(speed / c0 - 1.) < 0.02 ? "yes" : "no")
              << "; peak pressure within 5 % of rho c0 Q / S0: "
              << (std::abs(peak / (2. * p_half) - 1.) < 0.05 ? "yes" : "no")
              << '\n';
  }
  {
    // Rigid limit: walls 1e4 times stiffer, RCR outlet, dt = 1e-3 s.
    auto  m = vessel(10., 50, 1e-3);
    auto &w = m.materials["WALL"];
    w.k1 *= 1e4;
    w.k3 *= 1e4;
    m.segments[0].outlet_condition = "RCR";
    m.tables["IN"]                 = {{0., 100.}, {1., 100.}};
    m.tables["OUT"]                = {{0., 50.}, {0., 1e-3}, {0., 50.}};
    oned::System             system(m);
    auto                     state = system.initial_state();
    lumped::GeneralizedAlpha integrator(system, 1e-3, 0., 1e-9, 50);
    integrator.set_increment_tolerance(1e-12);
    for (unsigned int i = 0; i < 1000; ++i)
      integrator.step(state, i * 1e-3);
    // Poiseuille: P_in = Q (8 pi mu L / A^2 + Rp + Rd).
    const double expected =
      100. * (8. * M_PI * w.viscosity * 10. / (M_PI * M_PI) + 100.);
    const double p_in = system.pressure(state.y, 0, 0);
    std::cout << "rigid limit (Eh/r0 = " << std::setprecision(3)
              << w.eh_over_r0(M_PI)
              << " dyn/cm^2): converged, inlet pressure within 1e-6 of "
                 "Poiseuille: "
              << (std::abs(p_in / expected - 1.) < 1e-6 ? "yes" : "no") << '\n';
  }
}

int
main()
{
  try
    {
      run();
    }
  catch (const dealii::ExceptionBase &e)
    {
      e.print_info(std::cout);
    }
}
