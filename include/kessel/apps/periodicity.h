#ifndef KESSEL_APPS_PERIODICITY_H
#define KESSEL_APPS_PERIODICITY_H

#include <kessel/periodicity/analysis.h>

#include <ostream>
#include <string>
#include <vector>

namespace kessel::apps
{
  /**
   * `kessel periodicity RESULTS.csv BC.json [--tolerance 0.01]
   * [--output DIR] [--plot] [--start T0]`: the periodicity analysis of
   * outlet histories. Returns the exit code (0 also when not periodic: the
   * verdict is a result, not an error).
   */
  int
  periodicity_command(const std::vector<std::string> &arguments,
                      std::ostream                   &log);

} // namespace kessel::apps

#endif
