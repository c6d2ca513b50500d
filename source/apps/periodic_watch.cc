#include <deal.II/base/exceptions.h>

#include <kessel/apps/periodic_watch.h>
#include <kessel/base/atomic_file.h>
#include <kessel/coupling/linear_outlet.h>
#include <kessel/initial/outlet_shooting.h>
#include <kessel/initial/star_network.h>
#include <kessel/periodicity/report.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace kessel::apps
{
  namespace
  {
    /// Sets @p outlet's states from @p x, from index @p i on (advanced past
    /// them); returns the change of the outlet pressure at a fixed flow
    /// (c.dx).
    double
    set_outlet_state(coupling::OutletModel     &outlet,
                     const std::vector<double> &x,
                     std::size_t               &i)
    {
      if (auto *rcr = dynamic_cast<coupling::RCROutlet *>(&outlet))
        {
          const double jump = x[i] - rcr->capacitor_pressure();
          rcr->set_capacitor_pressure(x[i++]);
          return jump;
        }
      auto &network = dynamic_cast<coupling::LinearNetworkOutlet &>(outlet);
      dealii::Vector<double> state(network.state().size());
      double                 jump = 0.;
      for (unsigned int j = 0; j < state.size(); ++j)
        {
          state[j] = x[i++];
          jump += network.system.c[j] * (state[j] - network.state()[j]);
        }
      network.set_state(state);
      return jump;
    }
  } // namespace



  PeriodicWatch::PeriodicWatch(
    const Settings                                       &settings,
    const std::vector<std::string>                       &caps,
    const network::OutletConditions                      &conditions,
    const std::map<std::string, coupling::OutletModel *> &models,
    std::ostream                                         &log)
    : settings(settings)
    , n_caps(caps.size())
  {
    const double period = settings.period;
    const double ratio  = period / settings.time_step;
    steps               = static_cast<unsigned int>(std::round(ratio));
    AssertThrow(steps > 0 && std::abs(ratio - steps) < 1e-6 * ratio,
                dealii::ExcMessage(
                  "Navier-Stokes: Run until periodic needs a whole number of "
                  "time steps per cycle; the period " +
                  std::to_string(period) + " s is " + std::to_string(ratio) +
                  " time steps."));
    std::vector<periodicity::Monitor::Outlet> outlets;
    for (unsigned int k = 0; k < caps.size(); ++k)
      {
        const auto c = conditions.find(caps[k]);
        if (c == conditions.end())
          continue;
        if (c->second.type == "RCR")
          outlets.push_back({c->first, c->second.rcr()});
        else if (c->second.type == "LPN")
          {
            // The network the run steps (read once, with the outlets).
            const auto  m = models.find(c->first);
            const auto *network =
              m == models.end() ?
                nullptr :
                dynamic_cast<const coupling::LinearNetworkOutlet *>(m->second);
            if (network != nullptr)
              outlets.push_back(
                {c->first,
                 periodicity::OutletModel::make_network(network->system,
                                                        period)});
            else
              // Not linear: its cycle by shooting.
              outlets.push_back(
                {c->first,
                 periodicity::OutletModel::make_nonlinear_network(
                   c->second.lpn_file, c->second.lpn_inlet)});
          }
        else if (c->second.type == "CORONARY")
          outlets.push_back(
            {c->first,
             periodicity::OutletModel::make_coronary(c->second.coronary())});
        else
          continue;
        watched.push_back(k);
      }
    monitor.emplace(outlets, period, settings.tolerance);

    const bool linear =
      std::all_of(outlets.begin(), outlets.end(), [](const auto &o) {
        return o.model.is_linear();
      });
    if (linear)
      for (const auto &o : outlets)
        networks.push_back(o.model.linear_system());
    const bool star =
      !networks.empty() && std::all_of(networks.begin(),
                                       networks.end(),
                                       [](const auto &l) { return l.d > 0.; });
    if (star)
      {
        // The whole outlet system's slowest mode: the star network of the
        // watched outlets (doc/initial.md); a deformable wall stores volume
        // at its centre (doc/threed.md, Deformable walls).
        const auto predict = [&](const std::string &what, const double tau) {
          log << what << ": slowest time constant " << std::setprecision(4)
              << tau << " s (tau/T " << std::setprecision(3) << tau / period
              << "); from rest about "
              << std::ceil(-tau / period * std::log(settings.tolerance))
              << " cycles to the tolerance\n"
              << std::defaultfloat;
        };
        const auto   taus = initial::star_time_constants(networks, 0.);
        const double tau  = taus.empty() ? 0. : taus.front();
        const double wall = settings.wall_compliance;
        if (tau > 0.)
          predict("Outlet system (star network of the watched outlets)", tau);
        if (tau > 0. && wall > 0.)
          {
            std::ostringstream title;
            title << "With the wall's compliance " << std::setprecision(4)
                  << wall << " cm^5/dyn at its centre";
            predict(title.str(),
                    initial::star_time_constants(networks, wall).front());
          }
      }
    if (settings.acceleration == "surrogate-newton" && !linear)
      {
        log << "Warning: the surrogate-Newton outlet step needs linear "
               "outlet networks (a watched LPN has valves or stenosis "
               "terms); it is not applied\n";
        return;
      }
    if (settings.acceleration != "surrogate-newton" || networks.empty())
      return;
    if (!star)
      {
        log << "Warning: the surrogate-Newton outlet step needs a series "
               "resistance (Rp, Ra1) > 0 at every watched outlet; it is not "
               "applied\n";
        return;
      }
    // A deformable wall: its pressure is the star's centre state.
    if (settings.wall_compliance > 0.)
      log << "Outlet state acceleration: the wall's pressure V/C_w is shot "
             "with the outlets' states (the star with the wall's compliance "
             "at its centre)\n";
    shooting.emplace(networks, period, settings.wall_compliance);
    for (const unsigned int k : watched)
      shot.push_back(models.at(caps[k]));
  }



  void
  PeriodicWatch::couple_wall(std::function<double()>     volume,
                             std::function<void(double)> shift)
  {
    wall_volume = std::move(volume);
    shift_wall  = std::move(shift);
  }



  std::vector<double>
  PeriodicWatch::outlet_states() const
  {
    std::vector<double> x;
    for (const auto *o : shot)
      if (const auto *rcr = dynamic_cast<const coupling::RCROutlet *>(o))
        x.push_back(rcr->capacitor_pressure());
      else if (const auto *network =
                 dynamic_cast<const coupling::LinearNetworkOutlet *>(o))
        x.insert(x.end(), network->state().begin(), network->state().end());
    // The wall's pressure, the star's centre (with the surrogate-Newton
    // step only: its shooting has the extra state).
    if (!shot.empty() && settings.wall_compliance > 0.)
      {
        AssertThrow(wall_volume,
                    dealii::ExcMessage("PeriodicWatch: a wall compliance "
                                       "without couple_wall()."));
        x.push_back(wall_volume() / settings.wall_compliance);
      }
    return x;
  }



  void
  PeriodicWatch::start_cycle(const std::vector<double> &saved)
  {
    start = outlet_states();
    if (!saved.empty() && saved.size() == start.size())
      start = saved;
  }



  void
  PeriodicWatch::add_row(const std::vector<double> &row)
  {
    std::vector<double> flows, pressures;
    for (const unsigned int k : watched)
      {
        flows.push_back(row[1 + 2 * k]);
        pressures.push_back(row[2 + 2 * k]);
      }
    monitor->add_sample(row[0], flows, pressures);
    if (!cycle.empty() && cycle.back().first == row[0])
      cycle.back().second = flows;
    else
      cycle.emplace_back(row[0], flows);
    if (cycle.size() > steps + 1)
      cycle.erase(cycle.begin());
  }



  bool
  PeriodicWatch::cycle_completed(const unsigned int cycle,
                                 const unsigned int cycles_here,
                                 const double       seconds,
                                 std::ostream      &log)
  {
    const bool  periodic = monitor->cycle_completed();
    const auto &a        = monitor->analysis();
    log << periodicity::cycle_progress(
             a, cycle, settings.maximum_cycles, seconds, cycles_here)
        << '\n';
    periodicity::print_periodicity_report(a, log);
    return periodic;
  }



  std::vector<double>
  PeriodicWatch::accelerate(std::ostream &log)
  {
    if (!shooting)
      return {};
    const std::vector<double> end = outlet_states();
    // The fitted star has no wall: with one, the star of its compliance.
    bool whole = cycle.size() == steps + 1 && settings.wall_compliance == 0.;
    for (std::size_t i = 1; whole && i < cycle.size(); ++i)
      whole = std::abs(cycle[i].first - cycle[i - 1].first -
                       settings.time_step) < 1e-6 * settings.time_step;
    if (whole)
      {
        // The star network with the 3D branches fitted to this cycle's cap
        // flows, stepped like the run.
        const initial::StarNetwork       star(networks,
                                        cycle.front().first,
                                        settings.time_step,
                                        steps);
        std::vector<std::vector<double>> flows;
        for (const auto &sample : cycle)
          flows.push_back(sample.second);
        const auto fit = star.fit(start, flows);
        log << "Outlet state acceleration: star network fitted to the "
               "cycle's cap flows (RMS misfit "
            << std::setprecision(3) << 100. * fit.misfit_before << " % -> "
            << 100. * fit.misfit_after
            << " %); branch R (dyn s/cm^5), L (g/cm^4), dP (dyn/cm^2):";
        for (unsigned int k = 0; k < fit.branches.resistance.size(); ++k)
          log << ' ' << std::setprecision(4) << fit.branches.resistance[k]
              << '/' << fit.branches.inertance[k] << '/'
              << fit.branches.pressure_drop[k];
        log << '\n' << std::defaultfloat;
        start = initial::OutletShooting(star.cycle_map(fit.branches))
                  .step(start, end);
      }
    else
      start = shooting->step(start, end);
    cycle.erase(cycle.begin(),
                cycle.end() - std::min<std::size_t>(1, cycle.size()));
    log << "Outlet state acceleration: outlet states";
    std::vector<double> jump(n_caps, 0.);
    std::size_t         i = 0;
    for (unsigned int k = 0; k < shot.size(); ++k)
      {
        // The cap pressure moves with the outlet's states.
        const std::size_t first = i;
        jump[watched[k]]        = set_outlet_state(*shot[k], start, i);
        for (std::size_t j = first; j < i; ++j)
          log << ' ' << std::setprecision(6) << end[j] << " -> " << start[j];
      }
    if (i < start.size())
      {
        // The wall's pressure: its volume moves with it.
        log << "; wall " << std::setprecision(6) << end[i] << " -> "
            << start[i];
        shift_wall(start[i] - end[i]);
      }
    log << " dyn/cm^2\n" << std::defaultfloat;
    return jump;
  }



  void
  PeriodicWatch::write_results(const std::string   &directory,
                               const ThreeDHistory &history,
                               const bool           periodic,
                               std::ostream        &log) const
  {
    base::AtomicFile table(directory + "/periodicity.csv");
    periodicity::write_periodicity_csv(monitor->analysis(), table.stream());
    table.commit();
    // The last complete cycle (both ends) as the periodic result.
    base::AtomicFile cycle(directory + "/periodic_cycle.csv");
    history.write_header(cycle.stream());
    // One row per time: the state after a jump.
    std::vector<const std::vector<double> *> rows;
    for (const auto &row : history.rows())
      {
        if (!rows.empty() && (*rows.back())[0] == row[0])
          rows.pop_back();
        rows.push_back(&row);
      }
    const std::size_t n_columns = history.n_columns();
    const std::size_t cycles    = (rows.size() - 1) / steps;
    for (std::size_t i = (cycles - 1) * steps; i < rows.size(); ++i)
      {
        for (std::size_t j = 0; j < n_columns; ++j)
          cycle.stream() << (j > 0 ? "," : "") << (*rows[i])[j];
        cycle.stream() << '\n';
      }
    cycle.commit();
    if (periodic)
      log << "Periodic after " << cycles
          << " cardiac cycles: the last one is in periodic_cycle.csv\n";
    else
      log << "Not periodic after the maximum of " << settings.maximum_cycles
          << " cardiac cycles (the last one is in periodic_cycle.csv)\n";
  }
} // namespace kessel::apps
