#include <deal.II/base/exceptions.h>
#include <deal.II/lac/lapack_full_matrix.h>

#include <kessel/lumped/linear_outlet.h>

#include <algorithm>
#include <cmath>

namespace kessel::lumped
{
  dealii::FullMatrix<double>
  exponential_with_phi(const dealii::FullMatrix<double> &A)
  {
    const unsigned int         n = A.m();
    dealii::FullMatrix<double> W(3 * n, 3 * n);
    for (unsigned int i = 0; i < n; ++i)
      {
        for (unsigned int j = 0; j < n; ++j)
          W(i, j) = A(i, j);
        W(i, n + i)         = 1.;
        W(n + i, 2 * n + i) = 1.;
      }
    // Scale to a norm below 1/2, sum the Taylor series to round-off, square
    // back.
    const double norm    = W.linfty_norm();
    unsigned int squares = 0;
    double       scale   = 1.;
    while (norm * scale > 0.5)
      {
        scale *= 0.5;
        ++squares;
      }
    W *= scale;
    dealii::FullMatrix<double> E(3 * n), term(3 * n), next(3 * n);
    for (unsigned int i = 0; i < 3 * n; ++i)
      E(i, i) = term(i, i) = 1.;
    for (unsigned int k = 1; k <= 30; ++k)
      {
        term.mmult(next, W);
        next *= 1. / k;
        term = next;
        E.add(1., term);
        if (term.linfty_norm() < 1e-18 * E.linfty_norm())
          break;
      }
    for (unsigned int s = 0; s < squares; ++s)
      {
        E.mmult(next, E);
        E = next;
      }
    return E;
  }



  std::vector<double>
  LinearOutlet::time_constants() const
  {
    const unsigned int n = n_states();
    if (n == 0)
      return {};
    dealii::LAPACKFullMatrix<double> m(n);
    m = M;
    m.compute_eigenvalues();
    std::vector<double> tau;
    for (unsigned int i = 0; i < n; ++i)
      {
        const double re = m.eigenvalue(i).real();
        AssertThrow(re < 0.,
                    dealii::ExcMessage("An outlet network with an eigenvalue "
                                       "of non-negative real part has no "
                                       "periodic state."));
        tau.push_back(-1. / re);
      }
    std::sort(tau.rbegin(), tau.rend());
    return tau;
  }



