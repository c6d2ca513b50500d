#include <deal.II/base/exceptions.h>
#include <deal.II/base/numbers.h>

#include <kessel/lumped/activation.h>

#include <algorithm>
#include <cmath>

namespace kessel::lumped
{
  namespace
  {
    constexpr double pi = dealii::numbers::PI;

    /// svZeroDSolver's ventricular elastance modes (cosine, sine).
    constexpr double fourier_modes[25][2] = {
      {0.283748803, 0.000000000},   {0.031830626, -0.374299825},
      {-0.209472400, -0.018127770}, {0.020520047, 0.073971113},
      {0.008316883, -0.047249597},  {-0.041677660, 0.003212163},
      {0.000867323, 0.019441411},   {-0.001675379, -0.005565534},
      {-0.011252277, 0.003401432},  {-0.000414677, 0.008376795},
      {0.000253749, -0.000071880},  {-0.002584966, 0.001566861},
      {0.000584752, 0.003143555},   {0.000028502, -0.000024787},
      {0.000022961, -0.000007476},  {0.000018735, -0.000001281},
      {0.000015573, 0.000001781},   {0.000013133, 0.000003494},
      {0.000011199, 0.000004507},   {0.000009634, 0.000005117},
      {0.000008343, 0.000005481},   {0.000007265, 0.000005687},
      {0.000006354, 0.000005789},   {0.000005575, 0.000005821},
      {0.000004903, 0.000005805}};

    double
    two_hill(const double t, const std::map<std::string, double> &p)
    {
      const double g1 = std::pow(t / p.at("tau_1"), p.at("m1"));
      const double g2 = std::pow(t / p.at("tau_2"), p.at("m2"));
      return g1 / (1. + g1) / (1. + g2);
    }
  } // namespace



  std::vector<std::string>
  Activation::parameter_names(const std::string &type)
  {
    if (type == "half_cosine")
      return {"t_active", "t_twitch"};
    if (type == "piecewise_cosine")
      return {"contract_start",
              "relax_start",
              "contract_duration",
              "relax_duration"};
    if (type == "two_hill")
      return {"t_shift", "tau_1", "tau_2", "m1", "m2"};
    if (type == "wrapping_cosine")
      return {"Tsa", "tpwave"};
    if (type == "fourier")
      return {};
    return {};
  }



  Activation::Activation(const std::string                   &type,
                         const std::map<std::string, double> &parameters,
                         const double                         period,
                         const std::string                   &where)
    : type(type)
    , p(parameters)
    , period(period)
  {
    const std::vector<std::string> names = parameter_names(type);
    AssertThrow(!names.empty() || type == "fourier",
                dealii::ExcMessage(
                  where + ": unknown activation_function type '" + type +
                  "' (half_cosine, piecewise_cosine, two_hill, "
                  "wrapping_cosine, fourier)."));
    AssertThrow(period > 0.,
                dealii::ExcMessage(where + ": the cardiac period must be "
                                           "positive."));
    for (const auto &[key, value] : parameters)
      AssertThrow(std::find(names.begin(), names.end(), key) != names.end(),
                  dealii::ExcMessage(where + ": activation_function '" + type +
                                     "' has no parameter '" + key + "'."));
    for (const std::string &key : names)
      AssertThrow(parameters.count(key) != 0,
                  dealii::ExcMessage(where + ": activation_function '" + type +
                                     "' needs '" + key + "'."));
    if (type == "two_hill")
      {
        // svZeroDSolver normalises by the maximum on a 1e-5 s grid.
        double largest = 0.;
        for (double t = 0.; t < period; t += 1e-5)
          largest = std::max(largest, two_hill(t, p));
        AssertThrow(largest > 0. && std::isfinite(largest),
                    dealii::ExcMessage(
                      where + ": the two_hill activation has no positive "
                              "maximum (tau_1, tau_2 must be > 0 s)."));
        scale = 1. / largest;
      }
    else if (type == "fourier")
      {
        constexpr int N        = 10000;
        double        smallest = 1e30, largest = -1e30;
        for (int k = 0; k < N; ++k)
          {
            const double v = ventricle_fourier_series(k * period / N, period);
            smallest       = std::min(smallest, v);
            largest        = std::max(largest, v);
          }
        offset = smallest;
        scale  = largest > smallest ? 1. / (largest - smallest) : 1.;
      }
  }



  double
  Activation::ventricle_fourier_series(const double t_in_cycle, const double T)
  {
    double value = 0.;
    for (int i = 0; i < 25; ++i)
      value += fourier_modes[i][0] * std::cos(2. * pi * i * t_in_cycle / T) -
               fourier_modes[i][1] * std::sin(2. * pi * i * t_in_cycle / T);
    return value;
  }



  double
  Activation::wrapping_cosine(const double t_in_cycle,
                              const double T,
                              const double Tsa_fraction,
                              const double tpwave_divisor)
  {
    const double Tsa    = T * Tsa_fraction;
    const double tpwave = T / tpwave_divisor;
    if (t_in_cycle <= tpwave)
      return 0.5 * (1. - std::cos(2. * pi * (t_in_cycle - tpwave + Tsa) / Tsa));
    if (t_in_cycle >= (T - Tsa) + tpwave && t_in_cycle < T)
      return 0.5 *
             (1. - std::cos(2. * pi * (t_in_cycle - tpwave - (T - Tsa)) / Tsa));
    return 0.;
  }



  double
  Activation::operator()(const double time) const
  {
    const double t = std::fmod(time, period);
    if (type == "half_cosine")
      {
        const double t_contract =
          t >= p.at("t_active") ? t - p.at("t_active") : 0.;
        return t_contract <= p.at("t_twitch") ?
                 -0.5 * std::cos(2. * pi * t_contract / p.at("t_twitch")) +
                   0.5 :
                 0.;
      }
    if (type == "piecewise_cosine")
      {
        double s = std::fmod(time - p.at("contract_start"), period);
        if (0. <= s && s < p.at("contract_duration"))
          return 0.5 * (1. - std::cos(pi * s / p.at("contract_duration")));
        s = std::fmod(time - p.at("relax_start"), period);
        if (0. <= s && s < p.at("relax_duration"))
          return 0.5 * (1. + std::cos(pi * s / p.at("relax_duration")));
        return 0.;
      }
    if (type == "two_hill")
      {
        double s = std::fmod(t - p.at("t_shift"), period);
        if (s < 0.)
          s += period;
        return scale * two_hill(s, p);
      }
    if (type == "wrapping_cosine")
      return wrapping_cosine(t, period, p.at("Tsa"), p.at("tpwave"));
    return (ventricle_fourier_series(t, period) - offset) * scale;
  }
} // namespace kessel::lumped
