#include <deal.II/base/mpi.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>

#include <kessel/threed/linear_solver.h>

#include <EpetraExt_MatrixMatrix.h>
#include <Epetra_CrsMatrix.h>

#include <cmath>

namespace kessel::threed
{
  void
  LinearSolverParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Linear solver");
    prm.declare_entry("Tolerance",
                      "0",
                      dealii::Patterns::Double(0., 1.),
                      "FGMRES stops when the residual is this fraction of "
                      "the right-hand side (dimensionless; 0: the Newton "
                      "iteration's Relative residual tolerance, since a "
                      "linear solve more accurate than the Newton step "
                      "needs buys nothing).");
    prm.declare_entry("Maximum iterations",
                      "500",
                      dealii::Patterns::Integer(1),
                      "FGMRES iterations before the solve counts as failed.");
    prm.declare_entry("Restart",
                      "100",
                      dealii::Patterns::Integer(2),
                      "Krylov vectors kept before FGMRES restarts.");
    prm.declare_entry(
      "Rebuild preconditioner",
      "when slower",
      dealii::Patterns::Selection("every step|every iteration|when slower"),
      "When the AMG hierarchies and the Schur complement approximation are "
      "rebuilt: once per time step (reused by its Newton iterations), at "
      "every Newton iteration, or when slower: kept over time steps until "
      "FGMRES needs more than Slower factor times the iterations per Newton "
      "iteration of the step they were built in, for at most Reuse limit "
      "steps, and rebuilt after a failed step or a change of the step "
      "length. A checkpoint holds what the kept one was built from, so that "
      "a resumed run repeats the uninterrupted one.");
    prm.declare_entry("Reuse limit",
                      "10",
                      dealii::Patterns::Integer(1),
                      "With when slower: the most time steps one "
                      "preconditioner serves (dimensionless).");
    prm.declare_entry("Slower factor",
                      "1.5",
                      dealii::Patterns::Double(1.),
                      "With when slower: the growth of the FGMRES iterations "
                      "per Newton iteration that rebuilds the preconditioner "
                      "(dimensionless).");
    prm.leave_subsection();
  }



  void
  LinearSolverParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Linear solver");
    tolerance       = prm.get_double("Tolerance");
    max_iterations  = prm.get_integer("Maximum iterations");
    restart         = prm.get_integer("Restart");
    every_iteration = prm.get("Rebuild preconditioner") == "every iteration";
    when_slower     = prm.get("Rebuild preconditioner") == "when slower";
    reuse_limit     = prm.get_integer("Reuse limit");
    slower_factor   = prm.get_double("Slower factor");
    prm.leave_subsection();
  }



  CouplingVectors::CouplingVectors(const std::vector<Vector> &vectors)
    : full(vectors)
    , positions(vectors.size())
    , values(vectors.size())
  {
    for (unsigned int k = 0; k < vectors.size(); ++k)
      {
        // Local position = index within the owned set (Trilinos stores the
        // owned elements in that order).
        const dealii::IndexSet &owned = vectors[k].locally_owned_elements();
        const auto             *x     = vectors[k].begin();
        for (unsigned int i = 0; i < owned.n_elements(); ++i)
          if (x[i] != 0.)
            {
              positions[k].push_back(i);
              values[k].push_back(x[i]);
            }
      }
  }



  unsigned int
  CouplingVectors::size() const
  {
    return full.size();
  }



  std::vector<double>
  CouplingVectors::dot(const Vector &x) const
  {
    std::vector<double> local(full.size(), 0.);
    const auto         *data = x.begin();
    for (unsigned int k = 0; k < full.size(); ++k)
      for (std::size_t j = 0; j < positions[k].size(); ++j)
        local[k] += values[k][j] * data[positions[k][j]];
    std::vector<double> global(local.size(), 0.);
    if (!local.empty())
      MPI_Allreduce(local.data(),
                    global.data(),
                    local.size(),
                    MPI_DOUBLE,
                    MPI_SUM,
                    x.get_mpi_communicator());
    return global;
  }



  void
  CouplingVectors::add(Vector &y, const std::vector<double> &c) const
  {
    auto *data = y.begin();
    for (unsigned int k = 0; k < full.size(); ++k)
      if (c[k] != 0.)
        for (std::size_t j = 0; j < positions[k].size(); ++j)
          data[positions[k][j]] += c[k] * values[k][j];
  }



  const Vector &
  CouplingVectors::vector(const unsigned int k) const
  {
    return full[k];
  }



  SystemOperator::SystemOperator(const BlockMatrix                &matrix,
                                 const CouplingVectors            &vectors,
                                 const dealii::FullMatrix<double> &scales)
    : matrix(matrix)
    , vectors(vectors)
    , scales(scales)
  {}



  void
  SystemOperator::vmult(BlockVector &dst, const BlockVector &src) const
  {
    matrix.vmult(dst, src);
    if (vectors.size() == 0)
      return;
    const std::vector<double> c = vectors.dot(src.block(0));
    std::vector<double>       sc(c.size(), 0.);
    for (unsigned int i = 0; i < c.size(); ++i)
      for (unsigned int j = 0; j < c.size(); ++j)
        sc[i] += scales(i, j) * c[j];
    vectors.add(dst.block(0), sc);
  }



  namespace
  {
    /// The local part of x . y (no reduction).
    double
    local_dot(const Vector &x, const Vector &y)
    {
      const double *a = x.begin(), *b = y.begin();
      double        s = 0.;
      for (unsigned int i = 0; i < x.locally_owned_size(); ++i)
        s += a[i] * b[i];
      return s;
    }

    /// (I + S X)^{-1} S: the k x k core of a Woodbury correction of a
    /// rank-k term V S V^T, X = V^T B^{-1} V.
    dealii::FullMatrix<double>
    woodbury_core(const dealii::FullMatrix<double> &scales,
                  const dealii::FullMatrix<double> &x)
    {
      const unsigned int         k = scales.m();
      dealii::FullMatrix<double> m(k, k), core(k, k);
      scales.mmult(m, x);
      for (unsigned int i = 0; i < k; ++i)
        m(i, i) += 1.;
      m.gauss_jordan();
      m.mmult(core, scales);
      return core;
    }

    /// A pressure vector of the matrix's layout.
    Vector
    schur_amg_layout(const BlockMatrix &matrix)
    {
      return Vector(matrix.block(1, 1).locally_owned_range_indices(),
                    matrix.get_mpi_communicator());
    }
  } // namespace



  BlockPreconditioner::BlockPreconditioner()  = default;
  BlockPreconditioner::~BlockPreconditioner() = default;



  void
  BlockPreconditioner::initialize(
    const BlockMatrix                    &matrix,
    const std::vector<std::vector<bool>> &velocity_modes,
    const CouplingVectors                &coupling_vectors)
  {
    this->matrix    = &matrix;
    pressure_factor = 1.;
    {
      dealii::TrilinosWrappers::PreconditionAMG::AdditionalData data;
      data.elliptic              = false;
      data.higher_order_elements = false;
      data.smoother_sweeps       = 2;
      data.aggregation_threshold = 0.02;
      data.constant_modes        = velocity_modes;
      data.smoother_type         = "symmetric Gauss-Seidel";
      velocity_amg.initialize(matrix.block(0, 0), data);
    }
    {
      // SIMPLE: S = C - D diag(A)^{-1} G, as C + D diag(-1/A_ii) G. (The
      // absolute row sums of A, SIMPLEC, took more iterations.)
      const auto &a = matrix.block(0, 0);
      Vector      inverse_diagonal(a.locally_owned_domain_indices(),
                              matrix.get_mpi_communicator());
      for (const auto i : inverse_diagonal.locally_owned_elements())
        inverse_diagonal(i) = -1. / a.diag_element(i);
      inverse_diagonal.compress(dealii::VectorOperation::insert);
      dealii::TrilinosWrappers::SparseMatrix product;
      matrix.block(1, 0).mmult(product, matrix.block(0, 1), inverse_diagonal);
      Epetra_CrsMatrix *sum = nullptr;
      const int         error =
        EpetraExt::MatrixMatrix::Add(product.trilinos_matrix(),
                                     false,
                                     1.,
                                     matrix.block(1, 1).trilinos_matrix(),
                                     false,
                                     1.,
                                     sum);
      AssertThrow(error == 0, dealii::ExcTrilinosError(error));
      sum->FillComplete(matrix.block(1, 1).trilinos_matrix().DomainMap(),
                        matrix.block(1, 1).trilinos_matrix().RangeMap());
      schur.reset(sum);
      dealii::TrilinosWrappers::PreconditionAMG::AdditionalData data;
      data.elliptic              = true;
      data.smoother_sweeps       = 2;
      data.aggregation_threshold = 0.02;
      schur_amg.initialize(*schur, data);
    }
    vectors = &coupling_vectors;
    tmp.reinit(matrix.block(0, 0).locally_owned_range_indices(),
               matrix.get_mpi_communicator());
    const unsigned int k = coupling_vectors.size();
    z.resize(k);
    vtz.reinit(k, k);
    for (unsigned int j = 0; j < k; ++j)
      {
        z[j].reinit(tmp);
        velocity_amg.vmult(z[j], coupling_vectors.vector(j));
        const std::vector<double> column = coupling_vectors.dot(z[j]);
        for (unsigned int i = 0; i < k; ++i)
          vtz(i, j) = column[i];
      }
    // The outlets in the Schur complement: with Â = diag(A) the SIMPLE
    // complement of A + V S V^T is S_s + U M L^T (Woodbury), U = D Â^{-1} V,
    // L = G^T Â^{-1} V, M = (I + S V^T Â^{-1} V)^{-1} S: a rank-k term that
    // the AMG of S_s does not see and that grows with the resistances.
    const Vector pressure_layout = schur_amg_layout(matrix);
    schur_u.assign(k, pressure_layout);
    schur_l.assign(k, pressure_layout);
    schur_t.assign(k, pressure_layout);
    vdv.reinit(k, k);
    ltt.reinit(k, k);
    {
      const auto &a = matrix.block(0, 0);
      Vector      zd(tmp);
      for (unsigned int j = 0; j < k; ++j)
        {
          zd = coupling_vectors.vector(j);
          for (const auto i : zd.locally_owned_elements())
            zd(i) /= a.diag_element(i);
          zd.compress(dealii::VectorOperation::insert);
          matrix.block(1, 0).vmult(schur_u[j], zd);
          matrix.block(0, 1).Tvmult(schur_l[j], zd);
          schur_amg.vmult(schur_t[j], schur_u[j]);
          const std::vector<double> column = coupling_vectors.dot(zd);
          for (unsigned int i = 0; i < k; ++i)
            vdv(i, j) = column[i];
        }
      for (unsigned int i = 0; i < k; ++i)
        for (unsigned int j = 0; j < k; ++j)
          ltt(i, j) = schur_l[i] * schur_t[j];
    }
    set_scales(dealii::FullMatrix<double>(k, k));
  }



  void
  BlockPreconditioner::set_scales(const dealii::FullMatrix<double> &s)
  {
    scales               = s;
    const unsigned int k = scales.m();
    woodbury.reinit(k, k);
    if (k == 0)
      return;
    // (I + S V^T Z)^{-1} S
    woodbury = woodbury_core(scales, vtz);
    // The Schur complement's term: M = (I + S V^T Â^{-1} V)^{-1} S, then
    // (S_s + U M L^T)^{-1} = S_s^{-1} - T (I + M L^T T)^{-1} M L^T S_s^{-1},
    // T = S_s^{-1} U.
    const dealii::FullMatrix<double> ms = woodbury_core(scales, vdv);
    dealii::FullMatrix<double>       n(k, k);
    ms.mmult(n, ltt);
    for (unsigned int i = 0; i < k; ++i)
      n(i, i) += 1.;
    n.gauss_jordan();
    schur_woodbury.reinit(k, k);
    n.mmult(schur_woodbury, ms);
  }



  bool
  BlockPreconditioner::initialized() const
  {
    return matrix != nullptr;
  }



  void
  BlockPreconditioner::set_pressure_factor(const double factor)
  {
    pressure_factor = factor;
  }



  void
  BlockPreconditioner::vmult(BlockVector &dst, const BlockVector &src) const
  {
    schur_amg.vmult(dst.block(1), src.block(1));
    const unsigned int n_outlets = schur_t.size();
    if (n_outlets > 0)
      {
        std::vector<double> c(n_outlets), local(n_outlets, 0.);
        for (unsigned int i = 0; i < n_outlets; ++i)
          local[i] = local_dot(schur_l[i], dst.block(1));
        MPI_Allreduce(local.data(),
                      c.data(),
                      n_outlets,
                      MPI_DOUBLE,
                      MPI_SUM,
                      dst.block(1).get_mpi_communicator());
        for (unsigned int i = 0; i < n_outlets; ++i)
          {
            double d = 0.;
            for (unsigned int j = 0; j < n_outlets; ++j)
              d += schur_woodbury(i, j) * c[j];
            if (d != 0.)
              dst.block(1).add(-d, schur_t[i]);
          }
      }
    if (pressure_factor != 1.)
      dst.block(1) *= pressure_factor;
    matrix->block(0, 1).vmult(tmp, dst.block(1));
    tmp.sadd(-1., 1., src.block(0));
    velocity_amg.vmult(dst.block(0), tmp);
    const unsigned int k = scales.m();
    if (k == 0)
      return;
    const std::vector<double> c = vectors->dot(dst.block(0));
    std::vector<double>       d(k, 0.);
    for (unsigned int i = 0; i < k; ++i)
      for (unsigned int j = 0; j < k; ++j)
        d[i] += woodbury(i, j) * c[j];
    for (unsigned int i = 0; i < k; ++i)
      if (d[i] != 0.)
        dst.block(0).add(-d[i], z[i]);
  }



  unsigned int
  solve_linear_system(const SystemOperator         &op,
                      const BlockPreconditioner    &preconditioner,
                      BlockVector                  &x,
                      const BlockVector            &b,
                      const LinearSolverParameters &parameters)
  {
    dealii::SolverControl             control(parameters.max_iterations,
                                  parameters.tolerance * b.l2_norm(),
                                  false,
                                  false);
    dealii::SolverFGMRES<BlockVector> solver(
      control,
      dealii::SolverFGMRES<BlockVector>::AdditionalData(parameters.restart));
    x = 0.;
    solver.solve(op, x, b, preconditioner);
    return control.last_step();
  }
} // namespace kessel::threed
