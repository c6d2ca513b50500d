#include <deal.II/base/exceptions.h>
#include <deal.II/lac/lapack_full_matrix.h>

#include <kessel/lumped/boundary_conditions.h>
#include <kessel/lumped/generalized_alpha.h>
#include <kessel/lumped/linear_network.h>
#include <kessel/lumped/network_shooting.h>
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
    const auto size_of = [&](const dealii::Vector<double> &z,
                             const unsigned int            first) {
      double m = 0.;
      for (unsigned int j = first; j < first + n; ++j)
        m = std::max(m, std::abs(z[j]));
      return m;
    };
    // |Phi(z) - z| on y, relative to |y|.
    const auto error = [&](const dealii::Vector<double> &z,
                           const dealii::Vector<double> &end) {
      double d = 0.;
      for (unsigned int j = 0; j < n; ++j)
        d = std::max(d, std::abs(end[j] - z[j]));
      return d / std::max(size_of(z, 0), 1e-300);
    };

    dealii::Vector<double> z(2 * n);
    for (unsigned int j = 0; j < n; ++j)
      z[j] = rest.y[j];
    z                                  = cycle(z, nullptr);
    dealii::Vector<double>     end     = cycle(z, nullptr);
    double                     current = error(z, end);
    dealii::FullMatrix<double> J(2 * n, 2 * n);
    // J = dPhi/dz at z by forward differences.
    const auto monodromy = [&]() {
      const double y_scale = std::max(size_of(z, 0), 1.),
                   d_scale = std::max(size_of(z, n), 1.);
      for (unsigned int c = 0; c < 2 * n; ++c)
        {
          dealii::Vector<double> shifted = z;
          const double           h =
            1e-7 * (std::abs(z[c]) + (c < n ? y_scale : d_scale));
          shifted[c] += h;
          const auto e = cycle(shifted, nullptr);
          for (unsigned int r = 0; r < 2 * n; ++r)
            J(r, c) = (e[r] - end[r]) / h;
        }
    };
    Cycle        result;
    const double tolerance = 1e-10;
    for (; current > tolerance && result.iterations < 20; ++result.iterations)
      {
        monodromy();
        // (J - I) dz = -(Phi(z) - z), least squares through the SVD (the
        // algebraic directions are not all independent).
        dealii::LAPACKFullMatrix<double> A(2 * n, 2 * n);
        for (unsigned int r = 0; r < 2 * n; ++r)
          for (unsigned int c = 0; c < 2 * n; ++c)
            A(r, c) = J(r, c) - (r == c ? 1. : 0.);
        A.compute_inverse_svd(1e-13);
        dealii::Vector<double> F(2 * n), dz(2 * n);
        for (unsigned int r = 0; r < 2 * n; ++r)
          F[r] = end[r] - z[r];
        A.vmult(dz, F);
        // Damped: halve the step until the error falls.
        bool accepted = false;
        for (double lambda = 1.; lambda > 1e-3 && !accepted; lambda /= 2.)
          {
            dealii::Vector<double> trial = z;
            trial.add(-lambda, dz);
            const auto   e  = cycle(trial, nullptr);
            const double et = error(trial, e);
            if (et < current)
              {
                z        = trial;
                end      = e;
                current  = et;
                accepted = true;
              }
          }
        if (!accepted)
          break;
      }
    {
      std::ostringstream message;
      message << filename << ": shooting to the network's periodic state "
              << "under the recorded flow did not converge (" << current
              << " after " << result.iterations
              << " Newton iterations; a network without a stable limit "
                 "cycle?).";
      AssertThrow(current <= tolerance, dealii::ExcMessage(message.str()));
    }
    result.residual = current;
    cycle(z, &result.pressure);

    // The Floquet multipliers at the cycle (J from the last iteration, or
    // a fresh one if the first guess was periodic already).
    if (result.iterations == 0)
      monodromy();
    dealii::LAPACKFullMatrix<double> M(2 * n, 2 * n);
    M = J;
    M.compute_eigenvalues();
    for (unsigned int i = 0; i < 2 * n; ++i)
      result.multipliers.push_back(std::abs(M.eigenvalue(i)));
    std::sort(result.multipliers.rbegin(), result.multipliers.rend());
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
