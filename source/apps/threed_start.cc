// The initial conditions of a 3D run (ThreeDRun::apply_initial_condition).
#include <deal.II/base/mpi.h>

#include <kessel/apps/threed_run.h>
#include <kessel/base/atomic_file.h>
#include <kessel/base/checkpoint_file.h>
#include <kessel/base/mpi_session.h>
#include <kessel/coupling/linear_outlet.h>
#include <kessel/coupling/lumped_outlet.h>
#include <kessel/initial/oned_start.h>
#include <kessel/initial/rigid_split.h>
#include <kessel/initial/steady_start.h>
#include <kessel/network/builtin_models.h>
#include <kessel/network/centerline_extraction.h>
#include <kessel/network/length_unit.h>
#include <kessel/periodicity/outlet_model.h>
#include <kessel/threed/wall_properties.h>

#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>

namespace kessel::apps
{
  namespace
  {
    /// The result of the 1D stage (centreline, 1D model, periodic 1D run,
    /// map): the nodal fields and the capacitor pressures, with the
    /// fingerprint of the parameters that made it.
    struct StartRecord
    {
      std::string         parameters;
      std::vector<double> values, capacitors;
      /// The states of the other outlet networks (coronaries), in the
      /// order of their cap names.
      std::vector<double> network_states;
      /// The 1D outlets' mean flows over the periodic cycle (cm^3/s), in
      /// the order of the capacitors.
      std::vector<double> mean_flows;
      /// The rigid vessel network's outlet flow oscillations (cm^3/s, for
      /// Pressure calibration): n + 1 samples at rigid_times (s) for each
      /// RCR, then each other network, in the order of their cap names.
      std::vector<double> rigid_times, rigid_flows;

      template <class Archive>
      void
      serialize(Archive &archive, const unsigned int)
      {
        archive &parameters &values &capacitors &network_states &mean_flows
          &rigid_times &rigid_flows;
      }
    };

    bool
    read_start_record(const std::string &filename, StartRecord &record)
    {
      std::string data;
      if (!base::read_record_file(filename, data))
        return false;
      try
        {
          base::deserialise(data, record);
          return true;
        }
      catch (const std::exception &)
        {
          return false;
        }
    }
  } // namespace



  network::Centerline
  ThreeDRun::initial_centerline(std::ostream              &log,
                                const network::VolumeMesh *volume) const
  {
    if (!centerline_file.empty())
      {
        // The inflow cap's centre (in the file's unit) tells the inlet end
        // of a centreline that does not say it.
        std::optional<dealii::Point<3>> inlet;
        if (volume != nullptr)
          for (const auto &[id, g] : volume->boundary_surface().face_geometry())
            if (volume->faces.count(id) &&
                volume->faces.at(id).name == inlet_name)
              inlet = g.centroid / mesh.length_unit.cm_per_unit();
        // In the project's length unit, like the mesh.
        auto centerline = network::read_centerline(centerline_file, inlet);
        network::to_cm(centerline, mesh.length_unit);
        const std::string warning =
          network::length_unit_warning(centerline,
                                       mesh.length_unit,
                                       centerline_file);
        if (!warning.empty())
          log << warning << '\n';
        return centerline;
      }
    if (!network::is_builtin_model(mesh.source) &&
        mesh.source != "hex-cylinder")
      {
        // No centreline file: Kessel's own, from the volume mesh, kept in
        // the output directory in the mesh's unit (a Centerline file for
        // the next run, and for SimVascular's tools).
        AssertThrow(volume != nullptr,
                    dealii::ExcMessage(
                      "Initial condition: Type = 1d needs a Centerline file "
                      "or the volume mesh to compute one from."));
        network::CenterlineOptions options;
        options.inlet = inlet_name;
        network::CenterlineReport report;
        auto                      centerline =
          network::compute_centerline(*volume, options, &report);
        auto written = centerline;
        network::from_cm(written, mesh.length_unit);
        std::filesystem::create_directories(output_directory);
        network::write_centerline(written,
                                  output_directory + "/centerline.vtp");
        log << "Initial condition: no Centerline file; computed from the "
               "mesh (inlet "
            << report.inlet << ", " << report.outlets.size() << " outlets, "
            << centerline.branches.size() << " branches, " << std::fixed
            << std::setprecision(2)
            << report.seconds_paths + report.seconds_sections
            << " s) and written to " << output_directory << "/centerline.vtp\n"
            << std::defaultfloat;
        return centerline;
      }
    auto geometry = mesh.geometry;
    geometry.model =
      mesh.source == "hex-cylinder" ? std::string("cylinder") : mesh.source;
    return geometry.centerline();
  }



