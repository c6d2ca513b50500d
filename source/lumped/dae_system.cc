#include <kessel/lumped/dae_system.h>

namespace kessel::lumped
{
  void
  DAESystem::begin_step(const StepInfo &)
  {}



  void
  DAESystem::end_step(const State &, const double)
  {}
} // namespace kessel::lumped
