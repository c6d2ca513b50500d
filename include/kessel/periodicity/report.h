#ifndef KESSEL_PERIODICITY_REPORT_H
#define KESSEL_PERIODICITY_REPORT_H

#include <kessel/periodicity/analysis.h>

#include <ostream>
#include <string>

namespace kessel::periodicity
{
  /// @p text as one CSV field: quoted if it holds a comma, quote or newline.
  std::string
  quoted(const std::string &text);

  /// "5 RCR outlets" or "7 outlets (5 RCR, 2 coronary)".
  std::string
  outlet_count(const Analysis &analysis);

  /// @p x with @p digits significant digits; empty for NaN (a CSV blank).
  std::string
  format_number(const double x, const int digits = 10);

  /// Writes the per-outlet, per-cycle table (periodicity.csv).
  void
  write_periodicity_csv(const Analysis &analysis, std::ostream &out);

  /// Prints the readable table and the one-line verdict.
  void
  print_periodicity_report(const Analysis &analysis, std::ostream &out);

  /**
   * The progress line of a run until periodic after its cycle @p cycle
   * (1-based) of at most @p maximum_cycles: the last cycle's asymptotic
   * error per outlet (at most @p listed of them, the largest first), and
   * an estimate of the remaining cycles (the largest cycles_to_tolerance,
   * capped by the maximum) and wall time from @p seconds, the wall time
   * of the last @p cycles_timed cycles (those of this process: a resumed
   * run did not time the earlier ones).
   */
  std::string
  cycle_progress(const Analysis    &analysis,
                 const unsigned int cycle,
                 const unsigned int maximum_cycles,
                 const double       seconds,
                 const unsigned int cycles_timed,
                 const unsigned int listed = 8);
} // namespace kessel::periodicity

#endif
