// A linear 0D network seen from its inlet as a LinearOutlet.
#include <deal.II/base/exceptions.h>
#include <deal.II/lac/lapack_full_matrix.h>

#include <kessel/lumped/boundary_conditions.h>
#include <kessel/lumped/linear_network.h>
#include <kessel/lumped/svzerod_reader.h>

#include <algorithm>
#include <cmath>

namespace kessel::lumped
{
  namespace
  {
    using Matrix = dealii::FullMatrix<double>;
    using Vector = dealii::Vector<double>;

    /// The network's residual at (y, ydot, t) with the inlet's own table
    /// removed from its row (the inlet flow is an input, B Q).
    Vector
    residual(const Network     &network,
             const unsigned int inlet_row,
             const double       time,
             const Vector      &y,
             const Vector      &ydot,
             const double       inlet_flow_table)
    {
      Vector r(network.n_unknowns());
      network.assemble(time, y, ydot, r, nullptr, 0., 0.);
      r[inlet_row] += inlet_flow_table;
      return r;
    }

    /// coefficient_y dR/dy + coefficient_ydot dR/dydot at y = 0 as a full
    /// matrix.
    Matrix
    jacobian(const Network &network,
             const double   time,
             const double   coefficient_y,
             const double   coefficient_ydot)
    {
      const unsigned int           n = network.n_unknowns();
      dealii::SparseMatrix<double> J(network.sparsity_pattern());
      Vector                       zero(n), r(n);
      network.assemble(
        time, zero, zero, r, &J, coefficient_y, coefficient_ydot);
      Matrix full(n, n);
      for (auto entry = J.begin(); entry != J.end(); ++entry)
        full(entry->row(), entry->column()) = entry->value();
      return full;
    }

    double
    norm(const Matrix &A)
    {
      double s = 0.;
      for (unsigned int i = 0; i < A.m(); ++i)
        for (unsigned int j = 0; j < A.n(); ++j)
          s += A(i, j) * A(i, j);
      return std::sqrt(s);
    }

    /// Columns [first, last) of @p A.
    Matrix
    columns(const Matrix &A, const unsigned int first, const unsigned int last)
    {
      Matrix B(A.m(), last - first);
      for (unsigned int i = 0; i < A.m(); ++i)
        for (unsigned int j = first; j < last; ++j)
          B(i, j - first) = A(i, j);
      return B;
    }

    Matrix
    product(const Matrix &A, const Matrix &B)
    {
      Matrix C(A.m(), B.n());
      if (A.m() > 0 && A.n() > 0 && B.n() > 0)
        A.mmult(C, B);
      return C;
    }

    Matrix
    transpose_product(const Matrix &A, const Matrix &B)
    {
      Matrix C(A.n(), B.n());
      if (A.m() > 0 && A.n() > 0 && B.n() > 0)
        A.Tmmult(C, B);
      return C;
    }

    /// The inverse of a small square matrix; throws with @p what if it is
    /// singular to round-off.
    Matrix
    inverse(const Matrix &A, const std::string &what)
    {
      Matrix inv(A.m(), A.n());
      if (A.m() == 0)
        return inv;
      dealii::LAPACKFullMatrix<double> L(A.m(), A.n());
      L = A;
      L.compute_svd();
      AssertThrow(L.singular_value(A.m() - 1) > 1e-13 * L.singular_value(0),
                  dealii::ExcMessage(what));
      L = A;
      L.invert();
      for (unsigned int i = 0; i < A.m(); ++i)
        for (unsigned int j = 0; j < A.n(); ++j)
          inv(i, j) = L(i, j);
      return inv;
    }
    /// Why the network (initialized, transient) is not linear and
    /// time-invariant seen from its inlet, or empty: the Jacobians at
    /// another time, and the residual at a sample state, must be those at
    /// t = 0 (@p F, @p E).
    std::string
    nonlinearity(const Network     &network,
                 const FlowBC      &flow_bc,
                 const unsigned int inlet_row,
                 const double       period,
                 const Matrix      &F,
                 const Matrix      &E)
    {
      const unsigned int n  = network.n_unknowns();
      const double       t1 = 0.371 * (period > 0. ? period : 1.);
      Matrix             dF = jacobian(network, t1, 1., 0.);
      Matrix             dE = jacobian(network, t1, 0., 1.);
      dF.add(-1., F);
      dE.add(-1., E);
      if (!(norm(dF) <= 1e-12 * norm(F) && norm(dE) <= 1e-12 * norm(E)))
        return "the network's coefficients vary in time (a time-dependent "
               "resistance?): the linear outlet theory needs a "
               "time-invariant network.";
      Vector y(n), ydot(n);
      for (unsigned int i = 0; i < n; ++i)
        {
          y[i]    = 1.e3 * std::sin(1.3 * i + 0.7);
          ydot[i] = 1.e2 * std::cos(0.9 * i + 0.2);
        }
      const double q_table = flow_bc.flow.value(t1);
      const Vector r0 =
        residual(network, inlet_row, t1, Vector(n), Vector(n), q_table);
      Vector r = residual(network, inlet_row, t1, y, ydot, q_table);
      Vector linear(n), tmp(n);
      F.vmult(linear, y);
      E.vmult(tmp, ydot);
      linear += tmp;
      linear += r0;
      const double scale = linear.l2_norm() + r0.l2_norm();
      r -= linear;
      if (!(r.l2_norm() <= 1e-9 * scale))
        return "the network is not linear (valves, stenosis terms, ...): "
               "its exact periodic state and time constants are not "
               "available from the linear outlet theory.";
      return "";
    }
  } // namespace



