#include <deal.II/base/mpi.h>

#include <kessel/apps/threed_run.h>
#include <kessel/base/atomic_file.h>
#include <kessel/network/vessel_network.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <optional>

namespace kessel::apps
{
  void
  ThreeDRun::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Navier-Stokes");
    threed::FlowParameters::declare_parameters(prm);
    threed::MeshSource::declare_parameters(prm);
    prm.declare_entry("Number of time steps",
                      "10",
                      dealii::Patterns::Integer(1),
                      "Time steps to run (the end time is this times the "
                      "time step, s).");
    prm.declare_entry("Outlet conditions",
                      "",
                      dealii::Patterns::Anything(),
                      "Every cap except the inlet, by name: `cap: RCR Rp C "
                      "Rd [Pd]; cap: RESISTANCE R [Pd]; cap: PRESSURE P` "
                      "(dyn s/cm^5, cm^5/dyn, dyn/cm^2); coupled "
                      "implicitly.");
    prm.enter_subsection("Inflow");
    prm.declare_entry("Face",
                      "inlet",
                      dealii::Patterns::Anything(),
                      "Name of the inlet cap.");
    prm.declare_entry("File",
                      "",
                      dealii::Patterns::Anything(),
                      "Inflow table `t Q` per line (s, cm^3/s; SimVascular "
                      ".flow), periodic; empty: the steady flow below.");
    prm.declare_entry("Steady flow",
                      "1",
                      dealii::Patterns::Double(),
                      "Constant inflow (cm^3/s) without a file.");
    prm.declare_entry("Inflow positive into model",
                      "true",
                      dealii::Patterns::Bool(),
                      "Sign of the table: true if flow into the model is "
                      "positive; false for the outward-normal convention "
                      "(inflow negative, SimVascular's .flow files).");
    prm.declare_entry("Profile",
                      "parabolic",
                      dealii::Patterns::Selection("parabolic|plug|womersley"),
                      "Velocity profile on the inlet cap: parabolic (-lap "
                      "phi = 1 on the cap), plug, or womersley (per Fourier "
                      "mode, (i omega rho - mu lap) phi = 1).");
    prm.declare_entry("Interpolation",
                      "linear",
                      dealii::Patterns::Selection("linear|fourier"),
                      "Q(t) between table samples: linear, or the truncated "
                      "Fourier series (always used by womersley).");
    prm.declare_entry("Fourier modes",
                      "10",
                      dealii::Patterns::Integer(0, 200),
                      "Harmonics kept in the Fourier series.");
    prm.leave_subsection();
    prm.enter_subsection("Output");
    prm.declare_entry("Fields every",
                      "0",
                      dealii::Patterns::Integer(0),
                      "Write velocity (cm/s) and pressure (dyn/cm^2) as "
                      "PVTU + solution.pvd every this many steps and at the "
                      "end (0: only at the end).");
    prm.leave_subsection();
    prm.leave_subsection();
  }



  void
  ThreeDRun::parse_parameters(dealii::ParameterHandler &prm,
                              const std::string        &directory)
  {
    output_directory =
      base::resolve_path(prm.get("Output directory"), directory);
    mesh.geometry.parse_parameters(prm);
    mesh.meshing.parse_parameters(prm);
    prm.enter_subsection("Navier-Stokes");
    flow.parse_parameters(prm);
    mesh.parse_parameters(prm, directory);
    n_steps           = prm.get_integer("Number of time steps");
    outlet_conditions = prm.get("Outlet conditions");
    prm.enter_subsection("Inflow");
    inlet_name  = prm.get("Face");
    inflow_file = prm.get("File");
    if (!inflow_file.empty())
      inflow_file = base::resolve_path(inflow_file, directory);
    steady_inflow              = prm.get_double("Steady flow");
    inflow_positive_into_model = prm.get_bool("Inflow positive into model");
    profile                    = prm.get("Profile");
    fourier = prm.get("Interpolation") == "fourier" || profile == "womersley";
    fourier_modes = prm.get_integer("Fourier modes");
    prm.leave_subsection();
    prm.enter_subsection("Output");
    output_every = prm.get_integer("Fields every");
    prm.leave_subsection();
    prm.leave_subsection();
  }



  namespace
  {
    std::shared_ptr<coupling::OutletModel>
    outlet_model(const network::OutletCondition &c)
    {
      if (c.type == "RESISTANCE")
        return std::make_shared<coupling::ResistanceOutlet>(
          base::TimeSeries(c.values[0]), base::TimeSeries(c.values[1]));
      if (c.type == "PRESSURE")
        return std::make_shared<coupling::PressureOutlet>(
          base::TimeSeries(c.values[0]));
      lumped::RCRParameters rcr;
      rcr.proximal_resistance = c.values[0];
      rcr.capacitance         = c.values[1];
      rcr.distal_resistance   = c.values[2];
      rcr.distal_pressure     = c.values[3];
      return std::make_shared<coupling::RCROutlet>(rcr, rcr.distal_pressure);
    }
  } // namespace



  std::unique_ptr<ThreeDRun::Simulation>
  ThreeDRun::make_simulation(const MPI_Comm comm, std::ostream &log) const
  {
    auto simulation       = std::make_unique<Simulation>();
    simulation->mesh      = threed::make_flow_mesh(mesh, comm);
    const auto  &faces    = simulation->mesh.serial.faces;
    unsigned int inlet_id = dealii::numbers::invalid_unsigned_int;
    std::string  cap_list;
    for (const auto &[id, info] : faces)
      if (info.type == network::FaceType::cap)
        {
          cap_list += " " + info.name;
          if (info.name == inlet_name)
            inlet_id = id;
        }
    AssertThrow(inlet_id != dealii::numbers::invalid_unsigned_int,
                dealii::ExcMessage(
                  "Navier-Stokes: the inlet '" + inlet_name +
                  "' is not a cap of the mesh (caps:" + cap_list + ")."));

    base::TimeSeries table(steady_inflow);
    if (!inflow_file.empty())
      table = base::read_time_series(inflow_file);
    // Outward-normal convention inside the solver: inflow is negative.
    std::vector<double> values = table.values();
    for (double &v : values)
      v = inflow_positive_into_model ? -v : v;
    const base::TimeSeries outward =
      table.is_constant() ?
        base::TimeSeries(values[0]) :
        base::TimeSeries(table.times(), values, inflow_file);
    const threed::FlowWaveform waveform(outward, fourier, fourier_modes);
    auto                       profile_function =
      std::make_shared<threed::InflowProfile>(simulation->mesh.serial,
                                              inlet_id,
                                              threed::profile_type_from_name(
                                                profile),
                                              waveform,
                                              flow.density,
                                              flow.viscosity);

    simulation->solver =
      std::make_unique<threed::NavierStokes>(simulation->mesh, flow, log);
    auto &solver = *simulation->solver;
    solver.set_inlet(inlet_id, profile_function);
    auto conditions = network::parse_outlet_conditions(outlet_conditions);
    for (const auto &[id, info] : faces)
      if (info.type == network::FaceType::cap && id != inlet_id)
        {
          const auto c = conditions.find(info.name);
          AssertThrow(c != conditions.end(),
                      dealii::ExcMessage("Navier-Stokes: the outlet '" +
                                         info.name +
                                         "' has no entry in Outlet "
                                         "conditions."));
          solver.set_outlet(id, outlet_model(c->second));
          conditions.erase(c);
        }
    AssertThrow(conditions.empty(),
                dealii::ExcMessage(
                  "Navier-Stokes: Outlet conditions names '" +
                  conditions.begin()->first +
                  "', which is not an outlet cap (caps:" + cap_list + ")."));
    solver.setup();
    return simulation;
  }



  void
  ThreeDRun::write_outlet_bcs(const std::string &filename) const
  {
    nlohmann::ordered_json root;
    if (!inflow_file.empty())
      root["period_s"] = base::read_time_series(inflow_file).period();
    root["units"] = "cgs: R dyn s/cm^5, C cm^5/dyn, pressures dyn/cm^2";
    root["rcr"]   = nlohmann::ordered_json::object();
    for (const auto &[name, c] :
         network::parse_outlet_conditions(outlet_conditions))
      if (c.type == "RCR")
        // The capacitor starts at the distal pressure (outlet_model()).
        root["rcr"][name] = {{"Rp", c.values[0]},
                             {"C", c.values[1]},
                             {"Rd", c.values[2]},
                             {"Po", c.values[3]},
                             {"Pc0", c.values[3]}};
      else if (c.type == "RESISTANCE")
        root["resistance"][name] = {{"R", c.values[0]}, {"Pd", c.values[1]}};
      else
        root["pressure"][name] = {{"P", c.values[0]}};
    base::AtomicFile file(filename);
    file.stream() << root.dump(1) << '\n';
    file.commit();
  }



  int
  ThreeDRun::run(std::ostream &log) const
  {
    // The 3D solver needs MPI (Trilinos, p4est) even on one rank.
    std::optional<dealii::Utilities::MPI::MPI_InitFinalize> mpi;
    if (!dealii::Utilities::MPI::job_supports_mpi())
      {
        static int    argc   = 1;
        static char   name[] = "kessel";
        static char  *args[] = {name, nullptr};
        static char **argv   = args;
        mpi.emplace(argc, argv, 1);
      }
    const MPI_Comm comm = MPI_COMM_WORLD;
    const bool     root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
    std::ofstream  devnull;
    std::ostream  &print = root ? log : devnull;

    const auto simulation = make_simulation(comm, print);
    auto      &solver     = *simulation->solver;

    if (root)
      {
        std::filesystem::create_directories(output_directory);
        write_outlet_bcs(output_directory + "/outlet_bcs.json");
      }
    MPI_Barrier(comm);
    std::ofstream history;
    if (root)
      {
        history.open(output_directory + "/outlets.csv");
        AssertThrow(history,
                    dealii::ExcMessage("Cannot write " + output_directory +
                                       "/outlets.csv"));
        history << "time";
        for (const auto &name : solver.cap_names())
          history << ",Q_" << name << ",p_" << name;
        history << '\n' << std::setprecision(12);
      }
    const auto record = [&]() {
      const auto q = solver.cap_flows();
      const auto p = solver.cap_pressures();
      if (!root)
        return;
      history << solver.time();
      for (unsigned int k = 0; k < q.size(); ++k)
        history << ',' << q[k] << ',' << p[k];
      history << std::endl;
    };
    record();

    print << "  step      time  Newton  GMRES  |R_M| (dyn)  |R_C| (cm^3/s)"
             "  mass balance  wall (s)\n";
    for (unsigned int n = 0; n < n_steps; ++n)
      {
        const threed::StepReport r = solver.advance();
        AssertThrow(r.converged,
                    dealii::ExcMessage(
                      "Navier-Stokes: step " + std::to_string(r.step) +
                      " (t = " + std::to_string(r.time) +
                      " s) failed: " + r.failure + "; relative residual " +
                      std::to_string(r.relative_residual) +
                      ". The outlet history up to the previous step is in " +
                      output_directory + "/outlets.csv."));
        record();
        print << std::setw(6) << r.step << std::setw(10) << std::setprecision(5)
              << r.time << std::setw(8) << r.newton_iterations << std::setw(7)
              << r.linear_iterations << std::scientific << std::setprecision(3)
              << std::setw(13) << r.momentum_residual << std::setw(16)
              << r.continuity_residual << std::setw(14)
              << r.relative_mass_balance << std::defaultfloat
              << std::setprecision(3) << std::setw(10) << r.wall_time << '\n';
        if ((output_every > 0 && r.step % output_every == 0) ||
            n + 1 == n_steps)
          solver.write_fields(output_directory);
      }
    print << "Results in " << output_directory
          << " (outlets.csv, solution.pvd)\n";
    solver.timer().print_summary();
    return 0;
  }
} // namespace kessel::apps
