#ifndef KESSEL_APPS_ONED_RUN_H
#define KESSEL_APPS_ONED_RUN_H

#include <ostream>
#include <string>

namespace kessel::apps
{
  /**
   * `kessel run MODEL.in [--until-periodic [TOL]] [--max-cycles N]
   * [--output DIR]`: an svOneDSolver input, with svOneDSolver's text output
   * and Kessel's outlet history in DIR (default: the working directory).
   */
  int
  run_svoned(const std::string &input,
             const std::string &output_directory,
             const double       until_periodic_tolerance,
             const unsigned int maximum_cycles,
             const bool         write_vtu,
             std::ostream      &log);
} // namespace kessel::apps

#endif