  LinearOutlet
  linear_outlet_of_network(std::shared_ptr<Model> model,
                           const std::string     &inlet,
                           const double           period,
                           const std::string     &where)
  {
    Network     &network = model->network;
    const Block *source  = network.find_block(inlet);
    AssertThrow(source != nullptr &&
                  dynamic_cast<const FlowBC *>(source) != nullptr,
                dealii::ExcMessage(where +
                                   ": the network has no FLOW "
                                   "boundary condition '" +
                                   inlet + "' to take the outlet flow."));
    const auto        &flow_bc   = dynamic_cast<const FlowBC &>(*source);
    const unsigned int n         = network.n_unknowns();
    const unsigned int inlet_row = source->equations[0];
    const unsigned int p_index   = source->variables[0];

    // The forcing tables (not the inlet's own, replaced by Q) and their
    // periods.
    std::vector<const base::TimeSeries *> tables;
    for (const auto &block : network.blocks())
      if (block.get() != source)
        for (const auto *table : block->time_tables())
          if (!table->is_constant())
            {
              AssertThrow(period <= 0. ||
                            std::abs(table->period() - period) < 1e-9 * period,
                          dealii::ExcMessage(
                            where + ": a table of block '" + block->name() +
                            "' has the period " +
                            std::to_string(table->period()) +
                            " s, the run's cardiac period is " +
                            std::to_string(period) + " s."));
              tables.push_back(table);
            }

    network.set_steady(false);
    {
      const Vector zero(n);
      network.initialize(0., zero, zero);
    }
    const Matrix F = jacobian(network, 0., 1., 0.);
    const Matrix E = jacobian(network, 0., 0., 1.);

    {
      const std::string problem =
        nonlinearity(network, flow_bc, inlet_row, period, F, E);
      AssertThrow(problem.empty(), dealii::ExcMessage(where + ": " + problem));
    }

    // E = U diag(sigma) V^T; rank r.
    dealii::LAPACKFullMatrix<double> svd(n, n);
    svd = E;
    svd.compute_svd();
    const auto &Ul = svd.get_svd_u();
    const auto &Vt = svd.get_svd_vt();
    Matrix      U(n, n), V(n, n);
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = 0; j < n; ++j)
        {
          U(i, j) = Ul(i, j);
          V(i, j) = Vt(j, i);
        }
    unsigned int r = 0;
    while (r < n && svd.singular_value(r) > 1e-12 * svd.singular_value(0))
      ++r;
    const Matrix U1 = columns(U, 0, r), U2 = columns(U, r, n);
    const Matrix V1 = columns(V, 0, r), V2 = columns(V, r, n);
    const Matrix FV1 = product(F, V1), FV2 = product(F, V2);
    const Matrix A11 = transpose_product(U1, FV1);
    const Matrix A12 = transpose_product(U1, FV2);
    const Matrix A21 = transpose_product(U2, FV1);
    const Matrix A22 = transpose_product(U2, FV2);
    const Matrix K =
      inverse(A22,
              where +
                ": the network's algebraic equations cannot be solved for "
                "its algebraic unknowns (index > 1, or an element without a "
                "path to a pressure): not supported.");

    // z2 = -K (A21 z1 + U2^T g); sigma z1' = -(A11 z1 + A12 z2 + U1^T g).
    const Matrix KA21 = product(K, A21);
    Matrix       Mz   = product(A12, KA21);
    Matrix       KU2t(n - r, n);
    if (n > r && n > 0)
      K.mTmult(KU2t, U2);
    Matrix G = product(A12, KU2t);
    Mz.add(-1., A11);
    // G = A12 K U2^T - U1^T, then both rows divided by sigma.
    for (unsigned int i = 0; i < r; ++i)
      for (unsigned int j = 0; j < n; ++j)
        G(i, j) -= U1(j, i);
    for (unsigned int i = 0; i < r; ++i)
      {
        const double s = svd.singular_value(i);
        for (unsigned int j = 0; j < r; ++j)
          Mz(i, j) /= s;
        for (unsigned int j = 0; j < n; ++j)
          G(i, j) /= s;
      }
    // y = (V1 - V2 K A21) z1 - V2 K U2^T g.
    Matrix Yz = V1;
    Yz.add(-1., product(V2, KA21));
    const Matrix Yg = product(V2, KU2t);

