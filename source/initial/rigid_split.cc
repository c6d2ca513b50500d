#include <deal.II/base/exceptions.h>

#include <kessel/initial/rigid_split.h>

#include <cmath>
#include <complex>
#include <functional>

namespace kessel::initial
{
  RigidSplit
  rigid_outlet_oscillations(
    const network::VesselNetwork                      &network,
    const base::TimeSeries                            &inflow,
    const std::map<std::string, lumped::LinearOutlet> &outlets,
    const unsigned int                                 n_samples,
    const std::map<std::string, double>               *outlet_means,
    const double                                       slope_step)
  {
    using complex         = std::complex<double>;
    const unsigned int n  = std::max(4u, n_samples);
    const auto        &ss = network.segments;
    AssertThrow(!ss.empty(),
                dealii::ExcMessage("The rigid flow split needs a vessel "
                                   "network with segments."));
    // The tree: the segments leaving each node, and the root, the one
    // segment that leaves a node no segment ends in.
    std::map<unsigned int, std::vector<unsigned int>> leaving;
    std::map<unsigned int, unsigned int>              ending;
    for (unsigned int s = 0; s < ss.size(); ++s)
      {
        leaving[ss[s].inlet_node].push_back(s);
        ++ending[ss[s].outlet_node];
      }
    std::vector<unsigned int> roots;
    for (unsigned int s = 0; s < ss.size(); ++s)
      if (ending.count(ss[s].inlet_node) == 0)
        roots.push_back(s);
    AssertThrow(roots.size() == 1,
                dealii::ExcMessage("The rigid flow split needs a vessel tree "
                                   "with one inlet segment; this network has " +
                                   std::to_string(roots.size()) + "."));
    const auto children = [&](const unsigned int s) {
      const auto c = leaving.find(ss[s].outlet_node);
      return c == leaving.end() ? std::vector<unsigned int>() : c->second;
    };
    for (unsigned int s = 0; s < ss.size(); ++s)
      if (children(s).empty())
        AssertThrow(!ss[s].outlet.empty() && outlets.count(ss[s].outlet),
                    dealii::ExcMessage(
                      "The rigid flow split has no outlet model for the end "
                      "of segment '" +
                      ss[s].name + "' (cap '" + ss[s].outlet + "')."));

    RigidSplit   split;
    const bool   constant = inflow.is_constant();
    const double T        = constant ? 1. : inflow.period();
    split.times.resize(n + 1);
    for (unsigned int j = 0; j <= n; ++j)
      split.times[j] = T * j / n;
    for (const auto &s : ss)
      if (!s.outlet.empty())
        split.oscillations[s.outlet].assign(n + 1, 0.);
    // The segments' means: the sums of the outlet means below them.
    std::vector<double> means;
    if (outlet_means != nullptr)
      {
        means.assign(ss.size(), 0.);
        const std::function<double(unsigned int)> mean =
          [&](const unsigned int s) {
            const auto c = children(s);
            double     q = 0.;
            if (c.empty())
              {
                const auto m = outlet_means->find(ss[s].outlet);
                AssertThrow(m != outlet_means->end(),
                            dealii::ExcMessage("The rigid flow split has no "
                                               "mean flow for cap '" +
                                               ss[s].outlet + "'."));
                q = m->second;
              }
            for (const auto child : c)
              q += mean(child);
            return means[s] = q;
          };
        mean(roots[0]);
        split.start_flows = means;
      }
    // The inertial drop L dQ/dt of each segment at t = 0 (its end).
    std::vector<double> drop(ss.size(), 0.);
    std::vector<double> q(n);
    for (unsigned int j = 0; j < n; ++j)
      q[j] = inflow.value(split.times[j]);
    std::vector<complex> Z(ss.size()), Q(ss.size());
    for (unsigned int k = 1; !constant && 2 * k < n; ++k)
      {
        // The inflow's harmonic k: q(t) = sum_k 2 Re(H_k e^{i omega t}).
        complex H = 0.;
        for (unsigned int j = 0; j < n; ++j)
          H += q[j] * std::polar(1., -2. * M_PI * k * j / n);
        H /= double(n);
        const double omega = 2. * M_PI * k / T;
        // Input impedances from the outlets up, then flows down.
        const std::function<complex(unsigned int)> impedance =
          [&](const unsigned int s) {
            const auto c = children(s);
            complex    below;
            if (c.empty())
              below = outlets.at(ss[s].outlet).impedance(omega);
            else
              {
                complex admittance = 0.;
                for (const auto child : c)
                  admittance += 1. / impedance(child);
                below = 1. / admittance;
              }
            return Z[s] = complex(0., omega * ss[s].inductance) + below;
          };
        impedance(roots[0]);
        const std::function<void(unsigned int, complex)> distribute =
          [&](const unsigned int s, const complex flow) {
            Q[s]                  = flow;
            const auto c          = children(s);
            complex    admittance = 0.;
            for (const auto child : c)
              admittance += 1. / Z[child];
            for (const auto child : c)
              distribute(child, flow / Z[child] / admittance);
          };
        distribute(roots[0], H);
        // L times the flow's slope over the step before the cycle's end
        // (RigidSplit::start_inlet_pressures).
        const double h = slope_step > 0. ? slope_step : T / n;
        for (unsigned int s = 0; s < ss.size(); ++s)
          drop[s] += ss[s].inductance * 2. *
                     std::real(Q[s] * (1. - std::polar(1., -omega * h))) / h;
        if (outlet_means != nullptr)
          for (unsigned int s = 0; s < ss.size(); ++s)
            split.start_flows[s] += 2. * std::real(Q[s]);
        for (unsigned int s = 0; s < ss.size(); ++s)
          if (children(s).empty())
            for (unsigned int j = 0; j <= n; ++j)
              split.oscillations[ss[s].outlet][j] +=
                2. * std::real(Q[s] * std::polar(1., omega * split.times[j]));
      }
    if (outlet_means == nullptr)
      return split;
    // The pressures at t = 0, from the outlets up.
    split.start_inlet_pressures.assign(ss.size(), 0.);
    split.start_outlet_pressures.assign(ss.size(), 0.);
    const std::function<void(unsigned int)> pressures =
      [&](const unsigned int s) {
        const auto c = children(s);
        double     p = 0.;
        if (c.empty())
          {
            std::vector<double> flow = split.oscillations.at(ss[s].outlet);
            for (auto &f : flow)
              f += outlet_means->at(ss[s].outlet);
            p =
              outlets.at(ss[s].outlet).periodic_pressure(split.times, flow)[0];
          }
        else
          {
            // Weighted by the children's mean flows (equally if these
            // vanish).
            double weights = 0.;
            for (const auto child : c)
              weights += std::abs(means[child]);
            for (const auto child : c)
              {
                pressures(child);
                p += (weights > 0. ? std::abs(means[child]) / weights :
                                     1. / c.size()) *
                     split.start_inlet_pressures[child];
              }
          }
        split.start_outlet_pressures[s] = p;
        split.start_inlet_pressures[s]  = p + drop[s];
      };
    pressures(roots[0]);
    return split;
  }
} // namespace kessel::initial
