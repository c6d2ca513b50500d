#include <kessel/lumped/dae_system.h>

namespace kessel::lumped
{
  void
  DAESystem::begin_step(const StepInfo &)
  {}



  void
  DAESystem::end_step(const State &, const double)
  {}



  bool
  DAESystem::reference_iteration() const
  {
    return false;
  }



  void
  DAESystem::post_solve(dealii::Vector<double> &) const
  {}



  const dealii::SparsityPattern &
  DAESystem::sparsity_pattern() const
  {
    return matrix_pattern;
  }



  const dealii::DynamicSparsityPattern &
  DAESystem::structure() const
  {
    return matrix_structure;
  }



  void
  DAESystem::finalize_structure()
  {
    matrix_pattern.copy_from(matrix_structure);
  }
} // namespace kessel::lumped
