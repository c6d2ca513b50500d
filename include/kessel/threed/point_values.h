#ifndef KESSEL_THREED_POINT_VALUES_H
#define KESSEL_THREED_POINT_VALUES_H

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>

#include <memory>
#include <vector>

namespace kessel::threed
{
  /**
   * Values of a distributed 4-component finite-element field (velocity,
   * pressure) at arbitrary points. An R-tree of the bounding boxes of the
   * locally owned cells is built once; each rank evaluates the points in
   * its cells, the lowest rank that holds a point answers for it. deal.II
   * 9.4's RemotePointEvaluation spends ~15 ms per point on tetrahedral
   * meshes (its vertex-to-cell search), which made section quadratures
   * the slowest part of the 3D tests.
   */
  class PointValues
  {
  public:
    PointValues(const dealii::Mapping<3>    &mapping,
                const dealii::DoFHandler<3> &dof);
    ~PointValues();

    /// Collective: every rank passes its own points and gets their values
    /// (zero for points outside the mesh, and false in @p inside if
    /// given). @p field must be ghosted.
    std::vector<dealii::Tensor<1, 4>>
    evaluate(const std::vector<dealii::Point<3>>              &points,
             const dealii::TrilinosWrappers::MPI::BlockVector &field,
             std::vector<bool> *inside = nullptr) const;

  private:
    struct Index;
    const dealii::Mapping<3>    &mapping;
    const dealii::DoFHandler<3> &dof;
    std::unique_ptr<Index>       index;
  };
} // namespace kessel::threed

#endif
