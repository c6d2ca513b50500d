#ifndef KESSEL_PERIODICITY_ANALYSIS_H
#define KESSEL_PERIODICITY_ANALYSIS_H

#include <kessel/lumped/windkessel.h>

#include <string>
#include <vector>

namespace kessel::periodicity
{
  /// The history of one outlet: flow out of the model (cm^3/s) and
  /// pressure (dyn/cm^2) at the sample times, and the outlet's RCR.
  struct OutletHistory
  {
    std::string           name;
    lumped::RCRParameters rcr;
    std::vector<double>   flow;
    std::vector<double>   pressure;
  };

  /// The periodicity metrics of one outlet in one cycle (fractions, not %).
  struct CycleMetrics
  {
    unsigned int cycle = 0;
    /// Cycle means (trapezoidal rule) of flow and pressure.
    double mean_flow = 0., mean_pressure = 0.;
    /// Mean of the RCR limit-cycle pressure driven by this cycle's flow.
    double mean_pressure_periodic = 0.;
    /// |mean(P_periodic) - mean(P_n)| / mean(P_periodic).
    double asymptotic_error = 0.;
    /// |mean(P_n) - mean(P_{n-1})| / mean(P_periodic); NaN for cycle 0.
    double cyclic_error = 0.;
    /// mean |Q_n - Q_{n-1}| / max(max Q_n - min Q_n, |mean Q_n|); NaN for
    /// cycle 0.
    double flow_cyclic_error = 0.;
    /// max |P_periodic - P_n| / mean(P_periodic) over the cycle.
    double pointwise_error = 0.;
    /// Further cycles until asymptotic_error <= tolerance, extrapolating
    /// e^{-nT/tau} from this cycle (0 when already there).
    unsigned int cycles_to_tolerance = 0;
    /// asymptotic_error <= tolerance and flow_cyclic_error <= tolerance
    /// (so never in the first cycle, which has no flow cyclic error).
    bool converged = false;
  };

  struct OutletAnalysis
  {
    std::string           name;
    lumped::RCRParameters rcr;
    /// tau / T with tau = Rd C.
    double tau_over_T = 0.;
    /// alpha = 1 / (e^{T/tau} - 1): asymptotic / cyclic error for a single
    /// RCR.
    double alpha = 0.;
    /// ceil(-(tau/T) ln(tolerance)): cycles from rest to the tolerance.
    unsigned int cycles_from_rest = 0;
    /// Observed time constant from the decay of the asymptotic error (NaN
    /// if fewer than three cycles are above round-off).
    double                    observed_tau = 0.;
    std::vector<CycleMetrics> cycles;
    /// Pressure on the limit cycle driven by the last cycle's flow, at that
    /// cycle's sample times (for plots).
    std::vector<double> last_cycle_times, last_cycle_pressure,
      last_cycle_periodic_pressure;
  };

  /// The whole model.
  struct Analysis
  {
    double period    = 0.;
    double tolerance = 0.;
    /// Mean over outlets of Rd C.
    double mean_tau = 0.;
    /// alpha for mean_tau.
    double alpha = 0.;
    /// Observed model time constant: decay of the mean (over outlets)
    /// asymptotic error; NaN if it cannot be fitted.
    double                      observed_tau      = 0.;
    unsigned int                n_cycles          = 0;
    std::size_t                 n_ignored_samples = 0;
    std::vector<OutletAnalysis> outlets;
    /// First cycle in which every outlet is converged, or -1.
    int first_converged_cycle = -1;
    /// Whether the last cycle is converged at every outlet.
    bool converged = false;
  };

  /**
   * The periodicity analysis of Pfaller et al. (2021): for each outlet and
   * complete cycle, the cycle means, the pressure of the outlet's RCR limit
   * cycle driven by that cycle's flow (exact, see
   * RCRParameters::periodic_capacitor_pressure), asymptotic, cyclic and
   * pointwise errors, time constants and cycle counts. Independent of any
   * mesh: it sees sample times and outlet histories only.
   *
   * @p times in s; cycles start at @p t_start (default: the first sample).
   */
  Analysis
  analyse(const std::vector<double>        &times,
          const std::vector<OutletHistory> &outlets,
          const double                      period,
          const double                      tolerance,
          const double                      t_start);

  /// Least-squares decay rate of ln(errors) over cycles: returns tau such
  /// that errors ~ e^{-n T / tau}; uses entries above 1e-12 (NaN if fewer
  /// than three).
  double
  fit_time_constant(const std::vector<double> &errors, const double period);
} // namespace kessel::periodicity

#endif
