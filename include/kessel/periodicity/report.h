#ifndef KESSEL_PERIODICITY_REPORT_H
#define KESSEL_PERIODICITY_REPORT_H

#include <kessel/periodicity/analysis.h>

#include <ostream>
#include <string>

namespace kessel::periodicity
{
  /// @p x with @p digits significant digits; empty for NaN (a CSV blank).
  std::string
  format_number(const double x, const int digits = 10);

  /// Writes the per-outlet, per-cycle table (periodicity.csv).
  void
  write_periodicity_csv(const Analysis &analysis, std::ostream &out);

  /// Prints the readable table and the one-line verdict.
  void
  print_periodicity_report(const Analysis &analysis, std::ostream &out);
} // namespace kessel::periodicity

#endif
