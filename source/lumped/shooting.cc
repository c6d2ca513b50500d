#include <deal.II/base/exceptions.h>
#include <deal.II/lac/lapack_full_matrix.h>

#include <kessel/lumped/shooting.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace kessel::lumped
{
  namespace
  {
    double
    largest(const dealii::Vector<double> &z,
            const unsigned int            first,
            const unsigned int            last)
    {
      double m = 0.;
      for (unsigned int j = first; j < last; ++j)
        m = std::max(m, std::abs(z[j]));
      return m;
    }
  } // namespace



  ShootingResult
  shoot(
    const std::function<dealii::Vector<double>(const dealii::Vector<double> &)>
                                 &cycle,
    const dealii::Vector<double> &start,
    const unsigned int            n_y,
    const double                  tolerance,
    const unsigned int            max_iterations,
    const std::string            &what,
    const bool                    central,
    const std::vector<double>    &scales)
  {
    const unsigned int m = start.size();
    AssertThrow(scales.empty() || scales.size() == m,
                dealii::ExcMessage("shoot(): one scale per entry of z."));
    const bool scaled = !scales.empty();
    // |Phi(z) - z| on the y part, relative to |y| (or entry by entry to
    // the scales).
    const auto error = [&](const dealii::Vector<double> &z,
                           const dealii::Vector<double> &end) {
      double d = 0.;
      for (unsigned int j = 0; j < n_y; ++j)
        d = std::max(d, std::abs(end[j] - z[j]) / (scaled ? scales[j] : 1.));
      return scaled ? d : d / std::max(largest(z, 0, n_y), 1e-300);
    };

    ShootingResult result;
    result.z                            = start;
    dealii::Vector<double>     &z       = result.z;
    dealii::Vector<double>      end     = cycle(z);
    double                      current = error(z, end);
    dealii::FullMatrix<double> &J       = result.monodromy;
    J.reinit(m, m);
    const auto monodromy = [&]() {
      const double y_scale = std::max(largest(z, 0, n_y), 1.),
                   d_scale = std::max(largest(z, n_y, m), 1.);
      for (unsigned int c = 0; c < m; ++c)
        {
          dealii::Vector<double> shifted = z;
          const double           h =
            scaled ? (central ? 1e-6 : 1e-7) * (std::abs(z[c]) + scales[c]) :
                               1e-7 * (std::abs(z[c]) + (c < n_y ? y_scale : d_scale));
          shifted[c] += h;
          const auto e = cycle(shifted);
          if (central)
            {
              shifted[c] -= 2. * h;
              const auto w = cycle(shifted);
              for (unsigned int r = 0; r < m; ++r)
                J(r, c) = (e[r] - w[r]) / (2. * h);
            }
          else
            for (unsigned int r = 0; r < m; ++r)
              J(r, c) = (e[r] - end[r]) / h;
        }
    };

    for (; current > tolerance && result.iterations < max_iterations;
         ++result.iterations)
      {
        result.history.push_back(current);
        monodromy();
        // In scaled unknowns w = z / scale, so that singular values
        // compare.
        const auto scale = [&](const unsigned int i) {
          return scaled ? scales[i] : 1.;
        };
        dealii::LAPACKFullMatrix<double> A(m, m);
        for (unsigned int r = 0; r < m; ++r)
          for (unsigned int c = 0; c < m; ++c)
            A(r, c) = (J(r, c) - (r == c ? 1. : 0.)) * scale(c) / scale(r);
        A.compute_svd();
        const auto  &U     = A.get_svd_u();
        const auto  &VT    = A.get_svd_vt();
        const double s_max = A.singular_value(0);
        // Least squares through the SVD: singular values at round-off
        // (dependent algebraic directions) and neutral ones (invariants) are
        // left out.
        dealii::Vector<double> F(m), dz(m);
        for (unsigned int r = 0; r < m; ++r)
          F[r] = (end[r] - z[r]) / scale(r);
        std::vector<unsigned int> neutral;
        for (unsigned int i = 0; i < m; ++i)
          {
            const double s = A.singular_value(i);
            // Unscaled (outlet networks, no invariants): round-off
            // directions are dropped.
            if (!scaled && s <= 1e-13 * s_max)
              continue;
            if (s <= 1e-6 * s_max)
              {
                neutral.push_back(i);
                continue;
              }
            double uF = 0.;
            for (unsigned int r = 0; r < m; ++r)
              uF += U(r, i) * F[r];
            for (unsigned int c = 0; c < m; ++c)
              dz[c] += uF / s * VT(i, c);
          }
        // Keep each invariant g.z (g = u_i, the left null vector) at its
        // value at the start (scaled) or unchanged by the step, by moving
        // along the cycle family's direction v_i. Measured with this
        // iteration's g, the start's value corrects the drift of earlier,
        // less accurate steps.
        for (const unsigned int i : neutral)
          {
            double g_dz = 0., g_v = 0., g_drift = 0.;
            for (unsigned int r = 0; r < m; ++r)
              {
                g_dz += U(r, i) * dz[r];
                g_v += U(r, i) * VT(i, r);
                if (scaled)
                  g_drift += U(r, i) * (z[r] - start[r]) / scales[r];
              }
            if (std::abs(g_v) > 1e-8)
              for (unsigned int c = 0; c < m; ++c)
                dz[c] -= (g_dz - g_drift) / g_v * VT(i, c);
          }
        for (unsigned int c = 0; c < m; ++c)
          dz[c] *= scale(c);
        bool accepted = false;
        for (double lambda = 1.; lambda > 1e-3 && !accepted; lambda /= 2.)
          {
            dealii::Vector<double> trial = z;
            trial.add(-lambda, dz);
            const auto   e  = cycle(trial);
            const double et = error(trial, e);
            if (et < current)
              {
                z        = trial;
                end      = e;
                current  = et;
                accepted = true;
              }
          }
        if (!accepted)
          break;
      }
    result.history.push_back(current);
    {
      std::ostringstream message;
      message << what << ": shooting to the periodic state did not converge ("
              << current << " after " << result.iterations
              << " Newton iterations; no stable limit cycle?).";
      AssertThrow(current <= tolerance, dealii::ExcMessage(message.str()));
    }
    result.residual = current;
    if (result.iterations == 0)
      monodromy();
    {
      // Neutral multipliers (invariants): singular values of J - I at
      // round-off.
      dealii::LAPACKFullMatrix<double> A(m, m);
      for (unsigned int r = 0; r < m; ++r)
        for (unsigned int c = 0; c < m; ++c)
          A(r, c) = (J(r, c) - (r == c ? 1. : 0.)) *
                    (scaled ? scales[c] / scales[r] : 1.);
      A.compute_svd();
      for (unsigned int i = 0; i < m; ++i)
        result.n_neutral +=
          A.singular_value(i) <= 1e-6 * A.singular_value(0) ? 1 : 0;
    }
    dealii::LAPACKFullMatrix<double> M(m, m);
    M = J;
    M.compute_eigenvalues();
    for (unsigned int i = 0; i < m; ++i)
      result.multipliers.push_back(std::abs(M.eigenvalue(i)));
    std::sort(result.multipliers.rbegin(), result.multipliers.rend());
    return result;
  }
} // namespace kessel::lumped
