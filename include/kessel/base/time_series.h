#ifndef KESSEL_BASE_TIME_SERIES_H
#define KESSEL_BASE_TIME_SERIES_H

#include <string>
#include <vector>

namespace kessel::base
{
  /**
   * A scalar quantity given at sample times, evaluated by linear
   * interpolation. A table with more than one sample is periodic with period
   * t.back() - t.front() (the convention of svZeroDSolver and svOneDSolver:
   * inflow tables list one cardiac cycle including both ends); a single value
   * is a constant.
   *
   * Units are those of the quantity (CGS: cm^3/s for flows, dyn/cm^2 for
   * pressures); times are in s.
   */
  class TimeSeries
  {
  public:
    /// A constant.
    explicit TimeSeries(const double value = 0.);

    /**
     * A periodic table. Throws if the sizes differ, fewer than two samples
     * are given, or the times do not increase strictly. @p name appears in
     * the error message.
     */
    TimeSeries(const std::vector<double> &times,
               const std::vector<double> &values,
               const std::string         &name = "table");

    /// Value at time @p t (wrapped into the period).
    double
    value(const double t) const;

    /// Time derivative at @p t (slope of the interval containing t).
    double
    derivative(const double t) const;

    /// Time average over one period (trapezoidal rule, exact for the
    /// piecewise-linear interpolant); the value itself for a constant.
    double
    time_average() const;

    /// Arithmetic mean of the samples (svZeroDSolver's "steady" value).
    double
    sample_mean() const;

    bool
    is_constant() const;

    /// Period in s; 0 for a constant.
    double
    period() const;

    const std::vector<double> &
    times() const;

    const std::vector<double> &
    values() const;

  private:
    /// Index k of the interval [t_k, t_{k+1}] holding the wrapped time.
    std::size_t
    interval(const double t, double &wrapped) const;

    std::vector<double> sample_times;
    std::vector<double> sample_values;
  };
  /**
   * Reads a two-column table `t value` per line (SimVascular's `.flow`
   * files; '#' starts a comment; svFSI's header row `n_points n_modes` is
   * skipped) into a periodic TimeSeries; throws naming
   * the file and line for anything else.
   */
  TimeSeries
  read_time_series(const std::string &filename);
} // namespace kessel::base

#endif
