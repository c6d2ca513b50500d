#ifndef KESSEL_PERIODICITY_CYCLES_H
#define KESSEL_PERIODICITY_CYCLES_H

#include <string>
#include <vector>

namespace kessel::periodicity
{
  /**
   * The samples of one complete cardiac cycle, closed at its end: times run
   * from the cycle's first sample t_0 to t_0 + T, the last entry being the
   * closing value (interpolated from the next cycle's samples when there are
   * any, else the cycle's own first value: periodic closure). The
   * trapezoidal rule over these points integrates the piecewise-linear
   * signal over exactly one period.
   */
  struct CycleSamples
  {
    /// Cycle index n: the cycle covers [t_start + nT, t_start + (n+1)T).
    unsigned int        index = 0;
    std::vector<double> times;
    std::vector<double> values;
  };

  /// Mean over one period by the trapezoidal rule.
  double
  cycle_mean(const CycleSamples &cycle);

  /// Linear interpolation in a cycle at time @p t (clamped to its ends).
  double
  interpolate(const CycleSamples &cycle, const double t);

  /**
   * How a sampled history splits into cycles: cycle n covers
   * [t_start + nT, t_start + (n+1)T). A cycle is complete when the samples
   * reach to within 1.01 sampling intervals of its end (so data sampled at
   * dt, 2 dt, ..., T counts as one cycle; a history shorter than one period,
   * a stored cycle, may stop two intervals short). Incomplete trailing
   * samples are
   * reported in @p n_ignored_samples.
   */
  struct CyclePartition
  {
    double period  = 0.;
    double t_start = 0.;
    /// For each complete cycle, the index range [first, last) of samples.
    std::vector<std::pair<std::size_t, std::size_t>> ranges;
    std::size_t                                      n_ignored_samples = 0;

    CyclePartition(const std::vector<double> &times,
                   const double               period,
                   const double               t_start);

    std::size_t
    n_cycles() const;

    /// The closed samples of cycle @p n of the signal @p values.
    CycleSamples
    cycle(const std::size_t          n,
          const std::vector<double> &times,
          const std::vector<double> &values) const;
  };
} // namespace kessel::periodicity

#endif
