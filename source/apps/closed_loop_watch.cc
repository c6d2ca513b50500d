#include <deal.II/base/exceptions.h>
#include <deal.II/base/timer.h>

#include <kessel/apps/closed_loop_watch.h>
#include <kessel/base/atomic_file.h>
#include <kessel/base/error_context.h>

#include <cmath>
#include <iomanip>
#include <limits>

namespace kessel::apps
{
  ClosedLoopWatch::ClosedLoopWatch(
    const Settings                        &settings,
    const std::string                     &network_json,
    const std::vector<std::string>        &face_blocks,
    const std::vector<unsigned int>       &face_caps,
    const coupling::LumpedNetworkCoupling &network,
    const std::size_t                      state_column,
    std::ostream                          &log)
    : settings(settings)
    , surrogate(network_json, face_blocks)
    , face_blocks(face_blocks)
    , face_caps(face_caps)
    , state_column(state_column)
    , network_unknowns(network.model().named_unknowns())
  {
    const double n = settings.period / settings.time_step;
    AssertThrow(std::abs(n - std::round(n)) < 1e-6 * n && n >= 2.,
                dealii::ExcMessage(
                  "Navier-Stokes: Run until periodic needs a whole number of "
                  "time steps per cycle of the closed loop (period " +
                  std::to_string(settings.period) + " s, Time step " +
                  std::to_string(settings.time_step) + " s)."));
    steps    = static_cast<unsigned int>(std::round(n));
    substeps = network.substeps_per_step(settings.time_step);
    log << "Closed loop: periodicity of the whole loop, the 3D model's 0D "
           "stand-in fitted after every cycle and its loop shot to its "
           "limit cycle ("
        << substeps << " network step" << (substeps == 1 ? "" : "s")
        << " per 3D step)\n";
  }



  unsigned int
  ClosedLoopWatch::steps_per_cycle() const
  {
    return steps;
  }



  void
  ClosedLoopWatch::add_row(const std::vector<double> &row)
  {
    // A second sample at the same time (the state after a surrogate-Newton
    // step) replaces the first.
    if (!rows.empty() &&
        std::abs(rows.back()[0] - row[0]) < 1e-9 * settings.period)
      rows.back() = row;
    else
      rows.push_back(row);
  }