  LinearOutlet::Step
  LinearOutlet::step(const double h) const
  {
    const unsigned int         n = n_states();
    dealii::FullMatrix<double> Mh(M);
    Mh *= h;
    const auto X = exponential_with_phi(Mh);
    Step       result{dealii::FullMatrix<double>(n, n),
                dealii::FullMatrix<double>(n, n),
                dealii::FullMatrix<double>(n, n)};
    // h phi_1 u_0 + h phi_2 (u_1 - u_0).
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = 0; j < n; ++j)
        {
          result.E(i, j)  = X(i, j);
          result.F0(i, j) = h * (X(i, n + j) - X(i, 2 * n + j));
          result.F1(i, j) = h * X(i, 2 * n + j);
        }
    return result;
  }



  std::vector<double>
  LinearOutlet::sources_at(const double time) const
  {
    auto s = sources ? sources(time) : std::vector<double>();
    AssertThrow(s.size() == S.n() && s.size() == e.size(),
                dealii::ExcMessage("LinearOutlet: the sources do not match."));
    return s;
  }



  std::vector<double>
  table_kinks(const base::TimeSeries &table, const double t0, const double t1)
  {
    std::vector<double> kinks;
    if (table.is_constant() || table.times().size() < 2)
      return kinks;
    const double T = table.period();
    for (const double tk : table.times())
      for (double t = tk + std::ceil((t0 - tk) / T) * T; t < t1; t += T)
        if (t > t0)
          kinks.push_back(t);
    std::sort(kinks.begin(), kinks.end());
    return kinks;
  }



  std::vector<double>
  LinearOutlet::kinks_in(const double t0, const double t1) const
  {
    return kinks ? kinks(t0, t1) : std::vector<double>();
  }



  LinearOutlet::Interval
  LinearOutlet::interval(const double t0,
                         const double t1,
                         const double q0,
                         const double q1) const
  {
    const unsigned int n = n_states();
    Interval           r{dealii::FullMatrix<double>(n, n),
               dealii::Vector<double>(n),
               dealii::Vector<double>(n)};
    for (unsigned int i = 0; i < n; ++i)
      r.E(i, i) = 1.;
    if (n == 0)
      return r;
    std::vector<double> points = {t0};
    for (const double t : kinks_in(t0, t1))
      if (t - points.back() > 1e-12 * (t1 - t0) && t1 - t > 1e-12 * (t1 - t0))
        points.push_back(t);
    points.push_back(t1);
    // The weight of q1 in Q(t): du/dq1 = b w(t).
    const auto weight = [&](const double t) { return (t - t0) / (t1 - t0); };
    const auto flow   = [&](const double t) {
      return q0 + (q1 - q0) * weight(t);
    };
    dealii::FullMatrix<double> E(n);
    dealii::Vector<double>     x(n), db0(n), db1(n);
    auto                       u = input(q0, sources_at(t0));
    for (std::size_t k = 0; k + 1 < points.size(); ++k)
      {
        const Step st = step(points[k + 1] - points[k]);
        const auto u1 = input(flow(points[k + 1]), sources_at(points[k + 1]));
        // f <- E_k f + F0 u_k + F1 u_{k+1}; E <- E_k E.
        st.E.vmult(x, r.f);
        st.F0.vmult_add(x, u);
        st.F1.vmult_add(x, u1);
        r.f = x;
        // The same recursion for df/dq1.
        db0 = b;
        db0 *= weight(points[k]);
        db1 = b;
        db1 *= weight(points[k + 1]);
        st.E.vmult(x, r.df_dq1);
        st.F0.vmult_add(x, db0);
        st.F1.vmult_add(x, db1);
        r.df_dq1 = x;
        st.E.mmult(E, r.E);
        r.E = E;
        u   = u1;
      }
    return r;
  }



  dealii::Vector<double>
  LinearOutlet::input(const double flow, const std::vector<double> &s) const
  {
    dealii::Vector<double> u(b);
    u *= flow;
    for (unsigned int i = 0; i < u.size(); ++i)
      for (unsigned int j = 0; j < s.size(); ++j)
        u[i] += S(i, j) * s[j];
    return u;
  }



  double
  LinearOutlet::output(const dealii::Vector<double> &x,
                       const double                  flow,
                       const std::vector<double>    &s) const
  {
    double p = (x.size() > 0 ? c * x : 0.) + d * flow;
    for (unsigned int j = 0; j < s.size(); ++j)
      p += e[j] * s[j];
    return p;
  }



  dealii::Vector<double>
  LinearOutlet::steady_state(const double               flow,
                             const std::vector<double> &s) const
  {
    dealii::Vector<double> x(n_states());
    if (x.size() == 0)
      return x;
    dealii::FullMatrix<double> inverse(M);
    inverse.gauss_jordan();
    auto u = input(flow, s);
    u *= -1.;
    inverse.vmult(x, u);
    return x;
  }



  LinearOutlet::PeriodicCycle
  LinearOutlet::periodic_cycle(const std::vector<double> &times,
                               const std::vector<double> &flow) const
  {
    AssertThrow(times.size() == flow.size() && times.size() >= 2,
                dealii::ExcMessage("The periodic outlet state needs at least "
                                   "two flow samples with one time each."));
    const unsigned int               n = n_states(), N = times.size();
    std::vector<std::vector<double>> s(N);
    for (unsigned int k = 0; k < N; ++k)
      s[k] = sources_at(times[k]);
    // The steps x_{k+1} = E_k x_k + f_k, and the cycle map x_N = Phi x_0 + g.
    PeriodicCycle cycle;
    auto         &E = cycle.E;
    auto         &f = cycle.f;
    E.resize(N - 1);
    f.assign(N - 1, dealii::Vector<double>(n));
    cycle.sources = s;
    dealii::FullMatrix<double> Phi(n), next(n);
    dealii::Vector<double>     g(n), tmp(n);
    for (unsigned int i = 0; i < n; ++i)
      Phi(i, i) = 1.;
    for (unsigned int k = 0; k + 1 < N; ++k)
      {
        AssertThrow(times[k + 1] >= times[k],
                    dealii::ExcMessage("The sample times must not decrease."));
        if (times[k + 1] == times[k])
          {
            // A second sample at one time (the flow after a jump of the
            // outlet states): the states do not move.
            E[k].reinit(n, n);
            for (unsigned int i = 0; i < n; ++i)
              E[k](i, i) = 1.;
          }
        else
          {
            const Interval in =
              interval(times[k], times[k + 1], flow[k], flow[k + 1]);
            E[k] = in.E;
            f[k] = in.f;
          }
        E[k].mmult(next, Phi);
        Phi = next;
        E[k].vmult(tmp, g);
        tmp += f[k];
        g = tmp;
      }
    // The periodic state at phase 0: (I - Phi) x_0 = g.
    cycle.start.reinit(n);
    if (n > 0)
      {
        dealii::FullMatrix<double> A(n);
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int j = 0; j < n; ++j)
            A(i, j) = (i == j ? 1. : 0.) - Phi(i, j);
        A.gauss_jordan();
        A.vmult(cycle.start, g);
      }
    return cycle;
  }



  dealii::Vector<double>
  LinearOutlet::periodic_state(const std::vector<double> &times,
                               const std::vector<double> &flow) const
  {
    return periodic_cycle(times, flow).start;
  }



  std::vector<double>
  LinearOutlet::periodic_pressure(const std::vector<double> &times,
                                  const std::vector<double> &flow) const
  {
    const auto             cycle = periodic_cycle(times, flow);
    const unsigned int     N     = times.size();
    dealii::Vector<double> x     = cycle.start, tmp(x.size());
    std::vector<double>    pressure(N);
    for (unsigned int k = 0; k < N; ++k)
      {
        pressure[k] = output(x, flow[k], cycle.sources[k]);
        if (k + 1 < N)
          {
            cycle.E[k].vmult(tmp, x);
            tmp += cycle.f[k];
            x = tmp;
          }
      }
    return pressure;
  }



  std::complex<double>
  LinearOutlet::impedance(const double omega) const
  {
    // (i omega - M) x = b in real form: [-M, -omega I; omega I, -M].
    const unsigned int   n = n_states();
    std::complex<double> z(d, 0.);
    if (n == 0)
      return z;
    dealii::FullMatrix<double> A(2 * n);
    dealii::Vector<double>     rhs(2 * n), x(2 * n);
    for (unsigned int i = 0; i < n; ++i)
      {
        for (unsigned int j = 0; j < n; ++j)
          A(i, j) = A(n + i, n + j) = -M(i, j);
        A(i, n + i) = -omega;
        A(n + i, i) = omega;
        rhs(i)      = b(i);
      }
    A.gauss_jordan();
    A.vmult(x, rhs);
    for (unsigned int i = 0; i < n; ++i)
      z += c(i) * std::complex<double>(x(i), x(n + i));
    return z;
  }
} // namespace kessel::lumped
