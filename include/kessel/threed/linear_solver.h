#ifndef KESSEL_THREED_LINEAR_SOLVER_H
#define KESSEL_THREED_LINEAR_SOLVER_H

#include <deal.II/base/parameter_handler.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_block_sparse_matrix.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/trilinos_precondition.h>

#include <memory>
#include <vector>

class Epetra_CrsMatrix;

namespace kessel::threed
{
  /// GMRES settings (prm `subsection Linear solver`).
  struct LinearSolverParameters
  {
    double       tolerance      = 1e-6;
    unsigned int max_iterations = 500;
    unsigned int restart        = 100;
    /// Rebuild the AMG hierarchies at every Newton iteration instead of
    /// once per time step.
    bool every_iteration = false;
    /// Keep the preconditioner of an earlier step while FGMRES needs at most
    /// slower_factor times the iterations per Newton iteration of the step it
    /// was built in, for at most reuse_limit steps (its set-up is a quarter
    /// of a step on small meshes, and the matrix changes little per step).
    bool         when_slower   = true;
    unsigned int reuse_limit   = 10;
    double       slower_factor = 1.5;

    static void
    declare_parameters(dealii::ParameterHandler &prm);
    void
    parse_parameters(dealii::ParameterHandler &prm);
  };

  using BlockMatrix = dealii::TrilinosWrappers::BlockSparseMatrix;
  using BlockVector = dealii::TrilinosWrappers::MPI::BlockVector;
  using Vector      = dealii::TrilinosWrappers::MPI::Vector;

  /**
   * The outlets' coupling vectors v_k = int_{Gamma_k} N n, kept as their
   * locally owned nonzeros: a cap touches few unknowns, so V^T x and V c
   * cost the caps' sizes and one reduction for all outlets, instead of k
   * full-length products with k reductions (which made the operator's cost
   * grow with outlets x unknowns on models with 30+ outlets).
   */
  class CouplingVectors
  {
  public:
    CouplingVectors() = default;
    explicit CouplingVectors(const std::vector<Vector> &vectors);

    unsigned int
    size() const;

    /// V^T x: (v_k . x) for every k, with one MPI reduction.
    std::vector<double>
    dot(const Vector &x) const;

    /// y += V c.
    void
    add(Vector &y, const std::vector<double> &c) const;

    /// The full vector v_k (for Z = Â^{-1} V).
    const Vector &
    vector(const unsigned int k) const;

  private:
    std::vector<Vector>                    full;
    std::vector<std::vector<unsigned int>> positions;
    std::vector<std::vector<double>>       values;
  };

  /**
   * The Newton matrix of the velocity-pressure system, [A G; D C], plus the
   * rank-k term V S V^T of the implicitly coupled caps on the velocity block
   * (v_k = int_{Gamma_k} N n, S = dP/dQ: diagonal for outlets with their own
   * models, full where one 0D network couples several caps). The term is
   * applied in the product, never assembled: a dense coupling of all cap
   * nodes would fill the matrix.
   */
  class SystemOperator
  {
  public:
    SystemOperator(const BlockMatrix                &matrix,
                   const CouplingVectors            &vectors,
                   const dealii::FullMatrix<double> &scales);
    void
    vmult(BlockVector &dst, const BlockVector &src) const;

  private:
    const BlockMatrix                &matrix;
    const CouplingVectors            &vectors;
    const dealii::FullMatrix<double> &scales;
  };

  /**
   * Block upper-triangular preconditioner [Â G; 0 Ŝ]^{-1}: Â^{-1} one ML AMG
   * cycle on the velocity block (NSSA settings for the convective operator,
   * the three constant modes), Ŝ^{-1} one AMG cycle on the SIMPLE Schur
   * complement C - D diag(A)^{-1} G. The caps' rank-k term enters Â
   * exactly through the Woodbury identity
   * (Â + V S V^T)^{-1} = Â^{-1} - Z (I + S V^T Z)^{-1} S V^T Â^{-1},
   * Z = Â^{-1} V, so the iteration count does not grow with the outlet
   * resistances (Esmaily-Moghadam et al. 2013).
   */
  class BlockPreconditioner
  {
  public:
    BlockPreconditioner();
    ~BlockPreconditioner();

    /// Builds both AMG hierarchies and Z for the coupling vectors.
    void
    initialize(const BlockMatrix                    &matrix,
               const std::vector<std::vector<bool>> &velocity_modes,
               const CouplingVectors                &vectors);

    /// Sets the k x k matrix S = dP/dQ of the rank-k term (cheap: k x k).
    void
    set_scales(const dealii::FullMatrix<double> &scales);

    void
    vmult(BlockVector &dst, const BlockVector &src) const;

    bool
    initialized() const;

    /// A preconditioner built with the continuity rows scaled by s_built,
    /// applied to a system scaled by s: its Schur complement approximation
    /// scales with s, so the pressure part is multiplied by s_built / s.
    void
    set_pressure_factor(const double factor);

  private:
    const BlockMatrix                        *matrix          = nullptr;
    double                                    pressure_factor = 1.;
    dealii::TrilinosWrappers::PreconditionAMG velocity_amg, schur_amg;
    std::unique_ptr<Epetra_CrsMatrix>         schur;
    const CouplingVectors                    *vectors = nullptr;
    std::vector<Vector>                       z;
    dealii::FullMatrix<double>                vtz;
    dealii::FullMatrix<double>                woodbury;
    /// The outlets' rank-k term of the Schur complement: U, L, T =
    /// S_s^{-1} U, V^T diag(A)^{-1} V, L^T T and the k x k Woodbury factor.
    std::vector<Vector>        schur_u, schur_l, schur_t;
    dealii::FullMatrix<double> vdv, ltt, schur_woodbury;
    dealii::FullMatrix<double> scales;
    mutable Vector             tmp;
  };

  /// Solves J x = b by FGMRES; returns the iterations (throws on failure).
  unsigned int
  solve_linear_system(const SystemOperator         &op,
                      const BlockPreconditioner    &preconditioner,
                      BlockVector                  &x,
                      const BlockVector            &b,
                      const LinearSolverParameters &parameters);
} // namespace kessel::threed

#endif
