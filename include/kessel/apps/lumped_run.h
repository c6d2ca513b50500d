#ifndef KESSEL_APPS_LUMPED_RUN_H
#define KESSEL_APPS_LUMPED_RUN_H

#include <deal.II/base/parameter_handler.h>

#include <ostream>
#include <string>
#include <vector>

namespace kessel::apps
{
  /**
   * A 0D run from a Kessel parameter file: an svZeroDSolver input, where the
   * results go, and an optional comparison with a reference (a peer's
   * results), so that a verification case is a single parameter file.
   */
  class LumpedRun
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /// @p base_directory resolves relative file names (the prm's directory).
    void
    parse_parameters(dealii::ParameterHandler &prm,
                     const std::string        &base_directory);

    /// Runs and reports to @p log; returns the process exit code.
    int
    run(std::ostream &log) const;

    std::string input_file;
    std::string output_directory;
    /// As ThreeDRun: the parameter file and its complete parameter set.
    std::string  parameter_file, used_parameters;
    unsigned int number_of_cycles = 0;
    bool         consistent_start = false;
    /// Run cycle by cycle until every RCR outlet is periodic (0: off).
    double       until_periodic_tolerance = 0.;
    unsigned int maximum_cycles           = 500;
    /// Continue a run from its newest checkpoint in the output directory
    /// (`kessel run FILE.prm --resume`).
    bool resume = false;
    /// Wall time between checkpoints (minutes; 0: only at the cycle ends of
    /// a run until periodic).
    double checkpoint_minutes = 30.;

    std::string              reference_file;
    std::vector<std::string> reference_columns;
    std::vector<std::string> skipped_names;
    double                   reference_tolerance = 1e-6;
    /// svZeroDSolver's pointwise criterion instead of the column maximum.
    bool pointwise_criterion = false;
  };

  /**
   * `kessel run IN.json [OUT.csv] [--until-periodic [TOL]] [--max-cycles N]`:
   * an svZeroDSolver input written as svZeroDSolver does (to standard output
   * without OUT.csv); with a tolerance, cycle by cycle until every RCR
   * outlet is within TOL of its periodic state. Returns the exit code.
   * With @p output_directory instead of OUT.csv (`--output DIR`), the results
   * go there as for a parameter file (zerod.csv, outlets.csv,
   * periodicity.csv), checkpoints too (at every cycle end of a run until
   * periodic, and every @p checkpoint_minutes of wall time), and @p resume
   * (`--resume`) continues from the newest checkpoint.
   */
  int
  run_svzerod(const std::string &input,
              const std::string &output,
              std::ostream      &log,
              const double       until_periodic_tolerance = 0.,
              const unsigned int maximum_cycles           = 500,
              const std::string &output_directory         = "",
              const bool         resume                   = false,
              const double       checkpoint_minutes       = 30.);
} // namespace kessel::apps

#endif
