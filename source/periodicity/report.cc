#include <kessel/periodicity/report.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace kessel::periodicity
{
  std::string
  format_number(const double x, const int digits)
  {
    if (std::isnan(x))
      return "";
    std::ostringstream s;
    s << std::setprecision(digits) << x;
    return s.str();
  }



  namespace
  {

    std::string
    percent(const double x)
    {
      if (std::isnan(x))
        return "-";
      std::ostringstream s;
      s << std::fixed << std::setprecision(x < 0.01 ? 3 : 2) << 100. * x
        << " %";
      return s.str();
    }

  } // namespace



  std::string
  quoted(const std::string &text)
  {
    if (text.find_first_of(",\"\n") == std::string::npos)
      return text;
    std::string q = "\"";
    for (const char c : text)
      q += (c == '"') ? std::string("\"\"") : std::string(1, c);
    return q + '"';
  }



  std::string
  outlet_count(const Analysis &analysis)
  {
    // One count per OutletModel::Type.
    constexpr unsigned int n_types        = 5;
    const char            *names[n_types] = {
                 "RCR", "resistance", "coronary", "LPN", "nonlinear LPN"};
    unsigned int n[n_types] = {0, 0, 0, 0, 0};
    for (const auto &o : analysis.outlets)
      ++n[static_cast<int>(o.model.type)];
    const std::size_t  total = analysis.outlets.size();
    std::ostringstream s;
    if (n[0] == total)
      s << total << " RCR outlet" << (total == 1 ? "" : "s");
    else
      {
        s << total << " outlet" << (total == 1 ? "" : "s") << " (";
        bool first = true;
        for (unsigned int k = 0; k < n_types; ++k)
          if (n[k] > 0)
            {
              s << (first ? "" : ", ") << n[k] << ' ' << names[k];
              first = false;
            }
        s << ')';
      }
    return s.str();
  }



  void
  write_periodicity_csv(const Analysis &analysis, std::ostream &out)
  {
    out << "outlet,cycle,tau_over_T,alpha,mean_flow,mean_pressure,"
           "mean_pressure_periodic,asymptotic_error,cyclic_error,"
           "flow_cyclic_error,pointwise_error,cycles_to_tolerance,"
           "cycles_from_rest,converged,tau_s,observed_tau_s,outlet_type,"
           "not_analysed\n";
    for (const auto &o : analysis.outlets)
      for (const auto &m : o.cycles)
        out << o.name << ',' << m.cycle << ',' << format_number(o.tau_over_T)
            << ',' << format_number(o.alpha) << ','
            << format_number(m.mean_flow) << ','
            << format_number(m.mean_pressure) << ','
            << format_number(m.mean_pressure_periodic) << ','
            << format_number(m.asymptotic_error) << ','
            << format_number(m.cyclic_error) << ','
            << format_number(m.flow_cyclic_error) << ','
            << format_number(m.pointwise_error) << ',' << m.cycles_to_tolerance
            << ',' << o.cycles_from_rest << ','
            << (m.converged ? "true" : "false") << ','
            << format_number(o.model.time_constant()) << ','
            << format_number(o.observed_tau) << ',' << o.model.type_name()
            << ',' << quoted(o.not_analysed) << '\n';
  }



  void
  print_periodicity_report(const Analysis &analysis, std::ostream &out)
  {
    out << outlet_count(analysis) << ", " << analysis.n_cycles
        << " complete cycle" << (analysis.n_cycles == 1 ? "" : "s") << " of "
        << analysis.period << " s, tolerance " << percent(analysis.tolerance)
        << '\n';
    if (analysis.flows_reversed)
      out << "(the history's flows are positive into the model: the outlets' "
             "net mean flow is negative; their signs are reversed)\n";
    if (analysis.n_ignored_samples > 0)
      out << "(the last " << analysis.n_ignored_samples
          << " samples form no complete cycle and are ignored)\n";

    // The last cycle of every outlet.
    const unsigned int last = analysis.n_cycles - 1;
    out << "cycle " << last << ":\n";
    // The name column fits the longest cap name (at least 18 wide).
    std::size_t width = 18;
    for (const auto &o : analysis.outlets)
      width = std::max(width, o.name.size() + 1);
    out << std::left << std::setw(width + 2) << "  outlet" << std::right
        << std::setw(7) << "tau/T" << std::setw(7) << "alpha" << std::setw(14)
        << "mean p" << std::setw(14) << "periodic p" << std::setw(12)
        << "asymptotic" << std::setw(10) << "cyclic" << std::setw(12)
        << "flow cyc." << std::setw(11) << "pointwise" << std::setw(7) << "more"
        << '\n';
    for (const auto &o : analysis.outlets)
      {
        const auto &m = o.cycles[last];
        if (!o.not_analysed.empty())
          {
            out << "  " << std::left << std::setw(width) << o.name
                << " not analysed: " << o.not_analysed << '\n';
            continue;
          }
        out << "  " << std::left << std::setw(width) << o.name << std::right
            << std::fixed << std::setprecision(2) << std::setw(7)
            << o.tau_over_T << std::setw(7) << o.alpha << std::setprecision(1)
            << std::setw(14) << m.mean_pressure << std::setw(14)
            << m.mean_pressure_periodic << std::setw(12)
            << percent(m.asymptotic_error) << std::setw(10)
            << percent(m.cyclic_error) << std::setw(12)
            << percent(m.flow_cyclic_error) << std::setw(11)
            << percent(m.pointwise_error) << std::setw(7)
            << m.cycles_to_tolerance << '\n';
      }
    out << std::defaultfloat;

    if (analysis.n_cycles > 1)
      {
        out << "largest asymptotic / cyclic error over outlets per cycle:\n";
        for (unsigned int n = 0; n < analysis.n_cycles; ++n)
          {
            double asymptotic = 0., cyclic = 0.;
            for (const auto &o : analysis.outlets)
              if (o.not_analysed.empty())
                {
                  asymptotic =
                    std::max(asymptotic, o.cycles[n].asymptotic_error);
                  cyclic = std::max(cyclic, o.cycles[n].cyclic_error);
                }
            out << "  cycle " << std::setw(3) << n << std::setw(12)
                << percent(asymptotic) << std::setw(12)
                << (n == 0 ? "-" : percent(cyclic)) << '\n';
          }
      }

    bool pointwise_missing = false;
    for (const auto &o : analysis.outlets)
      pointwise_missing = pointwise_missing || !o.model.has_periodic_pressure();
    if (pointwise_missing)
      out << "note: a coronary outlet's pointwise limit cycle is not computed; "
             "its asymptotic error compares cycle means, the periodic one "
             "exact (P_v + (Ra1 + Ra2 + Rv1) mean Q), and its tau/T is the "
             "slower of its two time constants\n";
    const bool all_rcr =
      std::all_of(analysis.outlets.begin(),
                  analysis.outlets.end(),
                  [](const OutletAnalysis &o) {
                    return o.model.type == OutletModel::Type::rcr;
                  });
    out << "model time constant: mean " << (all_rcr ? "Rd C" : "tau") << " = "
        << format_number(analysis.mean_tau, 4) << " s (tau/T = "
        << format_number(analysis.mean_tau / analysis.period, 3)
        << ", alpha = " << format_number(analysis.alpha, 3) << ")";
    if (!std::isnan(analysis.observed_tau))
      out << "; observed from the decay of the asymptotic error: "
          << format_number(analysis.observed_tau, 3) << " s";
    out << '\n';
    if (analysis.mean_tau / analysis.period > 1. / std::log(2.))
      out << "note: tau/T > 1/ln 2, so the cyclic error understates the "
             "distance to the periodic state (by alpha)\n";

    // The verdict.
    double       worst = 0.;
    std::string  worst_name;
    unsigned int more = 0;
    for (const auto &o : analysis.outlets)
      {
        const auto &m = o.cycles[last];
        if (!o.not_analysed.empty())
          continue;
        if (m.asymptotic_error >= worst)
          {
            worst      = m.asymptotic_error;
            worst_name = o.name;
          }
        more = std::max(more, m.cycles_to_tolerance);
      }
    const std::string every = analysis.n_analysed == analysis.outlets.size() ?
                                "every outlet" :
                                "every analysed outlet";
    if (analysis.converged)
      out << "Verdict: PERIODIC: " << every << " is within "
          << percent(analysis.tolerance) << " of its periodic state (first in "
          << "cycle " << analysis.first_converged_cycle << "; largest error "
          << percent(worst) << " at " << worst_name << ")\n";
    else if (worst <= analysis.tolerance && analysis.n_cycles == 1)
      out << "Verdict: NOT SHOWN PERIODIC: " << every
          << "'s pressure is within " << percent(analysis.tolerance)
          << " of its periodic state (largest " << percent(worst) << " at "
          << worst_name << "), but the flow criterion needs a second cycle\n";
    else
      out << "Verdict: NOT PERIODIC: the largest asymptotic error is "
          << percent(worst) << " at " << worst_name << "; about " << more
          << " more cycle" << (more == 1 ? "" : "s") << " needed\n";
  }



  std::string
  cycle_progress(const Analysis    &analysis,
                 const unsigned int cycle,
                 const unsigned int maximum_cycles,
                 const double       seconds,
                 const unsigned int cycles_timed,
                 const unsigned int listed)
  {
    std::vector<std::pair<double, std::string>> errors;
    unsigned int                                more = 0;
    for (const auto &o : analysis.outlets)
      if (!o.cycles.empty() && o.not_analysed.empty())
        {
          errors.emplace_back(o.cycles.back().asymptotic_error, o.name);
          more = std::max(more, o.cycles.back().cycles_to_tolerance);
        }
    std::sort(errors.rbegin(), errors.rend());
    const bool   converged = analysis.converged;
    const double per_cycle = seconds / std::max(1u, cycles_timed);
    more = converged ? 0 : std::max(1u, std::min(more, maximum_cycles - cycle));
    std::ostringstream s;
    s << "Cycle " << cycle << " of at most " << maximum_cycles << " done ("
      << std::fixed << std::setprecision(1) << seconds << " s, " << per_cycle
      << " s per cycle): asymptotic error";
    for (std::size_t k = 0; k < errors.size() && k < listed; ++k)
      s << (k == 0 ? " " : ", ") << errors[k].second << ' '
        << percent(errors[k].first);
    if (errors.size() > listed)
      s << ", ... (" << errors.size() - listed << " more outlets)";
    if (converged)
      s << "; periodic";
    else if (cycle >= maximum_cycles)
      s << "; the cycle limit is reached";
    else
      s << "; about " << more << " more cycle" << (more == 1 ? "" : "s") << ", "
        << std::setprecision(0) << more * per_cycle << " s left";
    return s.str();
  }
} // namespace kessel::periodicity
