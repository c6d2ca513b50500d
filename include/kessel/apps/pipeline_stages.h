#ifndef KESSEL_APPS_PIPELINE_STAGES_H
#define KESSEL_APPS_PIPELINE_STAGES_H

#include <kessel/apps/threed_run.h>

#include <map>
#include <optional>
#include <string>

namespace kessel::apps
{
  /**
   * What `kessel pipeline` knows of one start (one initial condition) in
   * <Output directory>/<start>/stage.json: written when the start begins
   * (state running) and when it ends (state done, with its statistics and a
   * fingerprint of each output), so that `--resume` can tell a finished
   * start from an interrupted one, and a finished one whose outputs were
   * changed or lost since from an intact one.
   */
  struct StageRecord
  {
    std::string condition;
    /// Fingerprint of the start's complete parameter set.
    std::string parameters;
    bool        done = false;
    /// Wall time of the whole start (s) and what its 3D run reported.
    double                wall = 0.;
    ThreeDRun::Statistics statistics;
    /// Output file name (in the start's directory) -> file_fingerprint().
    std::map<std::string, std::string> outputs;
  };

  /// The outputs of a finished start whose fingerprints the record keeps.
  const std::vector<std::string> &
  stage_output_files();

  /// Writes @p record to @p directory/stage.json (atomically); a finished
  /// one with the fingerprints of the outputs as they are now.
  void
  write_stage_record(const std::string &directory, StageRecord record);

  /// The record of @p directory; none (and why in @p reason) if it is
  /// missing or cannot be read.
  std::optional<StageRecord>
  read_stage_record(const std::string &directory, std::string &reason);

  /// Empty if every output of the finished @p record is as it was written;
  /// otherwise which is missing or changed.
  std::string
  changed_stage_outputs(const std::string &directory,
                        const StageRecord &record);

  /// The lines of @p parameter_text (a ShortPRM print) that a 3D mesh is
  /// made from: the sections `Built-in model`, `Meshing` and
  /// `Navier-Stokes / Mesh` (the key of the pipeline's kept mesh, so that a
  /// change of the time step does not mesh again).
  std::string
  mesh_parameter_text(const std::string &parameter_text);
} // namespace kessel::apps

#endif
