#include <deal.II/base/exceptions.h>
#include <deal.II/lac/lapack_full_matrix.h>

#include <kessel/initial/star_network.h>

#include <algorithm>
#include <cmath>

namespace kessel::initial
{
  StarNetwork::StarNetwork(const std::vector<lumped::LinearOutlet> &systems,
                           const double                             start_time,
                           const double                             time_step,
                           const unsigned int                       n_steps)
    : time_step(time_step)
    , n_steps(n_steps)
  {
    AssertThrow(!systems.empty() && time_step > 0. && n_steps > 0,
                dealii::ExcMessage("StarNetwork: needs outlets and steps."));
    for (const auto &system : systems)
      {
        Outlet             o;
        const unsigned int m = system.n_states();
        o.first              = n_states;
        n_states += m;
        o.c = system.c;
        o.d = system.d;
        const dealii::Vector<double> zero(m);
        for (unsigned int i = 0; i < n_steps; ++i)
          {
            const double t0 = start_time + i * time_step, t1 = t0 + time_step;
            const auto   at_rest = system.interval(t0, t1, 0., 0.);
            o.f0.push_back(at_rest.f);
            o.g.push_back(system.output(zero, 0., system.sources_at(t1)));
            if (i == 0)
              {
                // The homogeneous parts do not depend on the step (time
                // invariant network, uniform steps).
                o.E  = at_rest.E;
                o.s  = at_rest.df_dq1;
                o.f1 = system.interval(t0, t1, 1., 0.).f;
                o.f1 -= at_rest.f;
              }
          }
        outlets.push_back(std::move(o));
      }
  }



  StarNetwork::Branches
  StarNetwork::no_branches() const
  {
    return {std::vector<double>(outlets.size(), 0.),
            std::vector<double>(outlets.size(), 0.),
            std::vector<double>(outlets.size(), 0.)};
  }



  std::vector<double>
  StarNetwork::run(const std::vector<double>        &start,
                   const std::vector<double>        &first_flows,
                   const std::vector<double>        &total,
                   const Branches                   &branches,
                   std::vector<std::vector<double>> *flows) const
  {
    const std::size_t n = outlets.size();
    AssertThrow(start.size() == n_states && first_flows.size() == n &&
                  total.size() == n_steps && branches.resistance.size() == n &&
                  branches.inertance.size() == n &&
                  branches.pressure_drop.size() == n,
                dealii::ExcMessage("StarNetwork::run: sizes do not fit."));
    std::vector<dealii::Vector<double>> x(n), base(n);
    for (std::size_t k = 0; k < n; ++k)
      {
        x[k].reinit(outlets[k].c.size());
        base[k].reinit(x[k].size());
        for (unsigned int j = 0; j < x[k].size(); ++j)
          x[k][j] = start[outlets[k].first + j];
      }
    std::vector<double> q(first_flows), offset(n), slope(n);
    if (flows)
      flows->assign(n_steps, std::vector<double>(n));
    for (unsigned int i = 0; i < n_steps; ++i)
      {
        // Q_k = (P_0 - offset_k) / slope_k on branch k; sum_k Q_k = total.
        double numerator = total[i], conductance = 0.;
        for (std::size_t k = 0; k < n; ++k)
          {
            const Outlet &o = outlets[k];
            o.E.vmult(base[k], x[k]);
            base[k] += o.f0[i];
            base[k].add(q[k], o.f1);
            const double L = branches.inertance[k] / time_step;
            offset[k]      = (o.c.size() > 0 ? o.c * base[k] : 0.) + o.g[i] -
                        L * q[k] + branches.pressure_drop[k];
            slope[k] = (o.c.size() > 0 ? o.c * o.s : 0.) + o.d +
                       branches.resistance[k] + L;
            AssertThrow(slope[k] > 0.,
                        dealii::ExcMessage(
                          "StarNetwork: an outlet without resistance to its "
                          "flow in a step."));
            numerator += offset[k] / slope[k];
            conductance += 1. / slope[k];
          }
        const double node = numerator / conductance;
        for (std::size_t k = 0; k < n; ++k)
          {
            q[k] = (node - offset[k]) / slope[k];
            x[k] = base[k];
            x[k].add(q[k], outlets[k].s);
            if (flows)
              (*flows)[i][k] = q[k];
          }
      }
    std::vector<double> end(n_states);
    for (std::size_t k = 0; k < n; ++k)
      for (unsigned int j = 0; j < x[k].size(); ++j)
        end[outlets[k].first + j] = x[k][j];
    return end;
  }



  dealii::FullMatrix<double>
  StarNetwork::cycle_map(const Branches &branches) const
  {
    const std::vector<double> zero_flows(outlets.size(), 0.),
      no_outflow(n_steps, 0.);
    std::vector<double> x(n_states, 0.);
    const auto          at_rest = run(x, zero_flows, no_outflow, branches);
    dealii::FullMatrix<double> map(n_states, n_states);
    for (unsigned int c = 0; c < n_states; ++c)
      {
        std::fill(x.begin(), x.end(), 0.);
        x[c]           = 1.;
        const auto end = run(x, zero_flows, no_outflow, branches);
        for (unsigned int r = 0; r < n_states; ++r)
          map(r, c) = end[r] - at_rest[r];
      }
    return map;
  }



