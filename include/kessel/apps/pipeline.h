#ifndef KESSEL_APPS_PIPELINE_H
#define KESSEL_APPS_PIPELINE_H

#include <deal.II/base/parameter_handler.h>

#include <ostream>
#include <string>
#include <vector>

namespace kessel::apps
{
  /// Declares `subsection Pipeline`.
  void
  declare_pipeline_parameters(dealii::ParameterHandler &prm);

  /**
   * `kessel pipeline FILE.prm [--initial-condition zero|steady|1d|compare]`:
   * geometry -> mesh -> centreline -> 1D model -> periodic 1D -> map -> 3D
   * run until periodic, for one initial condition or (compare) for zero,
   * steady and 1d in turn on the same mesh; each run in
   * <Output directory>/<condition>/, and <Output directory>/report/ with
   * convergence.csv (initial_condition, cycles_pressure, cycles_flow,
   * wall_time_s), cycles.csv (per condition, cycle and outlet: mean
   * pressure, asymptotic error), stages.csv (wall time per stage),
   * summary.md and PNG plots (contrib/plot_pipeline.py, if python3 with
   * matplotlib is there). `--resume` continues an interrupted pipeline by
   * each start's <condition>/stage.json (pipeline_stages.h): a finished
   * start with intact outputs is taken from its record, an interrupted 3D
   * run continues from its newest checkpoint, an interrupted 1D stage from
   * the 1D run's checkpoint or its finished initial/start.bin.
   */
  int
  pipeline_command(const std::vector<std::string> &arguments,
                   std::ostream                   &log);

  /**
   * `kessel map FILE.prm`: the 1d initial condition of the file's 3D run
   * alone (serial): mesh, centreline, 1D model run until periodic, the map
   * and the mapped fields in <Output directory>/initial/ (map.vtu, the 1D
   * results).
   */
  int
  map_command(const std::vector<std::string> &arguments, std::ostream &log);
} // namespace kessel::apps

#endif
