#ifndef KESSEL_PERIODICITY_ANALYSIS_H
#define KESSEL_PERIODICITY_ANALYSIS_H

#include <kessel/periodicity/outlet_model.h>

#include <string>
#include <vector>

namespace kessel::periodicity
{
  /// The history of one outlet: flow out of the model (cm^3/s) and
  /// pressure (dyn/cm^2) at the sample times, and the outlet's 0D model.
  struct OutletHistory
  {
    std::string         name;
    OutletModel         model;
    std::vector<double> flow;
    std::vector<double> pressure;
  };

  /// The periodicity metrics of one outlet in one cycle (fractions, not %).
  struct CycleMetrics
  {
    unsigned int cycle = 0;
    /// Cycle means (trapezoidal rule) of flow and pressure.
    double mean_flow = 0., mean_pressure = 0.;
    /// Cycle mean of the outlet model's periodic pressure driven by this
    /// cycle's flow: exact (OutletModel::periodic_mean_pressure), not the
    /// mean of the limit cycle's samples.
    double mean_pressure_periodic = 0.;
    /// |mean(P_periodic) - mean(P_n)| / mean(P_periodic).
    double asymptotic_error = 0.;
    /// |mean(P_n) - mean(P_{n-1})| / mean(P_periodic); NaN for cycle 0.
    double cyclic_error = 0.;
    /// mean |Q_n - Q_{n-1}| / max(max Q_n - min Q_n, |mean Q_n|); NaN for
    /// cycle 0.
    double flow_cyclic_error = 0.;
    /// max |P_periodic - P_n| / mean(P_periodic) over the cycle's samples;
    /// NaN where the model has no pointwise limit cycle (coronary).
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
    std::string name;
    OutletModel model;
    /// Why the outlet has no metrics (empty when it has): its periodic mean
    /// pressure is not positive, so relative errors are undefined. Such an
    /// outlet takes no part in the verdict and is reported as not analysed.
    std::string not_analysed;
    /// tau / T with tau the model's slowest time constant (Rd C for an
    /// RCR, 0 for a resistance).
    double tau_over_T = 0.;
    /// alpha = 1 / (e^{T/tau} - 1): asymptotic / cyclic error for a single
    /// time constant.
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
    /// Mean over the analysed outlets of their slowest time constant (Rd C
    /// for RCRs).
    double mean_tau = 0.;
    /// alpha for mean_tau.
    double alpha = 0.;
    /// Observed model time constant: decay of the mean (over outlets)
    /// asymptotic error; NaN if it cannot be fitted.
    double       observed_tau = 0.;
    unsigned int n_cycles     = 0;
    /// Samples of the history, and those after its last complete cycle.
    std::size_t                 n_samples         = 0;
    std::size_t                 n_ignored_samples = 0;
    std::vector<OutletAnalysis> outlets;
    /// Number of outlets with metrics (not OutletAnalysis::not_analysed).
    unsigned int n_analysed = 0;
    /// First cycle in which every analysed outlet is converged, or -1.
    int first_converged_cycle = -1;
    /// Whether the last cycle is converged at every outlet.
    bool converged = false;
    /// Whether the history's flows were positive into the model and their
    /// signs reversed (set by analyse_files()).
    bool flows_reversed = false;
  };

  /**
   * The periodicity analysis of Pfaller et al. (2021): for each outlet and
   * complete cycle, the cycle means, the periodic pressure of the outlet's
   * 0D model driven by that cycle's flow (exact, see OutletModel),
   * asymptotic, cyclic and pointwise errors, time constants and cycle counts.
   * Independent of any mesh: it sees sample times and outlet histories only.
   * Throws if no outlet can be analysed.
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
