#include <deal.II/base/exceptions.h>

#include <kessel/periodicity/analysis.h>
#include <kessel/periodicity/cycles.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace kessel::periodicity
{
  namespace
  {
    constexpr double not_available = std::numeric_limits<double>::quiet_NaN();
  }



  double
  fit_time_constant(const std::vector<double> &errors, const double period)
  {
    // Round-off floor: errors this small no longer decay exponentially.
    std::vector<std::pair<double, double>> points;
    for (std::size_t n = 0; n < errors.size(); ++n)
      if (errors[n] > 1e-12 && std::isfinite(errors[n]))
        points.emplace_back(n, std::log(errors[n]));
    if (points.size() < 3)
      return not_available;
    double sx = 0., sy = 0., sxx = 0., sxy = 0.;
    for (const auto &[x, y] : points)
      {
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
      }
    const double m     = points.size();
    const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
    return slope < 0. ? -period / slope : not_available;
  }



  Analysis
  analyse(const std::vector<double>        &times,
          const std::vector<OutletHistory> &outlets,
          const double                      period,
          const double                      tolerance,
          const double                      t_start)
  {
    AssertThrow(!outlets.empty(),
                dealii::ExcMessage("The periodicity analysis needs at least "
                                   "one outlet with a 0D model."));
    AssertThrow(tolerance > 0. && tolerance < 1.,
                dealii::ExcMessage("The tolerance is a fraction in (0, 1)."));
    const CyclePartition partition(times, period, t_start);
    AssertThrow(partition.n_cycles() > 0,
                dealii::ExcMessage(
                  "The history holds no complete cardiac cycle of " +
                  std::to_string(period) + " s (it spans " +
                  std::to_string(times.back() - times.front()) + " s)."));

    Analysis analysis;
    analysis.period            = period;
    analysis.tolerance         = tolerance;
    analysis.n_cycles          = partition.n_cycles();
    analysis.n_samples         = times.size();
    analysis.n_ignored_samples = partition.n_ignored_samples;

    for (const auto &outlet : outlets)
      {
        outlet.model.check(outlet.name);
        AssertThrow(outlet.flow.size() == times.size() &&
                      outlet.pressure.size() == times.size(),
                    dealii::ExcMessage("Outlet '" + outlet.name +
                                       "': one flow and one pressure per "
                                       "time are needed."));
        OutletAnalysis result;
        result.name  = outlet.name;
        result.model = outlet.model;
        // A nonlinear network's time constants are those of its cycle
        // under the simulated flow: known once a cycle is shot (below).
        double     tau               = outlet.model.time_constant();
        const auto set_time_constant = [&]() {
          result.tau_over_T = tau / period;
          result.alpha      = tau > 0. ? 1. / std::expm1(period / tau) : 0.;
          result.cycles_from_rest = static_cast<unsigned int>(
            std::ceil(-tau / period * std::log(tolerance)));
        };
        set_time_constant();

        CycleSamples previous_flow;
        double       previous_mean_pressure = 0.;
        for (std::size_t n = 0; n < partition.n_cycles(); ++n)
          {
            const CycleSamples Q = partition.cycle(n, times, outlet.flow);
            const CycleSamples P = partition.cycle(n, times, outlet.pressure);
            CycleSamples       periodic = Q;
            if (outlet.model.has_periodic_pressure())
              try
                {
                  periodic.values =
                    outlet.model.periodic_pressure(Q.times, Q.values);
                }
              catch (const std::exception &e)
                {
                  // A nonlinear network whose shooting fails: this outlet
                  // is not analysed (a run until periodic goes on).
                  if (outlet.model.is_linear())
                    throw;
                  std::fill(periodic.values.begin(),
                            periodic.values.end(),
                            not_available);
                  if (result.not_analysed.empty())
                    result.not_analysed =
                      std::string("its periodic state was not found: ") +
                      e.what();
                }
            else
              std::fill(periodic.values.begin(),
                        periodic.values.end(),
                        not_available);

            CycleMetrics m;
            m.cycle         = n;
            m.mean_flow     = cycle_mean(Q);
            m.mean_pressure = cycle_mean(P);
            m.mean_pressure_periodic =
              outlet.model.is_linear() ?
                outlet.model.periodic_mean_pressure(m.mean_flow) :
                cycle_mean(periodic);
            if (!outlet.model.is_linear())
              {
                tau = outlet.model.time_constant();
                set_time_constant();
              }
            const double scale = m.mean_pressure_periodic;
            if (!(scale > 0.) && result.not_analysed.empty())
              {
                std::ostringstream reason;
                reason << "its periodic mean pressure, ";
                if (outlet.model.is_linear())
                  reason << outlet.model.distal_pressure() << " + "
                         << outlet.model.total_resistance() << " x "
                         << m.mean_flow << " = ";
                reason << scale << " dyn/cm^2 in cycle " << n
                       << ", is not positive (mean flow "
                       << (m.mean_flow < 0. ? "into" : "out of")
                       << " the model), so relative errors are undefined";
                result.not_analysed = reason.str();
              }
            m.asymptotic_error =
              std::abs(m.mean_pressure_periodic - m.mean_pressure) / scale;
            m.pointwise_error =
              outlet.model.has_periodic_pressure() ? 0. : not_available;
            if (outlet.model.has_periodic_pressure())
              for (std::size_t i = 0; i < P.values.size(); ++i)
                m.pointwise_error =
                  std::max(m.pointwise_error,
                           std::abs(periodic.values[i] - P.values[i]) / scale);
            if (n == 0)
              {
                m.cyclic_error      = not_available;
                m.flow_cyclic_error = not_available;
              }
            else
              {
                m.cyclic_error =
                  std::abs(m.mean_pressure - previous_mean_pressure) / scale;
                // mean over the cycle of |Q_n(t) - Q_{n-1}(t - T)|.
                CycleSamples difference = Q;
                for (std::size_t i = 0; i < Q.times.size(); ++i)
                  difference.values[i] =
                    std::abs(Q.values[i] -
                             interpolate(previous_flow, Q.times[i] - period));
                const auto [lo, hi] =
                  std::minmax_element(Q.values.begin(), Q.values.end());
                // The flow's scale: its range over the cycle, or its mean
                // for a nearly steady flow (whose range is round-off).
                const double range = std::max(*hi - *lo, std::abs(m.mean_flow));
                m.flow_cyclic_error =
                  range > 0. ? cycle_mean(difference) / range : 0.;
              }
            // A resistance has no time constant: one more cycle is all that
            // can change its state.
            m.cycles_to_tolerance =
              m.asymptotic_error <= tolerance ?
                0 :
                std::max(1u,
                         static_cast<unsigned int>(std::ceil(
                           tau / period *
                           std::log(m.asymptotic_error / tolerance))));
            // The flow criterion needs a previous cycle: a single cycle is
            // never declared periodic, however close its pressure is.
            m.converged = m.asymptotic_error <= tolerance &&
                          m.flow_cyclic_error <= tolerance;
            result.cycles.push_back(m);

            previous_flow          = Q;
            previous_mean_pressure = m.mean_pressure;
            if (n + 1 == partition.n_cycles())
              {
                result.last_cycle_times             = P.times;
                result.last_cycle_pressure          = P.values;
                result.last_cycle_periodic_pressure = periodic.values;
              }
          }
        if (!result.not_analysed.empty())
          for (auto &m : result.cycles)
            {
              m.asymptotic_error = m.cyclic_error = m.pointwise_error =
                not_available;
              m.cycles_to_tolerance = 0;
              m.converged           = false;
            }
        std::vector<double> errors;
        for (const auto &m : result.cycles)
          errors.push_back(m.asymptotic_error);
        result.observed_tau = fit_time_constant(errors, period);
        analysis.n_analysed += result.not_analysed.empty() ? 1 : 0;
        analysis.outlets.push_back(result);
      }
    {
      std::string reasons;
      for (const auto &o : analysis.outlets)
        reasons += "\n  outlet '" + o.name + "': " + o.not_analysed;
      AssertThrow(analysis.n_analysed > 0,
                  dealii::ExcMessage(
                    "No outlet can be analysed (is the flow column's sign "
                    "right? flow out of the model is positive):" +
                    reasons));
    }

    double tau_sum = 0.;
    for (const auto &o : analysis.outlets)
      if (o.not_analysed.empty())
        tau_sum += o.model.time_constant();
    analysis.mean_tau = tau_sum / analysis.n_analysed;
    analysis.alpha =
      analysis.mean_tau > 0. ? 1. / std::expm1(period / analysis.mean_tau) : 0.;

    std::vector<double> mean_errors(analysis.n_cycles, 0.);
    for (unsigned int n = 0; n < analysis.n_cycles; ++n)
      {
        bool all = true;
        for (const auto &o : analysis.outlets)
          if (o.not_analysed.empty())
            {
              mean_errors[n] +=
                o.cycles[n].asymptotic_error / analysis.n_analysed;
              all = all && o.cycles[n].converged;
            }
        if (all && analysis.first_converged_cycle < 0)
          analysis.first_converged_cycle = n;
        if (n + 1 == analysis.n_cycles)
          analysis.converged = all;
      }
    analysis.observed_tau = fit_time_constant(mean_errors, period);
    return analysis;
  }
} // namespace kessel::periodicity