    // The states: independent rows of E, each scaled to a largest
    // coefficient of 1; x = W y = W V1 z1 (E V2 = 0).
    Matrix                   W(r, n);
    std::vector<std::string> names;
    {
      std::vector<Vector> basis;
      for (unsigned int i = 0; i < n && basis.size() < r; ++i)
        {
          Vector row(n);
          double largest = 0.;
          for (unsigned int j = 0; j < n; ++j)
            {
              row[j] = E(i, j);
              if (std::abs(row[j]) > std::abs(largest))
                largest = row[j];
            }
          if (largest == 0.)
            continue;
          row /= largest;
          Vector rest = row;
          for (const auto &b : basis)
            rest.add(-(rest * b), b);
          if (rest.l2_norm() < 1e-9)
            continue;
          rest /= rest.l2_norm();
          basis.push_back(rest);
          for (unsigned int j = 0; j < n; ++j)
            W(names.size(), j) = row[j];
          for (const auto &block : network.blocks())
            {
              const auto &eq = block->equations;
              const auto  k  = std::find(eq.begin(), eq.end(), i);
              if (k != eq.end())
                names.push_back(block->name() + ":" +
                                std::to_string(k - eq.begin()));
            }
        }
      AssertThrow(names.size() == r,
                  dealii::ExcMessage(where + ": the network's stored "
                                             "quantities are not independent "
                                             "(internal error)."));
    }
    const Matrix T    = product(W, V1);
    const Matrix Tinv = inverse(T, where + ": singular state transform.");

    Vector B(n);
    B[inlet_row] = -1.;

    LinearOutlet l;
    l.M = product(product(T, Mz), Tinv);
    l.S = product(T, G);
    l.b.reinit(r);
    for (unsigned int i = 0; i < r; ++i)
      for (unsigned int j = 0; j < n; ++j)
        l.b[i] += l.S(i, j) * B[j];
    l.c.reinit(r);
    l.e.reinit(n);
    for (unsigned int j = 0; j < r; ++j)
      for (unsigned int k = 0; k < r; ++k)
        l.c[j] += Yz(p_index, k) * Tinv(k, j);
    for (unsigned int j = 0; j < n; ++j)
      l.e[j] = -Yg(p_index, j);
    l.d           = l.e * B;
    l.state_names = names;
    // s(t) = c(t), the residual at y = 0 without the inlet's table.
    const FlowBC *inflow = &flow_bc;
    l.sources            = [model, inlet_row, inflow](const double t) {
      const unsigned int n = model->network.n_unknowns();
      const Vector       r = residual(model->network,
                                inlet_row,
                                t,
                                Vector(n),
                                Vector(n),
                                inflow->flow.value(t));
      return std::vector<double>(r.begin(), r.end());
    };
    l.kinks = [model, tables](const double t0, const double t1) {
      std::vector<double> kinks;
      for (const auto *table : tables)
        {
          const auto k = table_kinks(*table, t0, t1);
          kinks.insert(kinks.end(), k.begin(), k.end());
        }
      std::sort(kinks.begin(), kinks.end());
      kinks.erase(std::unique(kinks.begin(), kinks.end()), kinks.end());
      return kinks;
    };
    return l;
  }



  std::string
  outlet_network_inlet(const Model       &model,
                       const std::string &inlet,
                       const std::string &filename)
  {
    if (!inlet.empty())
      return inlet;
    std::string name;
    for (const auto &b : model.boundaries)
      if (b.type == "FLOW")
        {
          AssertThrow(name.empty(),
                      dealii::ExcMessage(
                        filename + ": several FLOW boundary conditions ('" +
                        name + "', '" + b.name +
                        "'): name the one that takes the outlet flow."));
          name = b.name;
        }
    AssertThrow(!name.empty(),
                dealii::ExcMessage(filename +
                                   ": no FLOW boundary condition to take "
                                   "the outlet flow."));
    return name;
  }



  std::string
  network_nonlinearity(std::shared_ptr<Model> model,
                       const std::string     &inlet,
                       const double           period)
  {
    Network     &network = model->network;
    const Block *source  = network.find_block(inlet);
    const auto  *flow_bc = dynamic_cast<const FlowBC *>(source);
    AssertThrow(flow_bc != nullptr,
                dealii::ExcMessage("The network has no FLOW boundary "
                                   "condition '" +
                                   inlet + "' to take the outlet flow."));
    network.set_steady(false);
    const Vector zero(network.n_unknowns());
    network.initialize(0., zero, zero);
    return nonlinearity(network,
                        *flow_bc,
                        source->equations[0],
                        period,
                        jacobian(network, 0., 1., 0.),
                        jacobian(network, 0., 0., 1.));
  }



  LinearOutlet
  read_linear_outlet_network(const std::string &filename,
                             const std::string &inlet,
                             const double       period)
  {
    std::shared_ptr<Model> model = read_svzerod_json(filename);
    return linear_outlet_of_network(
      model, outlet_network_inlet(*model, inlet, filename), period, filename);
  }
} // namespace kessel::lumped
