#include <deal.II/base/exceptions.h>

#include <kessel/base/time_series.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <sstream>

namespace kessel::base
{
  namespace
  {
    std::string
    format(const double x)
    {
      std::ostringstream s;
      s << x;
      return s.str();
    }
  } // namespace



  TimeSeries::TimeSeries(const double value)
    : sample_times{0.}
    , sample_values{value}
  {}



  TimeSeries::TimeSeries(const std::vector<double> &times,
                         const std::vector<double> &values,
                         const std::string         &name)
    : sample_times(times)
    , sample_values(values)
  {
    AssertThrow(times.size() == values.size(),
                dealii::ExcMessage(name + ": " + std::to_string(times.size()) +
                                   " times but " +
                                   std::to_string(values.size()) +
                                   " values; give one value per time."));
    AssertThrow(!times.empty(),
                dealii::ExcMessage(name + ": the table is empty."));
    if (times.size() == 1)
      return;
    for (std::size_t i = 1; i < times.size(); ++i)
      AssertThrow(times[i] > times[i - 1],
                  dealii::ExcMessage(
                    name + ": times must increase strictly, but t[" +
                    std::to_string(i) + "] = " + format(times[i]) +
                    " s follows " + format(times[i - 1]) + " s."));
    for (const double v : values)
      AssertThrow(std::isfinite(v),
                  dealii::ExcMessage(name + ": the table holds a value that "
                                            "is not a finite number."));
  }



  std::size_t
  TimeSeries::interval(const double t, double &wrapped) const
  {
    const double t0 = sample_times.front();
    const double T  = period();
    wrapped         = t0 + std::fmod(t - t0, T);
    if (wrapped < t0)
      wrapped += T;
    // A time a rounding error short of a whole number of periods is at
    // phase 0, as the whole number itself is: times summed over steps
    // would otherwise take a table's last value at some cycle ends and its
    // first at others, and the two differ if the table is not periodic.
    if (wrapped - t0 > T * (1. - 1e-9))
      wrapped = t0;
    // upper_bound gives the first sample after the time; the interval
    // starts one before it.
    const auto it =
      std::upper_bound(sample_times.begin(), sample_times.end(), wrapped);
    std::size_t k = (it == sample_times.begin()) ?
                      0 :
                      static_cast<std::size_t>(it - sample_times.begin()) - 1;
    return std::min(k, sample_times.size() - 2);
  }



  double
  TimeSeries::value(const double t) const
  {
    if (is_constant())
      return sample_values.front();
    double            tw;
    const std::size_t k = interval(t, tw);
    const double      h = sample_times[k + 1] - sample_times[k];
    const double      w = (tw - sample_times[k]) / h;
    return (1. - w) * sample_values[k] + w * sample_values[k + 1];
  }



  double
  TimeSeries::derivative(const double t) const
  {
    if (is_constant())
      return 0.;
    double            tw;
    const std::size_t k = interval(t, tw);
    return (sample_values[k + 1] - sample_values[k]) /
           (sample_times[k + 1] - sample_times[k]);
  }



  double
  TimeSeries::time_average() const
  {
    if (is_constant())
      return sample_values.front();
    double integral = 0.;
    for (std::size_t k = 0; k + 1 < sample_times.size(); ++k)
      integral += 0.5 * (sample_values[k] + sample_values[k + 1]) *
                  (sample_times[k + 1] - sample_times[k]);
    return integral / period();
  }



  double
  TimeSeries::sample_mean() const
  {
    return std::accumulate(sample_values.begin(), sample_values.end(), 0.) /
           static_cast<double>(sample_values.size());
  }



  bool
  TimeSeries::is_constant() const
  {
    return sample_times.size() == 1;
  }



  double
  TimeSeries::period() const
  {
    return is_constant() ? 0. : sample_times.back() - sample_times.front();
  }



  const std::vector<double> &
  TimeSeries::times() const
  {
    return sample_times;
  }



  const std::vector<double> &
  TimeSeries::values() const
  {
    return sample_values;
  }


  TimeSeries
  read_time_series(const std::string &filename)
  {
    std::ifstream in(filename);
    AssertThrow(in,
                dealii::ExcMessage("Cannot open the table '" + filename +
                                   "'."));
    std::vector<double> t, v;
    std::string         line;
    for (unsigned int n = 1; std::getline(in, line); ++n)
      {
        line = line.substr(0, line.find('#'));
        std::istringstream words(line);
        double             a, b;
        std::string        extra;
        if (!(words >> a))
          {
            AssertThrow(line.find_first_not_of(" \t\r,") == std::string::npos,
                        dealii::ExcMessage(filename + ", line " +
                                           std::to_string(n) +
                                           ": expected 't value'."));
            continue;
          }
        AssertThrow(words >> b && !(words >> extra),
                    dealii::ExcMessage(filename + ", line " +
                                       std::to_string(n) +
                                       ": expected two numbers 't value'."));
        t.push_back(a);
        v.push_back(b);
      }
    // svFSI's .flow files start with `n_points n_modes`: a first row of
    // two integers whose first is the number of rows that follow.
    if (t.size() > 2 && t[0] == t.size() - 1 && t[0] == std::floor(t[0]) &&
        v[0] == std::floor(v[0]) && t[1] < t[0])
      {
        t.erase(t.begin());
        v.erase(v.begin());
      }
    return t.size() == 1 ? TimeSeries(v[0]) : TimeSeries(t, v, filename);
  }
} // namespace kessel::base