  bool
  ClosedLoopWatch::cycle_completed(
    const unsigned int                     cycle,
    const coupling::LumpedNetworkCoupling &network,
    std::ostream                          &log)
  {
    dealii::Timer timer;
    const double  end = rows.empty() ? 0. : rows.back()[0];
    // The cycle's rows: from its start to its end.
    const double                     eps = 1e-9 * settings.period;
    std::vector<std::vector<double>> cycle_rows, previous_rows;
    for (const auto &row : rows)
      {
        if (row[0] >= end - settings.period - eps)
          cycle_rows.push_back(row);
        if (row[0] >= end - 2. * settings.period - eps &&
            row[0] <= end - settings.period + eps)
          previous_rows.push_back(row);
      }
    // The cycle's rows stay for the next one's flow comparison.
    rows = cycle_rows;
    cycle_distance.push_back(std::numeric_limits<double>::quiet_NaN());
    if (cycle_rows.size() != steps + 1)
      {
        log << "Cycle " << cycle
            << ": seen in part (a resumed run), not measured\n";
        return false;
      }

    // The stand-in fitted to the cycle, then its loop shot from the
    // network's state at the cycle's end.
    const unsigned int               k = face_blocks.size();
    std::vector<std::vector<double>> flows(k), pressures(k);
    // A network unknown's column in the history rows.
    const auto column_of = [&](const std::string &name) {
      for (unsigned int j = 0; j < network_unknowns.size(); ++j)
        if (network_unknowns[j].first == name)
          return state_column + j;
      AssertThrow(false, dealii::ExcMessage("no unknown " + name));
      return std::size_t(0);
    };
    std::vector<std::size_t> pressure_column(k);
    for (unsigned int i = 0; i < k; ++i)
      pressure_column[i] =
        column_of("pressure:" + surrogate.face_connection(i));
    for (const auto &row : cycle_rows)
      for (unsigned int i = 0; i < k; ++i)
        {
          flows[i].push_back(row[1 + 2 * face_caps[i]]);
          pressures[i].push_back(row[pressure_column[i]]);
        }
    Record record;
    record.cycle   = cycle;
    const auto fit = surrogate.fit(flows, pressures, settings.period / steps);
    record.resistance = fit.resistance;
    record.inductance = fit.inductance;
    try
      {
        prediction =
          surrogate.predict(fit, steps * substeps + 1, network.named_rates());
      }
    catch (const std::exception &e)
      {
        prediction.reset();
        log << "Cycle " << cycle
            << ": the shooting of the closed loop did not converge ("
            << base::error_message(e) << "): not measured\n";
        record.distance = std::numeric_limits<double>::quiet_NaN();
        records.push_back(record);
        return false;
      }

    // The cycle against the limit cycle at the 3D steps: the chambers'
    // pressures and volumes by their distance to it. The face flows of the
    // stand-in loop differ from the 3D model's by the stand-in's own error
    // (an R-L fit of the 3D model's impedance; 6 % of the peak flow on the
    // pipe), which no number of cycles removes: they are reported, and the
    // face flows are judged by their cyclic error instead, as the outlets'
    // flows of an open model are.
    lumped::LimitCycle chambers = prediction->cycle, faces_cycle;
    chambers.unknowns.clear();
    chambers.samples.clear();
    faces_cycle = chambers;
    std::vector<std::vector<double>> chamber_samples, face_samples;
    for (unsigned int u = 0; u < prediction->cycle.unknowns.size(); ++u)
      {
        const auto         &unknown = prediction->cycle.unknowns[u];
        const std::size_t   column  = column_of(unknown.first);
        std::vector<double> run, thinned;
        for (unsigned int n = 0; n <= steps; ++n)
          {
            run.push_back(cycle_rows[n][column]);
            thinned.push_back(prediction->cycle.samples[u][n * substeps]);
          }
        bool is_face = false;
        for (unsigned int i = 0; i < k; ++i)
          is_face |= unknown.first == "flow:" + surrogate.face_connection(i);
        auto &target = is_face ? faces_cycle : chambers;
        target.unknowns.push_back(unknown);
        target.samples.push_back(thinned);
        (is_face ? face_samples : chamber_samples).push_back(run);
      }
    const double chamber_distance = chambers.distance(chamber_samples);
    const double stand_in_error =
      face_samples.empty() ? 0. : faces_cycle.distance(face_samples);
    // The face flows' cyclic error, defined as the outlets' of an open
    // model (doc/periodicity.md): the mean over the cycle of
    // |Q_n - Q_{n-1}| over the flow's range (or its mean, if larger), the
    // largest over the faces; the 3D cap flows, which the surrogate-Newton
    // step does not touch. Not known for a first cycle.
    double flow_error = std::numeric_limits<double>::infinity();
    if (previous_rows.size() == steps + 1)
      {
        flow_error = 0.;
        for (unsigned int i = 0; i < k; ++i)
          {
            const std::size_t c = 1 + 2 * face_caps[i];
            double lo = cycle_rows[1][c], hi = lo, mean = 0., diff = 0.;
            for (unsigned int n = 1; n <= steps; ++n)
              {
                const double q = cycle_rows[n][c];
                lo             = std::min(lo, q);
                hi             = std::max(hi, q);
                mean += q / steps;
                diff += std::abs(q - previous_rows[n][c]) / steps;
              }
            const double scale = std::max(hi - lo, std::abs(mean));
            flow_error = std::max(flow_error, scale > 0. ? diff / scale : 0.);
          }
      }
    const double d = std::max(chamber_distance, flow_error);
    // A start already on the limit cycle takes no Newton step and gives no
    // multipliers: the last cycle's stand for it.
    double mu = prediction->cycle.slowest_multiplier;
    for (auto r = records.rbegin(); mu == 0. && r != records.rend(); ++r)
      mu = r->multiplier;
    cycle_distance.back()   = d;
    record.distance         = d;
    record.chamber_distance = chamber_distance;
    record.flow_error       = flow_error;
    record.stand_in_error   = stand_in_error;
    record.multiplier       = mu;
    record.tau_over_t       = mu > 0. && mu < 1. ?
                                -1. / std::log(mu) :
                                std::numeric_limits<double>::infinity();
    record.iterations       = prediction->cycle.iterations;
    records.push_back(record);

    const bool periodic = d <= settings.tolerance;
    log << "Cycle " << cycle << " of at most " << settings.maximum_cycles
        << " done: chambers' distance to the loop's limit cycle "
        << std::scientific << std::setprecision(3) << chamber_distance
        << ", face flows' cyclic error ";
    if (std::isfinite(flow_error))
      log << flow_error;
    else
      log << "- (a first cycle)";
    log << std::defaultfloat << " (tolerance " << settings.tolerance
        << "), tau/T " << std::setprecision(3) << record.tau_over_t << " (|mu| "
        << mu << "), the 3D model's stand-in";
    for (unsigned int i = 0; i < k; ++i)
      if (i != surrogate.inlet())
        log << ' ' << face_blocks[i] << ": R " << std::setprecision(4)
            << fit.resistance[i] << " dyn s/cm^5, L " << fit.inductance[i]
            << " g/cm^4";
    log << " (its face flows within " << std::setprecision(2) << stand_in_error
        << " of the 3D model's); shooting " << record.iterations
        << " Newton iterations, " << std::setprecision(3) << timer.wall_time()
        << " s\n";
    if (periodic)
      log << "Periodic after " << cycle
          << " cardiac cycles (closed loop: the chambers' distance to the "
             "limit cycle and the face flows' cyclic error "
          << std::scientific << std::setprecision(3) << d << std::defaultfloat
          << " <= " << settings.tolerance << ")\n";
    else if (mu > 0. && mu < 1. && chamber_distance > settings.tolerance)
      log << "  predicted from the slowest Floquet multiplier: periodic "
             "after about "
          << cycle + std::max(0.,
                              std::ceil(std::log(settings.tolerance /
                                                 chamber_distance) /
                                        std::log(mu)))
          << " cycles without a surrogate-Newton step\n";
    return periodic;
  }



