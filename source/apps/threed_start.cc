// The initial conditions of a 3D run (ThreeDRun::apply_initial_condition).
#include <deal.II/base/mpi.h>

#include <kessel/apps/threed_run.h>
#include <kessel/base/mpi_session.h>
#include <kessel/initial/oned_start.h>
#include <kessel/initial/steady_start.h>
#include <kessel/network/builtin_models.h>

#include <cmath>

namespace kessel::apps
{
  namespace
  {
    /// Mean of a periodic table over its period (trapezoidal rule, the
    /// table's own linear interpolation); the value of a constant one.
    double
    mean_flow(const base::TimeSeries &table)
    {
      if (table.is_constant())
        return table.value(0.);
      const auto &t   = table.times();
      const auto &q   = table.values();
      double      sum = 0.;
      for (std::size_t i = 0; i + 1 < t.size(); ++i)
        sum += 0.5 * (q[i] + q[i + 1]) * (t[i + 1] - t[i]);
      return sum / (t.back() - t.front());
    }
  } // namespace



  network::Centerline
  ThreeDRun::initial_centerline() const
  {
    if (!centerline_file.empty())
      return network::read_centerline(centerline_file);
    AssertThrow(network::is_builtin_model(mesh.source) ||
                  mesh.source == "hex-cylinder",
                dealii::ExcMessage(
                  "Initial condition: Type = 1d needs a Centerline file for "
                  "the mesh '" +
                  mesh.source + "' (only built-in models have one)."));
    auto geometry = mesh.geometry;
    geometry.model =
      mesh.source == "hex-cylinder" ? std::string("cylinder") : mesh.source;
    return geometry.centerline();
  }



  initial::OneDStartOptions
  ThreeDRun::oned_start_options() const
  {
    AssertThrow(!inflow_file.empty(),
                dealii::ExcMessage("Initial condition: Type = 1d needs a "
                                   "periodic inflow File."));
    initial::OneDStartOptions options;
    options.network                            = reduced;
    options.network.inflow_file                = inflow_file;
    options.network.inflow_positive_into_model = inflow_positive_into_model;
    options.network.outlets =
      network::parse_outlet_conditions(outlet_conditions);
    options.network.density   = flow.density;
    options.network.viscosity = flow.viscosity;
    options.tolerance         = oned_tolerance;
    options.maximum_cycles    = oned_maximum_cycles;
    options.output_directory  = output_directory + "/initial";
    return options;
  }



  std::map<std::string, double>
  ThreeDRun::apply_initial_condition(Simulation   &simulation,
                                     std::ostream &log) const
  {
    auto          &solver = *simulation.solver;
    const MPI_Comm comm   = simulation.mesh.triangulation->get_communicator();
    const auto    &faces  = simulation.mesh.serial.faces;
    std::map<std::string, coupling::RCROutlet *> rcrs;
    for (const auto &[id, model] : simulation.outlets)
      if (auto *rcr = dynamic_cast<coupling::RCROutlet *>(model.get()))
        rcrs[faces.at(id).name] = rcr;
    std::map<std::string, double> pc;
    for (const auto &[name, rcr] : rcrs)
      pc[name] = rcr->capacitor_pressure();
    if (initial_condition == "zero")
      return pc;

    if (initial_condition == "steady")
      {
        const base::TimeSeries table = inflow_file.empty() ?
                                         base::TimeSeries(steady_inflow) :
                                         base::read_time_series(inflow_file);
        const double           mean  = mean_flow(table);
        // The solver's outward-normal convention: inflow is negative.
        const threed::FlowWaveform waveform(
          base::TimeSeries(inflow_positive_into_model ? -mean : mean),
          false,
          0);
        auto steady_inflow_profile = std::make_shared<threed::InflowProfile>(
          simulation.mesh.serial,
          simulation.inlet_id,
          profile == "plug" ? threed::ProfileType::plug :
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
              base::TimeSeries(rcr->parameters.distal_pressure));
        initial::SteadyStartOptions options;
        options.time_step = steady_time_step > 0. ? steady_time_step :
                            table.is_constant()   ? 1. :
                                                    table.period();
        options.max_steps = steady_maximum_steps;
        options.tolerance = steady_tolerance;
        log << "Initial condition: steady flow " << std::abs(mean)
            << " cm^3/s\n";
        const auto result = initial::steady_start(solver,
                                                  steady_inflow_profile,
                                                  steady,
                                                  simulation.inflow,
                                                  simulation.outlets,
                                                  simulation.inlet_id,
                                                  flow.time_step,
                                                  options,
                                                  log);
        // Charge each capacitor to its steady pressure Pd + Rd Q.
        for (unsigned int k = 0; k < solver.cap_names().size(); ++k)
          {
            const auto rcr = rcrs.find(solver.cap_names()[k]);
            if (rcr == rcrs.end())
              continue;
            const auto &r = rcr->second->parameters;
            pc[rcr->first] =
              r.distal_pressure + r.distal_resistance * result.flows[k];
            rcr->second->set_capacitor_pressure(pc[rcr->first]);
          }
        return pc;
      }

    AssertThrow(initial_condition == "1d",
                dealii::ExcMessage("Unknown initial condition '" +
                                   initial_condition + "'."));
    const auto         &serial = simulation.mesh.serial;
    std::vector<double> values(4 * serial.points.size());
    std::vector<double> capacitors(rcrs.size());
    base::on_root(comm, [&]() {
      const auto options = oned_start_options();
      const auto start =
        initial::compute_oned_start(serial, initial_centerline(), options, log);
      AssertThrow(start.oned_periodic,
                  dealii::ExcMessage(
                    "Initial condition: the 1D model is not periodic after "
                    "its 1D maximum cycles (" +
                    std::to_string(start.oned_cycles) +
                    "); raise them or the 1D periodicity tolerance."));
      for (std::size_t j = 0; j < start.fields.size(); ++j)
        for (unsigned int c = 0; c < 4; ++c)
          values[4 * j + c] = start.fields[j][c];
      unsigned int k = 0;
      for (const auto &[name, rcr] : rcrs)
        {
          const auto p = start.capacitor_pressures.find(name);
          AssertThrow(p != start.capacitor_pressures.end(),
                      dealii::ExcMessage("Initial condition: the 1D model "
                                         "has no RCR outlet '" +
                                         name + "'."));
          capacitors[k++] = p->second;
        }
    });
    MPI_Bcast(values.data(), values.size(), MPI_DOUBLE, 0, comm);
    MPI_Bcast(capacitors.data(), capacitors.size(), MPI_DOUBLE, 0, comm);
    std::vector<dealii::Tensor<1, 4>> fields(serial.points.size());
    for (std::size_t j = 0; j < fields.size(); ++j)
      for (unsigned int c = 0; c < 4; ++c)
        fields[j][c] = values[4 * j + c];
    solver.set_initial_condition(initial::NodalFunction(serial.points, fields));
    unsigned int k = 0;
    for (const auto &[name, rcr] : rcrs)
      {
        pc[name] = capacitors[k++];
        rcr->set_capacitor_pressure(pc[name]);
      }
    log << "Initial condition: the periodic 1D solution mapped onto the "
           "mesh; capacitor pressures from the 1D outlets\n";
    return pc;
  }
} // namespace kessel::apps
