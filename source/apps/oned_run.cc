#include <kessel/apps/oned_run.h>
#include <kessel/oned/simulation.h>
#include <kessel/oned/svoned_reader.h>

namespace kessel::apps
{
  int
  run_svoned(const std::string &input,
             const std::string &output_directory,
             const double       until_periodic_tolerance,
             const unsigned int maximum_cycles,
             const bool         write_vtu,
             std::ostream      &log,
             const bool         resume,
             const double       checkpoint_minutes)
  {
    const auto       model = oned::read_svoned(input);
    oned::RunOptions options;
    options.until_periodic_tolerance = until_periodic_tolerance;
    options.maximum_cycles           = maximum_cycles;
    options.write_vtu                = write_vtu;
    options.checkpoints              = true;
    options.checkpoint_minutes       = checkpoint_minutes;
    options.resume                   = resume;
    options.output_directory =
      output_directory.empty() ? "." : output_directory;
    oned::run(model, options, log);
    return 0;
  }
} // namespace kessel::apps