  bool
  ClosedLoopWatch::accelerate(coupling::LumpedNetworkCoupling &network,
                              std::ostream                    &log)
  {
    if (!settings.acceleration || !prediction)
      return false;
    network.set_named_state(prediction->start);
    log << "Surrogate-Newton step: the closed loop's network starts the "
           "next cycle on the stand-in loop's limit cycle\n";
    return true;
  }



  void
  ClosedLoopWatch::write_results(const std::string &directory) const
  {
    base::AtomicFile file(directory + "/closed_loop_periodicity.csv");
    auto            &out = file.stream();
    out << "cycle,distance,chamber_distance,flow_cyclic_error,"
           "stand_in_flow_error,tau_over_T,slowest_multiplier,"
           "shooting_iterations";
    for (unsigned int i = 0; i < face_blocks.size(); ++i)
      if (i != surrogate.inlet())
        out << ",R_" << face_blocks[i] << ",L_" << face_blocks[i];
    out << '\n' << std::setprecision(8);
    for (const auto &r : records)
      {
        out << r.cycle << ',' << r.distance << ',' << r.chamber_distance << ','
            << r.flow_error << ',' << r.stand_in_error << ',' << r.tau_over_t
            << ',' << r.multiplier << ',' << r.iterations;
        for (unsigned int i = 0; i < face_blocks.size(); ++i)
          if (i != surrogate.inlet())
            out << ',' << r.resistance[i] << ',' << r.inductance[i];
        out << '\n';
      }
    file.commit();
  }
} // namespace kessel::apps
