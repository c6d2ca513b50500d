#include <deal.II/base/exceptions.h>

#include <kessel/base/sparse_direct.h>

#include <klu.h>

#include <algorithm>
#include <numeric>

namespace kessel::base
{
  namespace
  {
    constexpr std::size_t skipped = static_cast<std::size_t>(-1);
  }



  struct SparseDirectKLU::Data
  {
    klu_common    common;
    klu_symbolic *symbolic = nullptr;
    klu_numeric  *numeric  = nullptr;
    // The matrix in compressed-column form with sorted row indices, and for
    // every entry of deal.II's value array its place in Ax.
    std::vector<int>                      Ap, Ai;
    std::vector<double>                   Ax;
    std::vector<std::size_t>              place;
    const dealii::SparsityPattern        *pattern   = nullptr;
    const dealii::DynamicSparsityPattern *structure = nullptr;

    ~Data()
    {
      if (numeric != nullptr)
        klu_free_numeric(&numeric, &common);
      if (symbolic != nullptr)
        klu_free_symbolic(&symbolic, &common);
    }
  };



  SparseDirectKLU::SparseDirectKLU()
    : data(std::make_unique<Data>())
  {
    klu_defaults(&data->common);
  }



  SparseDirectKLU::~SparseDirectKLU() = default;



  void
  SparseDirectKLU::set_structure(
    const dealii::DynamicSparsityPattern &structure)
  {
    data->structure = &structure;
    data->pattern   = nullptr;
  }



  void
  SparseDirectKLU::factorize(const dealii::SparseMatrix<double> &matrix)
  {
    Data       &d       = *data;
    const auto &pattern = matrix.get_sparsity_pattern();
    const int   n       = static_cast<int>(matrix.m());
    AssertThrow(matrix.m() == matrix.n(),
                dealii::ExcMessage("KLU needs a square matrix."));

    if (d.pattern != &pattern || d.symbolic == nullptr)
      {
        // Compressed columns from deal.II's rows: entry (i, j) goes to
        // column j, rows ascending within a column. deal.II stores the
        // diagonal of a square pattern even where the matrix has no entry;
        // such entries are left out (unless @p structure holds them), since
        // KLU's transversal would otherwise pivot on stored zeros and fill
        // the factors almost densely.
        auto keep = [&](const unsigned int i, const unsigned int j) {
          return i != j || d.structure == nullptr || d.structure->exists(i, j);
        };
        d.Ap.assign(n + 1, 0);
        for (int i = 0; i < n; ++i)
          for (auto it = pattern.begin(i); it != pattern.end(i); ++it)
            if (keep(i, it->column()))
              ++d.Ap[it->column() + 1];
        std::partial_sum(d.Ap.begin(), d.Ap.end(), d.Ap.begin());
        std::vector<int> next(d.Ap.begin(), d.Ap.end() - 1);
        d.Ai.resize(d.Ap[n]);
        d.Ax.resize(d.Ap[n]);
        d.place.resize(pattern.n_nonzero_elements());
        std::size_t k = 0;
        for (int i = 0; i < n; ++i)
          for (auto it = pattern.begin(i); it != pattern.end(i); ++it, ++k)
            if (keep(i, it->column()))
              {
                const int p = next[it->column()]++;
                d.Ai[p]     = i;
                d.place[k]  = p;
              }
            else
              d.place[k] = skipped;
        if (d.numeric != nullptr)
          klu_free_numeric(&d.numeric, &d.common);
        if (d.symbolic != nullptr)
          klu_free_symbolic(&d.symbolic, &d.common);
        d.symbolic = klu_analyze(n, d.Ap.data(), d.Ai.data(), &d.common);
        AssertThrow(d.symbolic != nullptr,
                    dealii::ExcMessage("KLU could not analyse the matrix "
                                       "pattern (status " +
                                       std::to_string(d.common.status) + ")."));
        d.pattern = &pattern;
      }

    // Values in deal.II's storage order, which is the pattern's order.
    std::size_t k = 0;
    for (int i = 0; i < n; ++i)
      for (auto it = matrix.begin(i); it != matrix.end(i); ++it, ++k)
        if (d.place[k] != skipped)
          d.Ax[d.place[k]] = it->value();

    if (d.numeric != nullptr)
      klu_free_numeric(&d.numeric, &d.common);
    d.numeric =
      klu_factor(d.Ap.data(), d.Ai.data(), d.Ax.data(), d.symbolic, &d.common);
    AssertThrow(d.numeric != nullptr && d.common.status == KLU_OK,
                dealii::ExcMessage(
                  "The 0D system matrix is singular: some part of the network "
                  "has no path to a pressure (check for vessels or junctions "
                  "joined only to flow conditions)."));
  }



  void
  SparseDirectKLU::solve(dealii::Vector<double> &rhs_and_solution) const
  {
    Data &d = *data;
    Assert(d.numeric != nullptr, dealii::ExcMessage("factorize() first."));
    klu_solve(d.symbolic,
              d.numeric,
              static_cast<int>(rhs_and_solution.size()),
              1,
              rhs_and_solution.data(),
              &d.common);
  }
} // namespace kessel::base
