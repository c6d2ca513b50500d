#include <deal.II/base/exceptions.h>

#include <kessel/periodicity/monitor.h>

namespace kessel::periodicity
{
  Monitor::Monitor(const std::vector<Outlet> &outlets,
                   const double               period,
                   const double               tolerance,
                   const double               t_start)
    : period(period)
    , tolerance(tolerance)
    , t_start(t_start)
  {
    AssertThrow(!outlets.empty(),
                dealii::ExcMessage("Running until periodic needs at least one "
                                   "RCR outlet, whose time constant sets the "
                                   "periodic state."));
    for (const auto &o : outlets)
      history.push_back({o.name, o.model, {}, {}});
  }



  void
  Monitor::add_sample(const double               time,
                      const std::vector<double> &flows,
                      const std::vector<double> &pressures)
  {
    Assert(flows.size() == history.size() && pressures.size() == history.size(),
           dealii::ExcInternalError());
    sample_times.push_back(time);
    for (std::size_t i = 0; i < history.size(); ++i)
      {
        history[i].flow.push_back(flows[i]);
        history[i].pressure.push_back(pressures[i]);
      }
  }



  bool
  Monitor::cycle_completed()
  {
    latest = analyse(sample_times, history, period, tolerance, t_start);
    return latest.converged;
  }



  const Analysis &
  Monitor::analysis() const
  {
    return latest;
  }



  const std::vector<double> &
  Monitor::times() const
  {
    return sample_times;
  }
} // namespace kessel::periodicity
