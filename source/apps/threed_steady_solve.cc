// The steady 3D solve of the steady start and the pressure calibration
// (ThreeDRun::steady_solve).
#include <kessel/apps/threed_run.h>
#include <kessel/coupling/linear_outlet.h>
#include <kessel/coupling/lumped_outlet.h>
#include <kessel/initial/steady_start.h>

namespace kessel::apps
{
  initial::SteadyStart
  ThreeDRun::steady_solve(Simulation &simulation, std::ostream &log) const
  {
    auto                   &solver = *simulation.solver;
    const auto             &faces  = simulation.mesh.serial.faces;
    const base::TimeSeries &table  = inflow_table;
    const double            mean   = table.time_average();
    // The solver's outward-normal convention: inflow is negative.
    const threed::FlowWaveform waveform(
      base::TimeSeries(inflow_positive_into_model ? -mean : mean), false, 0);
    auto steady_inflow_profile =
      std::make_shared<threed::InflowProfile>(simulation.mesh.serial,
                                              simulation.inlet_id,
                                              profile == "plug" ?
                                                threed::ProfileType::plug :
                                                threed::ProfileType::parabolic,
                                              waveform,
                                              flow.density,
                                              flow.viscosity);
    std::map<unsigned int, std::shared_ptr<coupling::OutletModel>> steady;
    for (const auto &[id, model] : simulation.outlets)
      if (auto *rcr = dynamic_cast<coupling::RCROutlet *>(model.get()))
        steady[id] = std::make_shared<coupling::ResistanceOutlet>(
          base::TimeSeries(rcr->parameters.proximal_resistance +
                           rcr->parameters.distal_resistance),
          base::TimeSeries(rcr->parameters.mean_distal_pressure()));
      else if (auto *network =
                 dynamic_cast<coupling::LinearNetworkOutlet *>(model.get()))
        {
          // A network at constant flow: its DC resistance and pressure.
          const auto  &l  = network->system;
          const auto   s  = l.sources_at(0.);
          const double P0 = l.output(l.steady_state(0., s), 0., s);
          const double P1 = l.output(l.steady_state(1., s), 1., s);
          steady[id]      = std::make_shared<coupling::ResistanceOutlet>(
            base::TimeSeries(P1 - P0), base::TimeSeries(P0));
        }
      else
        AssertThrow(
          dynamic_cast<coupling::LumpedOutlet *>(model.get()) == nullptr,
          dealii::ExcMessage(
            "Initial condition steady: the outlet '" + faces.at(id).name +
            "' is a nonlinear LPN network (valves, stenosis terms), "
            "which has no steady resistance; start from zero, or from 1d "
            "without Pressure calibration."));
    initial::SteadyStartOptions options;
    options.time_step = steady_time_step > 0. ? steady_time_step :
                        table.is_constant()   ? 1. :
                                                table.period();
    options.max_steps = steady_maximum_steps;
    options.tolerance = steady_tolerance;
    log << "Initial condition: steady flow " << std::abs(mean) << " cm^3/s\n";
    return initial::steady_start(solver,
                                 steady_inflow_profile,
                                 steady,
                                 simulation.inflow,
                                 simulation.outlets,
                                 simulation.inlet_id,
                                 flow.time_step,
                                 options,
                                 log);
  }
} // namespace kessel::apps