  StarNetwork::Fit
  StarNetwork::fit(const std::vector<double>              &start,
                   const std::vector<std::vector<double>> &flows) const
  {
    const std::size_t n = outlets.size();
    AssertThrow(flows.size() == n_steps + 1,
                dealii::ExcMessage("StarNetwork::fit: one row of cap flows "
                                   "per step and one at the start."));
    // Each outlet's misfit relative to its own RMS flow: the small
    // branches, whose states the step gets wrong, weigh as much as the
    // large ones.
    std::vector<double> total(n_steps, 0.), scale(n, 0.);
    for (unsigned int i = 0; i < n_steps; ++i)
      for (std::size_t k = 0; k < n; ++k)
        {
          total[i] += flows[i + 1][k];
          scale[k] += flows[i + 1][k] * flows[i + 1][k] / n_steps;
        }
    Fit result;
    result.branches = no_branches();
    for (auto &s : scale)
      {
        s = std::sqrt(s);
        if (!(s > 0.))
          return result;
      }
    // The parameters, made dimensionless by each outlet's own resistance
    // to a step's flow: R_k = r_k u_k, L_k = r_k h v_k.
    std::vector<double> unit(n);
    for (std::size_t k = 0; k < n; ++k)
      unit[k] = (outlets[k].c.size() > 0 ? outlets[k].c * outlets[k].s : 0.) +
                outlets[k].d;
    const auto branches_of = [&](const std::vector<double> &theta) {
      Branches b = no_branches();
      for (std::size_t k = 0; k < n; ++k)
        {
          b.resistance[k]    = unit[k] * theta[k];
          b.inertance[k]     = unit[k] * time_step * theta[n + k];
          b.pressure_drop[k] = unit[k] * scale[k] * theta[2 * n + k];
        }
      return b;
    };
    const std::size_t n_rows = n_steps * n, n_parameters = 3 * n;
    const auto        residual = [&](const std::vector<double> &theta) {
      std::vector<std::vector<double>> q;
      run(start, flows[0], total, branches_of(theta), &q);
      std::vector<double> r(n_rows);
      for (unsigned int i = 0; i < n_steps; ++i)
        for (std::size_t k = 0; k < n; ++k)
          r[i * n + k] = (q[i][k] - flows[i + 1][k]) / scale[k];
      return r;
    };
    const auto norm2 = [](const std::vector<double> &r) {
      double s = 0.;
      for (const double v : r)
        s += v * v;
      return s;
    };
    std::vector<double> theta(n_parameters, 0.);
    std::vector<double> r         = residual(theta);
    double              cost      = norm2(r);
    result.misfit_before          = std::sqrt(cost / n_rows);
    double                     mu = 1e-3;
    dealii::FullMatrix<double> J(n_rows, n_parameters);
    for (unsigned int iteration = 0; iteration < 30; ++iteration)
      {
        for (std::size_t j = 0; j < n_parameters; ++j)
          {
            auto         shifted = theta;
            const double h       = 1e-6 * std::max(1., theta[j]);
            shifted[j] += h;
            const auto rj = residual(shifted);
            for (std::size_t i = 0; i < n_rows; ++i)
              J(i, j) = (rj[i] - r[i]) / h;
          }
        dealii::FullMatrix<double> JtJ(n_parameters, n_parameters);
        J.Tmmult(JtJ, J);
        dealii::Vector<double> gradient(n_parameters);
        for (std::size_t j = 0; j < n_parameters; ++j)
          for (std::size_t i = 0; i < n_rows; ++i)
            gradient[j] += J(i, j) * r[i];
        bool accepted = false;
        for (unsigned int trial = 0; trial < 12 && !accepted; ++trial)
          {
            dealii::LAPACKFullMatrix<double> A(n_parameters, n_parameters);
            for (std::size_t i = 0; i < n_parameters; ++i)
              for (std::size_t j = 0; j < n_parameters; ++j)
                A(i, j) =
                  JtJ(i, j) +
                  (i == j ? mu * JtJ(i, i) + 1e-12 * (1. + JtJ(i, i)) : 0.);
            A.compute_lu_factorization();
            dealii::Vector<double> delta(gradient);
            A.solve(delta);
            auto next = theta;
            for (std::size_t j = 0; j < n_parameters; ++j)
              next[j] = j < 2 * n ? std::max(0., theta[j] - delta[j]) :
                                    theta[j] - delta[j];
            const auto   r_next    = residual(next);
            const double cost_next = norm2(r_next);
            if (cost_next < cost)
              {
                const bool small = cost - cost_next < 1e-10 * cost;
                theta            = next;
                r                = r_next;
                cost             = cost_next;
                mu               = std::max(1e-8, mu / 10.);
                accepted         = true;
                if (small)
                  iteration = 30;
              }
            else
              mu *= 10.;
          }
        if (!accepted)
          break;
      }
    result.branches     = branches_of(theta);
    result.misfit_after = std::sqrt(cost / n_rows);
    return result;
  }
} // namespace kessel::initial
