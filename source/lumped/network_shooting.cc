#include <deal.II/base/exceptions.h>

#include <kessel/lumped/boundary_conditions.h>
#include <kessel/lumped/generalized_alpha.h>
#include <kessel/lumped/linear_network.h>
#include <kessel/lumped/network_shooting.h>
#include <kessel/lumped/shooting.h>
#include <kessel/lumped/svzerod_reader.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace kessel::lumped
{
  namespace
  {
    /// The recorded flow, linear between samples, not wrapped (the cycle's
    /// last sample is not its first).
    class SampledFlow : public BoundaryCondition
    {
    public:
      SampledFlow(const std::string         &name,
                  const std::vector<double> &times,
                  const std::vector<double> &flow)
        : BoundaryCondition(name, "FLOW")
        , times(times)
        , flow(flow)
      {}

      void
      assemble(const double time, LocalAssembler &a) const override
      {
        a.linear_y(0, Q, 1.);
        a.residual(0, -value(time));
      }

    private:
      double
      value(const double t) const
      {
        if (t <= times.front())
          return flow.front();
        if (t >= times.back())
          return flow.back();
        const auto i =
          std::upper_bound(times.begin(), times.end(), t) - times.begin();
        const double w = (t - times[i - 1]) / (times[i] - times[i - 1]);
        return (1. - w) * flow[i - 1] + w * flow[i];
      }

      std::vector<double> times, flow;
    };
  } // namespace



  NetworkShooting::NetworkShooting(const std::string &filename,
                                   const std::string &inlet)
    : filename(filename)
  {
    const auto model  = read_svzerod_json(filename);
    rho_infinity      = model->parameters.rho_infinity;
    this->inlet       = outlet_network_inlet(*model, inlet, filename);
    const auto *block = model->network.find_block(this->inlet);
    AssertThrow(block != nullptr &&
                  dynamic_cast<const FlowBC *>(block) != nullptr,
                dealii::ExcMessage(filename +
                                   ": the network has no FLOW boundary "
                                   "condition '" +
                                   this->inlet + "' to take the outlet flow."));
  }



  NetworkShooting::Cycle
  NetworkShooting::periodic_cycle(const std::vector<double> &times,
                                  const std::vector<double> &flow) const
  {
    AssertThrow(times.size() == flow.size() && times.size() >= 2 &&
                  times.back() > times.front(),
                dealii::ExcMessage(filename +
                                   ": shooting needs one closed cycle of flow "
                                   "samples."));
    const auto  model   = read_svzerod_json(filename);
    Network    &network = model->network;
    const auto &block =
      network.replace_block(std::make_unique<SampledFlow>(inlet, times, flow));
    const unsigned int p_index =
      network.pressure_index(block.outlet_connections[0]);
    const unsigned int n      = network.n_unknowns();
    const double       period = times.back() - times.front();

    // At rest: the steady network at the cycle's first flow.
    State rest;
    rest.y.reinit(n);
    rest.ydot.reinit(n);
    network.set_steady(true);
    {
      GeneralizedAlpha steady(network, period / 10., rho_infinity, 1e-10, 30);
      for (unsigned int i = 0; i < 31; ++i)
        steady.step(rest, times.front());
    }
    network.set_steady(false);
    rest.ydot = 0.;
    // Blocks that refer to the start state (CORONARY) keep this one.
    network.initialize(times.front(), rest.y, rest.ydot);

    std::vector<std::pair<double, std::unique_ptr<GeneralizedAlpha>>> steppers;
    const auto stepper = [&](const double h) -> GeneralizedAlpha & {
      for (auto &[dt, g] : steppers)
        if (std::abs(dt - h) <= 1e-12 * period)
          return *g;
      steppers.emplace_back(h,
                            std::make_unique<GeneralizedAlpha>(
                              network, h, rho_infinity, 1e-10, 30));
      return *steppers.back().second;
    };
    // One cycle from z = (y, y'); the inlet pressures if asked.
    const auto cycle = [&](const dealii::Vector<double> &z,
                           std::vector<double>          *pressure) {
      State s;
      s.y.reinit(n);
      s.ydot.reinit(n);
      for (unsigned int j = 0; j < n; ++j)
        {
          s.y[j]    = z[j];
          s.ydot[j] = z[n + j];
        }
      if (pressure)
        pressure->assign(1, s.y[p_index]);
      for (std::size_t i = 0; i + 1 < times.size(); ++i)
        {
          const double h = times[i + 1] - times[i];
          if (h > 0.)
            stepper(h).step(s, times[i]);
          if (pressure)
            pressure->push_back(s.y[p_index]);
        }
      dealii::Vector<double> end(2 * n);
      for (unsigned int j = 0; j < n; ++j)
        {
          end[j]     = s.y[j];
          end[n + j] = s.ydot[j];
        }
      return end;
    };
    dealii::Vector<double> z(2 * n);
    for (unsigned int j = 0; j < n; ++j)
      z[j] = rest.y[j];
    z = cycle(z, nullptr);
    const ShootingResult shot =
      shoot([&](const dealii::Vector<double> &x) { return cycle(x, nullptr); },
            z,
            n,
            1e-10,
            20,
            filename + " (under the recorded outlet flow)");
    Cycle result;
    result.iterations  = shot.iterations;
    result.residual    = shot.residual;
    result.multipliers = shot.multipliers;
    cycle(shot.z, &result.pressure);
    last_time_constants.clear();
    for (const double mu : result.multipliers)
      if (mu > 1e-12 && mu < 1.)
        last_time_constants.push_back(-period / std::log(mu));
    return result;
  }



  std::vector<double>
  NetworkShooting::time_constants() const
  {
    return last_time_constants;
  }
} // namespace kessel::lumped
