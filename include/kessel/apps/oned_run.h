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
   * Checkpoints there whenever @p checkpoint_minutes of wall time have
   * passed (and, running until periodic, at the end of every cycle);
   * @p resume continues from the newest one in DIR.
   */
  int
  run_svoned(const std::string &input,
             const std::string &output_directory,
             const double       until_periodic_tolerance,
             const unsigned int maximum_cycles,
             const bool         write_vtu,
             std::ostream      &log,
             const bool         resume             = false,
             const double       checkpoint_minutes = 30.);
} // namespace kessel::apps

#endif
