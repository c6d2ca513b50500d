#ifndef KESSEL_APPS_THREED_CHECKPOINT_H
#define KESSEL_APPS_THREED_CHECKPOINT_H

#include <kessel/threed/navier_stokes.h>

#include <boost/serialization/map.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>

#include <fstream>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace kessel::apps
{
  /**
   * Everything a 3D run needs to continue where it stopped, independent of
   * the number of ranks: the solver's state (by vertex of the serial mesh),
   * each outlet model's internal state by cap name (a closed loop's
   * network under closed_loop_key), every row written to
   * outlets.csv so far (the periodicity monitor and the last-cycle table
   * are rebuilt from it), and the surrogate-Newton step's cycle-start
   * capacitor pressures.
   */
  /// The key of a closed loop's 0D network among the outlet states (not
  /// a cap name: those have no spaces).
  inline const std::string closed_loop_key = "closed loop network";

  struct ThreeDCheckpoint
  {
    threed::NavierStokes::State        solver;
    std::map<std::string, std::string> outlets;
    std::vector<std::vector<double>>   history;
    std::vector<double>                cycle_start;
    unsigned int                       n_ranks = 1;

    template <class Archive>
    void
    serialize(Archive &archive, const unsigned int)
    {
      archive &solver &outlets &history &cycle_start &n_ranks;
    }
  };

  /**
   * Writes @p checkpoint to @p directory/checkpoint-<step>.bin under a
   * temporary name, renamed when complete (a crash while writing leaves the
   * previous checkpoints intact), then removes all but the newest @p keep.
   * Returns the file name. Rank 0 only.
   */
  std::string
  write_checkpoint(const std::string      &directory,
                   const ThreeDCheckpoint &checkpoint,
                   const unsigned int      keep);

  /**
   * Opens @p filename, the log of every time step (steps.csv: step, time,
   * dt, substeps, Newton and GMRES iterations, failed attempts, wall
   * time), keeping the rows of steps up to @p last_step that an
   * interrupted run wrote (0 for a new run). Rank 0 only.
   */
  std::ofstream
  open_step_log(const std::string &filename, const unsigned int last_step);

  /**
   * The newest checkpoint in @p directory that reads back completely (an
   * unreadable one is reported on @p log and the next older one tried);
   * its file name in @p file and its serialised form in @p data (for
   * broadcasting to the other ranks). Throws if there is none. Rank 0 only.
   */
  ThreeDCheckpoint
  read_latest_checkpoint(const std::string &directory,
                         std::string       &file,
                         std::string       &data,
                         std::ostream      &log);
} // namespace kessel::apps

#endif
