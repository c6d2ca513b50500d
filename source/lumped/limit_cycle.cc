#include <deal.II/base/exceptions.h>

#include <kessel/lumped/generalized_alpha.h>
#include <kessel/lumped/limit_cycle.h>
#include <kessel/lumped/shooting.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace kessel::lumped
{
  bool
  is_closed_loop(const Model &model)
  {
    static const std::set<std::string> open = {
      "FLOW", "PRESSURE", "RESISTANCE", "RCR", "CORONARY", "CORONARY_VAR_RES"};
    for (const auto &block : model.network.blocks())
      if (open.count(block->type()) != 0)
        return false;
    return !model.network.blocks().empty();
  }



  std::vector<std::pair<std::string, unsigned int>>
  closed_loop_unknowns(const Model &model)
  {
    static const std::set<std::string> heart_unknowns = {
      "V_RA", "P_RV", "V_RV", "P_pul", "P_LA", "V_LA", "P_LV", "V_LV"};
    static const std::set<std::string> chambers = {
      "ChamberElastanceInductor",
      "ChamberElastanceInductorExponential",
      "LinearElastanceChamber",
      "ChamberSphere"};
    std::vector<std::pair<std::string, unsigned int>> chosen;
    const auto named = model.named_unknowns();
    for (const auto &block : model.network.blocks())
      {
        const bool heart = block->type() == "ClosedLoopHeartAndPulmonary";
        if (!heart && chambers.count(block->type()) == 0)
          continue;
        // The chamber's (or right atrium's) pressure at its inlet, the
        // aortic pressure at the heart's outlet.
        const std::string suffix = ":" + block->name();
        for (const auto &[name, index] : named)
          {
            const bool own = name.size() > suffix.size() &&
                             name.compare(name.size() - suffix.size(),
                                          suffix.size(),
                                          suffix) == 0;
            const std::string variable =
              own ? name.substr(0, name.size() - suffix.size()) : "";
            if (own && (heart ? heart_unknowns.count(variable) != 0 :
                                (variable == "Vc" || variable == "volume")))
              chosen.emplace_back(name, index);
          }
        const unsigned int p_in =
          model.network.pressure_index(block->inlet_connections.at(0));
        chosen.emplace_back("pressure:" + model.connection_names.at(
                                            block->inlet_connections[0]),
                            p_in);
        if (heart)
          chosen.emplace_back("pressure:" + model.connection_names.at(
                                              block->outlet_connections[0]),
                              model.network.pressure_index(
                                block->outlet_connections.at(0)));
      }
    if (chosen.empty())
      for (const auto &[name, index] : named)
        if (name.rfind("pressure:", 0) == 0)
          chosen.emplace_back(name, index);
    return chosen;
  }



  double
  LimitCycle::distance(const std::vector<std::vector<double>> &cycle) const
  {
    AssertThrow(cycle.size() == samples.size(),
                dealii::ExcMessage("The cycle has other unknowns than the "
                                   "limit cycle."));
    double d = 0.;
    for (unsigned int k = 0; k < samples.size(); ++k)
      {
        AssertThrow(cycle[k].size() == samples[k].size(),
                    dealii::ExcMessage("The cycle has another number of "
                                       "steps than the limit cycle."));
        double scale = 0., difference = 0.;
        for (unsigned int i = 0; i < samples[k].size(); ++i)
          {
            scale = std::max(scale, std::abs(samples[k][i]));
            difference =
              std::max(difference, std::abs(cycle[k][i] - samples[k][i]));
          }
        d = std::max(d, scale > 0. ? difference / scale : difference);
      }
    return d;
  }



  LimitCycle
  find_limit_cycle(
    Model                                                   &model,
    const State                                             &guess,
    const double                                             tolerance,
    const unsigned int                                       max_iterations,
    const std::vector<std::pair<std::string, unsigned int>> *monitored)
  {
    const auto        &p       = model.parameters;
    Network           &network = model.network;
    const unsigned int n       = network.n_unknowns();
    const unsigned int steps   = p.number_of_time_pts_per_cardiac_cycle - 1;
    const double       dt      = model.period / steps;
    GeneralizedAlpha   integrator(network,
                                dt,
                                p.rho_infinity,
                                p.absolute_tolerance,
                                p.maximum_nonlinear_iterations);

    LimitCycle result;
    result.unknowns = monitored ? *monitored : closed_loop_unknowns(model);
    // One cycle from z = (y, y'), the monitored samples if asked.
    const auto cycle = [&](const dealii::Vector<double>     &z,
                           std::vector<std::vector<double>> *samples) {
      State s;
      s.y.reinit(n);
      s.ydot.reinit(n);
      for (unsigned int j = 0; j < n; ++j)
        {
          s.y[j]    = z[j];
          s.ydot[j] = z[n + j] / dt;
        }
      const auto record = [&]() {
        if (samples)
          for (unsigned int k = 0; k < result.unknowns.size(); ++k)
            (*samples)[k].push_back(s.y[result.unknowns[k].second]);
      };
      if (samples)
        samples->assign(result.unknowns.size(), {});
      record();
      for (unsigned int i = 0; i < steps; ++i)
        {
          // A fresh Newton matrix at every cycle's start: the map must not
          // depend on the iterates of the cycle before.
          if (i == 0)
            integrator.refresh_jacobian();
          integrator.step(s, dt * i);
          record();
        }
      dealii::Vector<double> end(2 * n);
      for (unsigned int j = 0; j < n; ++j)
        {
          end[j]     = s.y[j];
          end[n + j] = dt * s.ydot[j];
        }
      return end;
    };

    // z = (y, dt y'): both parts in the units of y, so that the singular
    // values of J - I compare.
    dealii::Vector<double> z(2 * n);
    for (unsigned int j = 0; j < n; ++j)
      {
        z[j]     = guess.y[j];
        z[n + j] = dt * guess.ydot[j];
      }
    // Each unknown's size over a cycle from the guess (y and dt y'), with
    // a floor for those that stay zero.
    std::vector<double> scales(2 * n, 0.);
    {
      State s = guess;
      for (unsigned int i = 0; i <= steps; ++i)
        {
          for (unsigned int j = 0; j < n; ++j)
            {
              scales[j]     = std::max(scales[j], std::abs(s.y[j]));
              scales[n + j] = std::max(scales[n + j], dt * std::abs(s.ydot[j]));
            }
          if (i < steps)
            integrator.step(s, dt * i);
        }
      for (const unsigned int first : {0u, n})
        {
          const double top = *std::max_element(scales.begin() + first,
                                               scales.begin() + first + n);
          for (unsigned int j = first; j < first + n; ++j)
            scales[j] = std::max(scales[j], 1e-9 * top + 1e-300);
        }
    }
    const ShootingResult shot =
      shoot([&](const dealii::Vector<double> &x) { return cycle(x, nullptr); },
            z,
            n,
            tolerance,
            max_iterations,
            "the 0D model's limit cycle",
            true,
            scales);
    result.iterations = shot.iterations;
    result.history    = shot.history;
    result.n_neutral  = shot.n_neutral;
    result.start.y.reinit(n);
    result.start.ydot.reinit(n);
    for (unsigned int j = 0; j < n; ++j)
      {
        result.start.y[j]    = shot.z[j];
        result.start.ydot[j] = shot.z[n + j] / dt;
      }
    cycle(shot.z, &result.samples);
    // The neutral multipliers (|mu| = 1 to round-off) are the largest.
    result.multipliers.assign(shot.multipliers.begin() + shot.n_neutral,
                              shot.multipliers.end());
    if (!result.multipliers.empty() && result.multipliers[0] < 1. &&
        result.multipliers[0] > 0.)
      {
        result.slowest_multiplier = result.multipliers[0];
        result.time_constant =
          -model.period / std::log(result.slowest_multiplier);
      }
    return result;
  }
} // namespace kessel::lumped
