#ifndef KESSEL_BASE_SPARSE_DIRECT_H
#define KESSEL_BASE_SPARSE_DIRECT_H

#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <vector>

namespace kessel::base
{
  /**
   * A sparse direct solver for the small, very sparse, unsymmetric systems of
   * 0D networks: SuiteSparse's KLU (the LU for circuit matrices, Davis &
   * Palamadai Natarajan 2010; part of the SuiteSparse that deal.II depends
   * on). The ordering is computed once for the sparsity pattern; each
   * factorize() is numeric only and each solve() is two triangular solves.
   * deal.II's SparseDirectUMFPACK redoes the symbolic analysis on every
   * factorisation and refines every solution iteratively, which made the
   * 215-vessel VMR network 20 times slower than svZeroDSolver.
   */
  class SparseDirectKLU
  {
  public:
    SparseDirectKLU();
    ~SparseDirectKLU();
    SparseDirectKLU(const SparseDirectKLU &) = delete;
    SparseDirectKLU &
    operator=(const SparseDirectKLU &) = delete;

    /**
     * The entries the matrix really has. Optional: without it, every
     * stored entry counts, including the diagonal entries deal.II stores
     * for every square pattern.
     */
    void
    set_structure(const dealii::DynamicSparsityPattern &structure);

    /// Factorises @p matrix; the pattern must stay the same between calls.
    /// Throws if the matrix is singular.
    void
    factorize(const dealii::SparseMatrix<double> &matrix);

    /// Overwrites @p rhs_and_solution with A^{-1} rhs.
    void
    solve(dealii::Vector<double> &rhs_and_solution) const;

  private:
    struct Data;
    std::unique_ptr<Data> data;
  };
} // namespace kessel::base

#endif
