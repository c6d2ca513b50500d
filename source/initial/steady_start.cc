#include <kessel/initial/steady_start.h>

#include <algorithm>
#include <cmath>
#include <iomanip>

namespace kessel::initial
{
  SteadyStart
  steady_start(
    threed::NavierStokes                  &solver,
    std::shared_ptr<threed::InflowProfile> steady_inflow,
    const std::map<unsigned int, std::shared_ptr<coupling::OutletModel>>
                                          &steady_outlets,
    std::shared_ptr<threed::InflowProfile> inflow,
    const std::map<unsigned int, std::shared_ptr<coupling::OutletModel>>
                             &outlets,
    const unsigned int        inlet_id,
    const double              time_step,
    const SteadyStartOptions &options,
    std::ostream             &log)
  {
    solver.set_inlet(inlet_id, steady_inflow);
    for (const auto &[id, model] : steady_outlets)
      solver.set_outlet(id, model);
    SteadyStart result;
    result.flows     = solver.cap_flows();
    result.pressures = solver.cap_pressures();
    // Pseudo steps from the run's time step, doubled after each converged
    // step up to the pseudo time step (Newton does not converge from rest
    // at a large step), halved after a failed one (which leaves the
    // solution as it was); converged only at the largest step reached, as
    // a small step changes little even far from the steady state.
    double largest = options.time_step;
    double dt      = std::min(time_step, largest);
    log << "Steady start: pseudo time steps from " << dt << " to " << largest
        << " s, RCR outlets as Rp + Rd\n";
    // rho_infinity = 0: at a large step generalised-alpha damps the error
    // by rho_infinity per step (the run's 0.5 halved it: 22 steps to 1e-6
    // on tests/initial/calibration); a pseudo step needs no accuracy in
    // time.
    const double rho_infinity = solver.rho_infinity();
    solver.set_rho_infinity(0.);
    for (unsigned int n = 0; n < options.max_steps; ++n)
      {
        solver.set_time_step(dt);
        const threed::StepReport r = solver.advance();
        if (!r.converged)
          {
            AssertThrow(dt > time_step / 16.,
                        dealii::ExcMessage(
                          "Steady start: pseudo step " +
                          std::to_string(r.step) + " failed at dt = " +
                          std::to_string(dt) + " s: " + r.failure));
            log << "  pseudo step of " << dt << " s failed (" << r.failure
                << "); halving it\n";
            dt /= 2.;
            largest = dt;
            continue;
          }
        const auto q       = solver.cap_flows();
        const auto p       = solver.cap_pressures();
        double     q_scale = 0., p_scale = 0., change = 0.;
        for (unsigned int k = 0; k < q.size(); ++k)
          {
            q_scale = std::max(q_scale, std::abs(q[k]));
            p_scale = std::max(p_scale, std::abs(p[k]));
          }
        for (unsigned int k = 0; k < q.size(); ++k)
          change = std::max(
            {change,
             std::abs(q[k] - result.flows[k]) / std::max(q_scale, 1e-300),
             std::abs(p[k] - result.pressures[k]) / std::max(p_scale, 1e-300)});
        result.flows     = q;
        result.pressures = p;
        result.steps     = n + 1;
        log << "  pseudo step " << std::setw(3) << r.step << "  dt " << dt
            << " s  Newton " << r.newton_iterations << "  GMRES "
            << r.linear_iterations << "  largest change " << std::scientific
            << std::setprecision(2) << change << std::defaultfloat << '\n';
        if (dt >= largest && change <= options.tolerance)
          {
            result.converged = true;
            break;
          }
        dt = std::min(2. * dt, largest);
      }
    log << (result.converged ? "Steady state reached after " :
                               "Steady start: not converged after ")
        << result.steps << " pseudo steps\n";

    solver.set_inlet(inlet_id, inflow);
    for (const auto &[id, model] : outlets)
      solver.set_outlet(id, model);
    solver.set_time_step(time_step);
    solver.set_rho_infinity(rho_infinity);
    solver.reset_time(0.);
    return result;
  }
} // namespace kessel::initial