  void
  ThreeDRun::declare_initial_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Initial condition");
    prm.declare_entry("Type",
                      "zero",
                      dealii::Patterns::Selection("zero|steady|1d"),
                      "zero: u = 0, p = 0, RCR capacitors at their distal "
                      "pressure; steady: a steady solve at the mean inflow "
                      "with each RCR as Rp + Rd, capacitors charged to "
                      "Pd + Rd Q; 1d: the periodic solution of the 1D model "
                      "of the centreline (Reduced models) mapped onto the "
                      "mesh, capacitors from the 1D outlets.");
    prm.declare_entry("Centerline file",
                      "",
                      dealii::Patterns::Anything(),
                      "VMTK/SimVascular centreline .vtp for the 1d initial "
                      "condition, in the Mesh's Length unit; empty: the "
                      "exact centreline of a built-in model, else Kessel's "
                      "own from the volume mesh (kessel centerline, inlet "
                      "the Inflow face), written to <Output "
                      "directory>/centerline.vtp.");
    prm.declare_entry(
      "Projection",
      "stokes",
      dealii::Patterns::Selection("none|stokes"),
      "For Type = 1d: stokes makes the mapped velocity divergence free "
      "before the first step, by one implicit Stokes step of the run's "
      "time step with the run's walls, inflow and outlet couplings (close "
      "to the nearest such field; the outlet states and the mapped "
      "pressure are kept); none starts from the mapped field, which the "
      "first step then projects with a pressure spike.");
    prm.declare_entry(
      "Pressure calibration",
      "none",
      dealii::Patterns::Selection("none|steady"),
      "For Type = 1d: steady starts every outlet (RCR capacitors, the "
      "states of linear networks such as coronaries) on the periodic state "
      "of the flow the 3D model is expected to carry, instead of the 1D "
      "model's: its mean from one steady 3D solve at the mean inflow (as "
      "Type = steady; the 3D junction and curvature losses, which the 1D "
      "model lacks, set the split), its oscillation from the vessel network "
      "as rigid tubes of inertance rho int dx/A ending in the outlets' "
      "impedances (a rigid 3D model follows the inflow at once; the "
      "compliant 1D model delays it). Costs the steady solve. With an "
      "outlet that is not a linear network only the mean is corrected: "
      "Pc + Rd (Q_3D - Q_1D) (cm^3/s, dyn/cm^2).");
    prm.declare_entry("1D periodicity tolerance",
                      "0.001",
                      dealii::Patterns::Double(0., 1.),
                      "The 1D model runs until every RCR outlet is within "
                      "this fraction of its periodic state.");
    prm.declare_entry(
      "1D wall stiffness factor",
      "10",
      dealii::Patterns::Double(1.),
      "Multiplies the Olufsen wall stiffness (k1, k3) of "
      "the 1D model for the 1d initial condition (dimensionless). The 3D "
      "walls are rigid; a compliant 1D model stores volume "
      "in systole that the 3D model does not, its outlet "
      "flows lag, and its capacitors end the cycle charged "
      "differently (on the demo: 1.6 % asymptotic error "
      "after cycle 1 with 1, 0.7 % with 10). Not applied with "
      "Navier-Stokes/Wall/Wall model = cmm: the 1D model then takes the 3D "
      "membrane's own law of a tethered tube (the 3D wall's rims are "
      "clamped), P = sqrt(pi) E h / ((1 - nu^2) S0) (sqrt(S) - sqrt(S0)).");
    prm.declare_entry("1D maximum cycles",
                      "60",
                      dealii::Patterns::Integer(1),
                      "Cycle limit of that 1D run.");
    prm.declare_entry("Steady pseudo time step",
                      "0",
                      dealii::Patterns::Double(0.),
                      "Pseudo time step of the steady solve (s); 0: the "
                      "cardiac period (1 s for a steady inflow).");
    prm.declare_entry("Steady maximum steps",
                      "40",
                      dealii::Patterns::Integer(1),
                      "Limit on the pseudo time steps of the steady solve.");
    prm.declare_entry("Steady tolerance",
                      "1e-6",
                      dealii::Patterns::Double(0.),
                      "The steady solve stops when no cap flow or pressure "
                      "changes by more than this fraction of its scale in a "
                      "step.");
    prm.leave_subsection();
  }



  void
  ThreeDRun::parse_initial_parameters(dealii::ParameterHandler &prm,
                                      const std::string        &directory)
  {
    prm.enter_subsection("Initial condition");
    initial_condition = prm.get("Type");
    centerline_file   = prm.get("Centerline file");
    projection        = prm.get("Projection");
    calibration       = prm.get("Pressure calibration");
    if (!centerline_file.empty())
      centerline_file = base::resolve_path(centerline_file, directory);
    oned_tolerance       = prm.get_double("1D periodicity tolerance");
    oned_maximum_cycles  = prm.get_integer("1D maximum cycles");
    oned_stiffness       = prm.get_double("1D wall stiffness factor");
    steady_time_step     = prm.get_double("Steady pseudo time step");
    steady_maximum_steps = prm.get_integer("Steady maximum steps");
    steady_tolerance     = prm.get_double("Steady tolerance");
    prm.leave_subsection();
  }



  initial::OneDStartOptions
  ThreeDRun::oned_start_options(const network::VolumeMesh &mesh) const
  {
    AssertThrow(!inflow_file.empty(),
                dealii::ExcMessage("Initial condition: Type = 1d needs a "
                                   "periodic inflow File."));
    initial::OneDStartOptions options;
    options.network                            = reduced;
    options.network.inflow_file                = inflow_file;
    options.network.inflow_positive_into_model = inflow_positive_into_model;
    options.network.outlets                    = outlet_conditions;
    options.network.density                    = flow.density;
    options.network.viscosity                  = flow.viscosity;
    // A membrane 3D wall: the 1D model takes its law and needs no factor.
    // The 3D wall's rims are clamped, so its vessels keep their length as a
    // tethered tube: hoop strain (1 - nu^2) p r / (E h).
    // Where E and h vary, each centreline sample takes the wall nearest
    // to it.
    if (flow.wall.cmm)
      {
        const double tether =
          1. - flow.wall.poisson_ratio * flow.wall.poisson_ratio;
        options.network.membrane_eh =
          flow.wall.youngs_modulus * flow.wall.thickness / tether;
        // The 3D wall has its meshed shape at the prestress pressure.
        options.network.reference_pressure = flow.wall.prestress;
        if (flow.wall.properties != threed::WallParameters::Properties::uniform)
          {
            const auto field =
              std::make_shared<const threed::WallPropertyField>(flow.wall,
                                                                mesh);
            options.network.membrane_eh_at =
              [field, tether](const dealii::Point<3> &x) {
                const auto [E, h] = field->nearest(x);
                return E * h / tether;
              };
          }
      }
    else
      {
        options.network.k1 *= oned_stiffness;
        options.network.k3 *= oned_stiffness;
      }
    options.tolerance          = oned_tolerance;
    options.maximum_cycles     = oned_maximum_cycles;
    options.output_directory   = output_directory + "/initial";
    options.checkpoint_minutes = checkpoint_minutes;
    options.resume = resume_stages && base::count_readable_checkpoint_files(
                                        options.output_directory) > 0;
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
    std::map<std::string, coupling::LinearNetworkOutlet *> networks;
    unsigned int                                           n_network_states = 0;
    for (const auto &[id, model] : simulation.outlets)
      if (auto *network =
            dynamic_cast<coupling::LinearNetworkOutlet *>(model.get()))
        {
          networks[faces.at(id).name] = network;
          n_network_states += network->state().size();
        }
    std::map<std::string, double> pc;
    for (const auto &[name, rcr] : rcrs)
      pc[name] = rcr->capacitor_pressure();
    // A membrane wall starts in equilibrium with the start's pressure (at
    // rest: deflated by its prestress p0).
    const auto charge = [&](const std::string &what) {
      if (flow.wall.cmm)
        log << "Initial condition: the membrane wall charged to the " << what
            << " pressure, volume " << solver.charge_wall() << " cm^3\n";
    };
    if (initial_condition == "zero")
      {
        if (flow.wall.prestress != 0.)
          charge("zero");
        return pc;
      }

    if (initial_condition == "steady")
      {
        const auto result = steady_solve(simulation, log);
        // Charge each capacitor to its steady pressure Pd + Rd Q (every
        // state of an outlet network to its steady state at Q).
        for (const auto &[id, model] : simulation.outlets)
          if (auto *network =
                dynamic_cast<coupling::LinearNetworkOutlet *>(model.get()))
            for (unsigned int k = 0; k < solver.cap_names().size(); ++k)
              if (solver.cap_names()[k] == faces.at(id).name)
                network->set_state(
                  network->system.steady_state(result.flows[k],
                                               network->system.sources_at(0.)));
        for (unsigned int k = 0; k < solver.cap_names().size(); ++k)
          {
            const auto rcr = rcrs.find(solver.cap_names()[k]);
            if (rcr == rcrs.end())
              continue;
            const auto &r = rcr->second->parameters;
            pc[rcr->first] =
              r.distal_pressure_at(0.) + r.distal_resistance * result.flows[k];
            rcr->second->set_capacitor_pressure(pc[rcr->first]);
          }
        charge("steady");
        return pc;
      }

    AssertThrow(initial_condition == "1d",
                dealii::ExcMessage("Unknown initial condition '" +
                                   initial_condition + "'."));
    for (const auto &[id, model] : simulation.outlets)
      if (dynamic_cast<coupling::LumpedOutlet *>(model.get()) != nullptr)
        log << "Initial condition: the outlet '" << faces.at(id).name
            << "' is a nonlinear LPN network; its states start at rest (the "
               "1D start hands over linear outlets' states only)\n";
    const auto         &serial = simulation.mesh.serial;
    std::vector<double> values(4 * serial.points.size());
    std::vector<double> capacitors(rcrs.size()), mean_flows(rcrs.size());
    std::vector<double> network_states(n_network_states);
    // Every outlet's linear system by cap name (the rigid split's ends).
    std::map<std::string, lumped::LinearOutlet> linear_outlets;
    for (const auto &[name, rcr] : rcrs)
      linear_outlets[name] =
        periodicity::OutletModel(rcr->parameters).linear_system();
    for (const auto &[name, network] : networks)
      linear_outlets[name] = network->system;
    std::vector<double> rigid_times, rigid_flows;
    // The calibration's steady 3D solve first (all ranks): its split is the
    // mean of the flows mapped and of the outlets' periodic states.
    std::map<std::string, double> steady_flows;
    if (calibration == "steady")
      {
        const auto steady = steady_solve(simulation, log);
        AssertThrow(steady.converged,
                    dealii::ExcMessage(
                      "Initial condition: the steady solve of the Pressure "
                      "calibration did not converge in its Steady maximum "
                      "steps (" +
                      std::to_string(steady.steps) +
                      "); raise them, or set Pressure calibration = none."));
        for (unsigned int c = 0; c < solver.cap_names().size(); ++c)
          steady_flows[solver.cap_names()[c]] = steady.flows[c];
      }
    // The rigid network's waveform, when every outlet is linear (the
    // steady solve refuses the others).
    const bool rigid = calibration == "steady" &&
                       linear_outlets.size() == simulation.outlets.size();
    // The inflow into the model from the table's own samples (value() at
    // its last time would wrap to the first sample).
    const double        sign = inflow_positive_into_model ? 1. : -1.;
    std::vector<double> inflow_values;
    for (const double f : inflow_table.values())
      inflow_values.push_back(sign * f);
    const base::TimeSeries inflow =
      inflow_table.is_constant() ?
        base::TimeSeries(sign * inflow_table.value(0.)) :
        base::TimeSeries(inflow_table.times(), inflow_values, "inflow");
    base::on_root(comm, [&]() {
      auto options = oned_start_options(serial);
      // The 3D model's expected state at t = 0 mapped: the flows of the
      // steady split plus the rigid network's oscillation (a rigid 3D
      // model forces the inflow's split at once; the compliant 1D model's
      // outlet flows at t = 0 do not even sum to the inflow), and the
      // pressures of the outlets' periodic states with the rigid
      // network's inertial drops (the 1D model's have its waves).
      // One split serves the map and the outlets' waveforms below.
      initial::RigidSplit split;
      if (rigid)
        options.segment_states = [&](const network::VesselNetwork &network) {
          split = initial::rigid_outlet_oscillations(network,
                                                     inflow,
                                                     linear_outlets,
                                                     512,
                                                     &steady_flows,
                                                     flow.time_step);
          return initial::SegmentStates{split.start_flows,
                                        split.start_inlet_pressures,
                                        split.start_outlet_pressures};
        };
      // The finished 1D stage of an interrupted pipeline: its record, if it
      // is complete and of these parameters and this mesh.
      const std::string record_file = options.output_directory + "/start.bin";
      StartRecord       record;
      if (resume_stages && read_start_record(record_file, record) &&
          record.parameters == base::fingerprint(used_parameters) &&
          record.values.size() == values.size() &&
          record.capacitors.size() == capacitors.size() &&
          record.mean_flows.size() == mean_flows.size() &&
          record.network_states.size() == network_states.size())
        {
          log << "Initial condition: the 1D start in " << record_file
              << " (centreline, 1D model, periodic 1D run and map done by "
                 "the interrupted run), not recomputed\n";
          values         = record.values;
          capacitors     = record.capacitors;
          mean_flows     = record.mean_flows;
          network_states = record.network_states;
          rigid_times    = record.rigid_times;
          rigid_flows    = record.rigid_flows;
          return;
        }
      const auto start = initial::compute_oned_start(
        serial, initial_centerline(log, &serial), options, log);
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
          // NaN if the 1D run has no cycle mean for it (the calibration
          // then refuses to run).
          const auto q    = start.mean_outlet_flows.find(name);
          mean_flows[k]   = q != start.mean_outlet_flows.end() ?
                              q->second :
                              std::numeric_limits<double>::quiet_NaN();
          capacitors[k++] = p->second;
        }
      // Every state of a coronary (or other linear network) outlet from
      // its 1D twin. A nonlinear network starts at rest (said below).
      k = 0;
      for (const auto &[name, network] : networks)
        {
          const auto x = start.outlet_states.find(name);
          AssertThrow(x != start.outlet_states.end() &&
                        x->second.size() == network->state().size(),
                      dealii::ExcMessage("Initial condition: the 1D model "
                                         "has no outlet network '" +
                                         name + "' of the 3D model's kind."));
          for (const double v : x->second)
            network_states[k++] = v;
        }
      if (rigid)
        {
          rigid_times = split.times;
          for (const auto &[name, rcr] : rcrs)
            for (const double f : split.oscillations.at(name))
              rigid_flows.push_back(f);
          for (const auto &[name, network] : networks)
            for (const double f : split.oscillations.at(name))
              rigid_flows.push_back(f);
        }
      record.parameters     = base::fingerprint(used_parameters);
      record.values         = values;
      record.capacitors     = capacitors;
      record.mean_flows     = mean_flows;
      record.network_states = network_states;
      record.rigid_times    = rigid_times;
      record.rigid_flows    = rigid_flows;
      base::write_record_file(record_file, base::serialise(record));
      // The record replaces the 1D run's checkpoints.
      base::remove_checkpoint_files(options.output_directory);
    });
    MPI_Bcast(values.data(), values.size(), MPI_DOUBLE, 0, comm);
    MPI_Bcast(capacitors.data(), capacitors.size(), MPI_DOUBLE, 0, comm);
    MPI_Bcast(mean_flows.data(), mean_flows.size(), MPI_DOUBLE, 0, comm);
    rigid_times = dealii::Utilities::MPI::broadcast(comm, rigid_times, 0);
    rigid_flows = dealii::Utilities::MPI::broadcast(comm, rigid_flows, 0);
    // The calibration: each outlet starts on the periodic state of the
    // flow the 3D model is expected to carry: its mean from a steady 3D
    // solve at the mean inflow (on a periodic RCR cycle the mean capacitor
    // pressure is Pd + Rd mean(Q), and a 1D model whose junction and
    // curvature losses differ from the 3D model's charges the capacitors
    // for its own split), its oscillation from the rigid vessel network
    // (initial::rigid_outlet_oscillations). Without that waveform (an
    // outlet that is not a linear network) only the mean is corrected:
    // Pc + Rd (Q_3D - Q_1D).
    std::map<std::string, double>                 calibrated_pc;
    std::map<std::string, dealii::Vector<double>> calibrated_states;
    if (calibration == "steady")
      {
        const auto steady_flow = [&](const std::string &name) {
          return steady_flows.at(name);
        };
        const std::size_t n = rigid_times.size();
        unsigned int      r = 0; // the outlet's place in rigid_flows
        // The expected flow of an outlet: the steady mean plus the rigid
        // network's oscillation.
        const auto expected_flow = [&](const std::string &name) {
          std::vector<double> q(n, steady_flow(name));
          for (std::size_t j = 0; j < n; ++j)
            q[j] += rigid_flows[r * n + j];
          ++r;
          return q;
        };
        unsigned int k = 0;
        for (const auto &[name, rcr] : rcrs)
          {
            AssertThrow(std::isfinite(mean_flows[k]),
                        dealii::ExcMessage(
                          "Initial condition: Pressure calibration needs the "
                          "1D model's mean flow at the outlet '" +
                          name + "', which its periodic run did not watch."));
            const double shift = steady_flow(name) - mean_flows[k];
            const double mean_only =
              capacitors[k++] + rcr->parameters.distal_resistance * shift;
            calibrated_pc[name] =
              n == 0 ?
                mean_only :
                linear_outlets.at(name).periodic_state(rigid_times,
                                                       expected_flow(name))[0];
            log << "Initial condition: calibration of " << name
                << ": 3D steady flow minus the 1D mean flow " << std::fixed
                << std::setprecision(4) << shift << " cm^3/s, capacitor "
                << std::setprecision(1) << capacitors[k - 1] << " (1D) -> "
                << mean_only << " (3D mean)";
            if (n > 0)
              log << " -> " << calibrated_pc[name]
                  << " (and the rigid network's waveform)";
            log << " dyn/cm^2\n" << std::defaultfloat;
          }
        // The expected flows for the record (and a plot against the run's
        // outlets.csv).
        if (n > 0 && dealii::Utilities::MPI::this_mpi_process(comm) == 0)
          {
            // The outlets in rigid_flows' order.
            std::vector<std::string> names;
            for (const auto &[name, rcr] : rcrs)
              names.push_back(name);
            for (const auto &[name, network] : networks)
              names.push_back(name);
            std::ofstream out(output_directory + "/initial/rigid_network.csv");
            out << "time";
            for (const auto &name : names)
              out << ",Q_" << name;
            out << '\n' << std::setprecision(10);
            for (std::size_t j = 0; j < n; ++j)
              {
                out << rigid_times[j];
                for (std::size_t o = 0; o < names.size(); ++o)
                  out << ',' << steady_flow(names[o]) + rigid_flows[o * n + j];
                out << '\n';
              }
          }
        if (n > 0)
          for (const auto &[name, network] : networks)
            calibrated_states[name] =
              linear_outlets.at(name).periodic_state(rigid_times,
                                                     expected_flow(name));
        else if (!rcrs.empty())
          log << "Initial condition: not every outlet is a linear network, "
                 "so the calibration corrects the capacitors' mean charge "
                 "only\n";
      }
    MPI_Bcast(
      network_states.data(), network_states.size(), MPI_DOUBLE, 0, comm);
    std::vector<dealii::Tensor<1, 4>> fields(serial.points.size());
    for (std::size_t j = 0; j < fields.size(); ++j)
      for (unsigned int c = 0; c < 4; ++c)
        fields[j][c] = values[4 * j + c];
    solver.set_initial_condition(initial::NodalFunction(serial.points, fields));
    // The 1D model's area change under its membrane law.
    charge("mapped");
    unsigned int k = 0;
    for (const auto &[name, rcr] : rcrs)
      {
        pc[name] =
          calibrated_pc.count(name) ? calibrated_pc[name] : capacitors[k];
        ++k;
        rcr->set_capacitor_pressure(pc[name]);
      }
    k = 0;
    for (const auto &[name, network] : networks)
      {
        dealii::Vector<double> x(network->state().size());
        for (auto &v : x)
          v = network_states[k++];
        network->set_state(
          calibrated_states.count(name) ? calibrated_states[name] : x);
      }
    log << "Initial condition: the periodic 1D solution mapped onto the "
           "mesh; capacitor pressures"
        << (networks.empty() ? "" : " and outlet network states")
        << " from the 1D outlets\n";
    if (projection == "stokes")
      {
        const auto r        = solver.project_velocity();
        const auto relative = [](const double a, const double b) {
          return b > 0. ? a / b : 0.;
        };
        if (!r.converged)
          log << "Initial condition: the Stokes projection of the mapped "
                 "velocity failed ("
              << r.failure << "); the run starts from the mapped field\n";
        else
          {
            double sum = 0., change = 0.;
            for (std::size_t k = 0; k < r.flows_before.size(); ++k)
              {
                sum += r.flows_before[k];
                change =
                  std::max(change,
                           std::abs(r.flows_after[k] - r.flows_before[k]));
              }
            log << "Initial condition: Stokes projection of the mapped "
                   "velocity, ||div u|| / ||grad u|| "
                << std::scientific << std::setprecision(2)
                << relative(r.before.divergence, r.before.gradient) << " -> "
                << relative(r.after.divergence, r.after.gradient) << " (weak "
                << relative(r.before.weak_divergence, r.before.gradient)
                << " -> " << relative(r.after.weak_divergence, r.after.gradient)
                << ")"
                << ", largest cap flow change " << change
                << " cm^3/s (the mapped cap flows summed to " << sum << "), "
                << std::defaultfloat << r.newton_iterations << " Newton, "
                << r.linear_iterations << " FGMRES iterations, " << std::fixed
                << std::setprecision(2) << r.wall_time << " s\n"
                << std::defaultfloat;
          }
      }
    return pc;
  }
} // namespace kessel::apps
