#include <deal.II/base/exceptions.h>

#include <kessel/periodicity/cycles.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace kessel::periodicity
{
  double
  cycle_mean(const CycleSamples &cycle)
  {
    const auto &t        = cycle.times;
    const auto &v        = cycle.values;
    double      integral = 0.;
    for (std::size_t i = 0; i + 1 < t.size(); ++i)
      integral += 0.5 * (v[i] + v[i + 1]) * (t[i + 1] - t[i]);
    return integral / (t.back() - t.front());
  }



  double
  interpolate(const CycleSamples &cycle, const double t)
  {
    const auto &times = cycle.times;
    if (t <= times.front())
      return cycle.values.front();
    if (t >= times.back())
      return cycle.values.back();
    const std::size_t k =
      std::upper_bound(times.begin(), times.end(), t) - times.begin() - 1;
    const double w = (t - times[k]) / (times[k + 1] - times[k]);
    return (1. - w) * cycle.values[k] + w * cycle.values[k + 1];
  }



  CyclePartition::CyclePartition(const std::vector<double> &times,
                                 const double               period,
                                 const double               t_start)
    : period(period)
    , t_start(t_start)
  {
    AssertThrow(period > 0.,
                dealii::ExcMessage("The cardiac period must be positive."));
    AssertThrow(times.size() >= 2,
                dealii::ExcMessage("The history needs at least two samples."));
    double max_spacing = 0.;
    for (std::size_t i = 1; i < times.size(); ++i)
      {
        // Two samples at one time are a jump of the state (an outlet-state
        // acceleration step between cycles): the value before and after.
        AssertThrow(times[i] > times[i - 1] ||
                      (times[i] == times[i - 1] &&
                       (i < 2 || times[i - 1] > times[i - 2])),
                    dealii::ExcMessage(
                      "The times of the history must increase (at most two "
                      "samples at one time, a jump), but sample " +
                      std::to_string(i) + " does not."));
        max_spacing = std::max(max_spacing, times[i] - times[i - 1]);
      }
    AssertThrow(max_spacing < 0.5 * period,
                dealii::ExcMessage("The history is sampled too coarsely for a "
                                   "period of " +
                                   std::to_string(period) + " s."));

    std::size_t first =
      std::lower_bound(times.begin(), times.end(), t_start - 1e-9 * period) -
      times.begin();
    // A history shorter than one period is one stored cycle (as in the
    // Vascular Model Repository's results, some of which stop up to two
    // sampling intervals short of t_0 + T): it is closed periodically.
    const bool   stored_cycle = times.back() - times.front() < period;
    const double reach        = stored_cycle ? 2.01 : 1.01;
    for (unsigned int n = 0;; ++n)
      {
        const double end = t_start + (n + 1) * period;
        if (times.back() < end - reach * max_spacing)
          break;
        std::size_t last = first;
        while (last < times.size() && times[last] < end - 1e-9 * period)
          ++last;
        if (last == first)
          break;
        ranges.emplace_back(first, last);
        first = last;
      }
    // A single sample at the end of the last cycle closes it; it is no
    // partial cycle.
    n_ignored_samples = times.size() - first;
    if (n_ignored_samples == 1 && !ranges.empty() &&
        std::abs(times.back() - (t_start + ranges.size() * period)) <
          1e-9 * period)
      n_ignored_samples = 0;
  }



  std::size_t
  CyclePartition::n_cycles() const
  {
    return ranges.size();
  }



  CycleSamples
  CyclePartition::cycle(const std::size_t          n,
                        const std::vector<double> &times,
                        const std::vector<double> &values) const
  {
    const auto [first, last] = ranges[n];
    CycleSamples c;
    c.index = n;
    c.times.assign(times.begin() + first, times.begin() + last);
    c.values.assign(values.begin() + first, values.begin() + last);
    // Close the cycle at t_0 + T: interpolated from the samples that follow
    // if they reach that far, else with the cycle's own first value
    // (periodic closure, for histories that end with the cycle).
    const double t_close = c.times.front() + period;
    if (t_close - c.times.back() <= 1e-9 * period)
      return c;
    // The sample at the cycle's end may lie a rounding error before
    // t_0 + T (a time accumulated step by step): it is the end sample.
    const std::size_t k = std::lower_bound(times.begin() + last,
                                           times.end(),
                                           t_close - 1e-9 * period) -
                          times.begin();
    // Periodic closure takes the value after a jump at the cycle's start.
    double v_close = c.values.front();
    if (c.times.size() > 1 && c.times[1] == c.times[0])
      v_close = c.values[1];
    if (k < times.size() && std::abs(times[k] - t_close) <= 1e-9 * period)
      v_close = values[k];
    else if (k < times.size())
      {
        const double w = (t_close - times[k - 1]) / (times[k] - times[k - 1]);
        v_close        = (1. - w) * values[k - 1] + w * values[k];
      }
    c.times.push_back(t_close);
    c.values.push_back(v_close);
    return c;
  }
} // namespace kessel::periodicity
