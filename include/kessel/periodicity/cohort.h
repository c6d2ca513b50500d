#ifndef KESSEL_PERIODICITY_COHORT_H
#define KESSEL_PERIODICITY_COHORT_H

#include <kessel/periodicity/analysis.h>
#include <kessel/periodicity/outlet_models.h>

#include <ostream>
#include <string>
#include <vector>

namespace kessel::periodicity
{
  /// The sign convention of a results file's outlet flows.
  enum class FlowSign
  {
    /// Positive out of the model (Kessel's, svSolver's usual).
    out_of_model,
    /// Positive into the model.
    into_model,
    /// Out of the model unless the outlets' net mean flow is negative, which
    /// mass conservation rules out (the inflow is not among the outlets).
    detect
  };

  /**
   * The periodicity analysis of a results file (time, Q_<cap>, p_<cap>) with
   * the outlet models of a boundary-condition file (read_outlet_models()):
   * what `kessel periodicity RESULTS.csv BC.json` and the cohort share. Every
   * outlet of the models needs its two columns; errors name the files.
   * @p t_start NaN means the first sample. Analysis::flows_reversed tells
   * whether the flows were taken as positive into the model.
   */
  Analysis
  analyse_files(const std::string  &results_file,
                const OutletModels &models,
                const std::string  &models_file,
                const double        tolerance,
                const double        t_start,
                const FlowSign      sign = FlowSign::detect);

  /// One model of a cohort: its stored cycle(s) against the periodic state.
  struct CohortModel
  {
    std::string  model, category;
    double       period    = 0.;
    unsigned int n_samples = 0, n_rcr = 0, n_resistance = 0, n_coronary = 0,
                 n_not_analysed = 0;
    /// tau/T over the analysed outlets (slowest time constant each).
    double tau_min = 0., tau_mean = 0., tau_max = 0.;
    /// Largest asymptotic error of the last cycle over the analysed outlets.
    double      max_error = 0.;
    std::string worst_outlet;
    /// max_error <= tolerance (the pressure criterion: a single stored
    /// cycle has no flow cyclic error).
    bool periodic = false;
    /// (tau_mean) ln(max_error / tolerance): cycles still needed from the
    /// stored state (0 when periodic).
    double cycles_needed = 0.;
    /// -(tau_mean) ln(tolerance): cycles a start from rest needs.
    double cycles_from_rest = 0.;
    /// Why the model could not be analysed (empty if it was).
    std::string error;
    Analysis    analysis;
  };

  /**
   * Every model of @p directory: each `<model>_bc.json` with its
   * `<model>_caps.csv` (the layout of data/vmr-cohort), in name order. A
   * model that cannot be analysed gets a row with the reason, not a silent
   * skip. Progress lines go to @p log.
   */
  std::vector<CohortModel>
  analyse_cohort(const std::string &directory,
                 const double       tolerance,
                 std::ostream      &log);

  /// cohort.csv: one row per model.
  void
  write_cohort_csv(const std::vector<CohortModel> &cohort, std::ostream &out);

  /// cohort_outlets.csv: one row per outlet of every analysed model.
  void
  write_cohort_outlets_csv(const std::vector<CohortModel> &cohort,
                           std::ostream                   &out);

  /// Per category and overall: models, how many are periodic, tau/T range,
  /// the worst, and the cycles a start from rest needs.
  void
  print_cohort_summary(const std::vector<CohortModel> &cohort,
                       const double                    tolerance,
                       std::ostream                   &out);
} // namespace kessel::periodicity

#endif
