#include <deal.II/base/exceptions.h>

#include <kessel/periodicity/closed_loop.h>

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace kessel::periodicity
{
  ClosedLoopMonitor::ClosedLoopMonitor(lumped::Model &model,
                                       const double   tolerance)
    : model(model)
    , tolerance(tolerance)
    , unknowns(lumped::closed_loop_unknowns(model))
    , cycle_samples(unknowns.size())
  {}



  void
  ClosedLoopMonitor::add_state(const lumped::State &state)
  {
    for (unsigned int k = 0; k < unknowns.size(); ++k)
      cycle_samples[k].push_back(state.y[unknowns[k].second]);
  }



  bool
  ClosedLoopMonitor::cycle_completed(const lumped::State &state)
  {
    failure.clear();
    if (!cycle)
      // Shooting from the end of the first cycle (or of the first after a
      // restart). If it does not converge, the run goes on and shoots
      // again from the next cycle's end, closer to the limit cycle.
      try
        {
          cycle = lumped::find_limit_cycle(model, state);
        }
      catch (const std::exception &e)
        {
          failure = e.what();
          cycle_distances.push_back(std::numeric_limits<double>::quiet_NaN());
          for (auto &s : cycle_samples)
            s.erase(s.begin(), s.end() - 1);
          return false;
        }
    // A cycle seen in part (a resumed run) is not measured.
    if (cycle_samples.empty() ||
        cycle_samples[0].size() == cycle->samples[0].size())
      cycle_distances.push_back(cycle->distance(cycle_samples));
    // The next cycle starts with this one's last state.
    for (auto &s : cycle_samples)
      s.erase(s.begin(), s.end() - 1);
    return !cycle_distances.empty() && cycle_distances.back() <= tolerance;
  }



  const std::vector<double> &
  ClosedLoopMonitor::distances() const
  {
    return cycle_distances;
  }



  const std::optional<lumped::LimitCycle> &
  ClosedLoopMonitor::limit_cycle() const
  {
    return cycle;
  }



  bool
  ClosedLoopMonitor::converged() const
  {
    return !cycle_distances.empty() && cycle_distances.back() <= tolerance;
  }



  void
  ClosedLoopMonitor::print_report(std::ostream &log) const
  {
    if (!cycle)
      return;
    std::ostringstream s;
    const double       T = model.period;
    s << "Closed loop (no prescribed inflow): periodicity of the whole loop\n"
      << "  limit cycle by shooting on the phase-0 state: " << cycle->iterations
      << " Newton iterations, error " << std::scientific << std::setprecision(1)
      << cycle->history.back() << std::defaultfloat << ", " << cycle->n_neutral
      << " conserved quantit" << (cycle->n_neutral == 1 ? "y" : "ies")
      << " (blood volume) kept\n";
    if (cycle->slowest_multiplier > 0.)
      s << "  slowest Floquet multiplier |mu| = " << std::setprecision(4)
        << cycle->slowest_multiplier << ": tau = " << cycle->time_constant
        << " s, tau/T = " << cycle->time_constant / T << '\n';
    s << "  distance to the limit cycle (chamber pressures and volumes, "
         "relative):\n";
    for (std::size_t n = 0; n < cycle_distances.size(); ++n)
      s << "    cycle " << std::setw(3) << n + 1 << "  " << std::scientific
        << std::setprecision(2) << cycle_distances[n] << std::defaultfloat
        << '\n';
    if (!cycle_distances.empty() && cycle->slowest_multiplier > 0. &&
        cycle_distances[0] > tolerance)
      s << "  predicted from cycle 1 and |mu|: periodic (<= " << tolerance
        << ") after "
        << 1 + static_cast<int>(
                 std::ceil(std::log(tolerance / cycle_distances[0]) /
                           std::log(cycle->slowest_multiplier)))
        << " cycles\n";
    log << s.str();
  }



  void
  ClosedLoopMonitor::write_csv(std::ostream &out) const
  {
    out << "cycle,distance\n";
    for (std::size_t n = 0; n < cycle_distances.size(); ++n)
      out << n + 1 << ',' << std::setprecision(10) << cycle_distances[n]
          << '\n';
  }
} // namespace kessel::periodicity
