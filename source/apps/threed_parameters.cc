// The parameters of a 3D run (ThreeDRun::declare_parameters and
// parse_parameters): read once, into the run's members.
#include <kessel/apps/threed_run.h>
#include <kessel/base/atomic_file.h>
#include <kessel/lumped/svzerod_reader.h>
#include <kessel/network/outlet_conditions.h>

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
    network::declare_outlet_condition_entries(
      prm,
      "Every cap except the inlet, by name: `cap: RCR Rp C Rd [Pd]; cap: "
      "RESISTANCE R [Pd]; cap: PRESSURE P; cap: CORONARY Ra1 Ra2 Rv1 Ca Cc "
      "PIM_FILE [P_v]; cap: LPN NETWORK.json [INLET]` (dyn s/cm^5, "
      "cm^5/dyn, dyn/cm^2; PIM_FILE the intramyocardial pressure table `t "
      "Pim` in s and dyn/cm^2, periodic; NETWORK.json an svZeroDSolver "
      "network in CGS whose FLOW condition INLET takes the cap flow, its "
      "tables periodic with the inflow, stepped exactly if linear, by its "
      "own 0D blocks if not (valves, stenosis terms); files relative to the "
      "parameter file); coupled implicitly.");
    prm.declare_entry(
      "Run until periodic",
      "false",
      dealii::Patterns::Bool(),
      "Run cycle by cycle (the period of the inflow File, a "
      "whole number of time steps) until every RCR, coronary and LPN outlet's "
      "asymptotic error (and flow cyclic error) is below "
      "the periodicity tolerance, instead of Number of time "
      "steps; the last cycle is then written as the "
      "periodic result (periodic_cycle.csv).");
    prm.declare_entry("Periodicity tolerance",
                      "0.01",
                      dealii::Patterns::Double(0., 1.),
                      "Tolerance of the periodicity criterion (a fraction, "
                      "0.01 = 1 %).");
    prm.declare_entry("Maximum number of cardiac cycles",
                      "20",
                      dealii::Patterns::Integer(1),
                      "Upper limit on the cycles of a run until periodic.");
    prm.declare_entry("Outlet state acceleration",
                      "none",
                      dealii::Patterns::Selection("none|surrogate-newton"),
                      "With Run until periodic: after every cycle, one Newton "
                      "step on every watched outlet's states (RCR capacitor "
                      "pressures, coronary and LPN states; dyn/cm^2) with "
                      "the cycle map of the outlets' star network as the "
                      "Jacobian, its branches fitted to the cycle's cap "
                      "flows (doc/initial.md), or none.");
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
    prm.enter_subsection("Closed loop");
    prm.declare_entry(
      "Network file",
      "",
      dealii::Patterns::Anything(),
      "An svZeroDSolver network in CGS (dyn/cm^2, cm^3, s) that closes "
      "several caps at once, the 3D model a part of its loop: a heart whose "
      "outflow feeds the inlet, beds that take the outlets' flows and "
      "return them to the heart (doc/threed.md). Each closed cap is one of "
      "its external_solver_coupling_blocks (type FLOW; location outlet for "
      "flow into the 3D model, inlet for flow out of it). Relative to the "
      "parameter file; empty: no closed loop.");
    prm.declare_entry(
      "Coupled faces",
      "",
      dealii::Patterns::Anything(),
      "The caps the network closes and their coupling blocks: `cap: BLOCK; "
      "cap: BLOCK`. A closed inlet takes no inflow File (the heart drives "
      "it); caps not listed keep their Outlet conditions.");
    prm.leave_subsection();
    declare_initial_parameters(prm);
    declare_checkpoint_parameters(prm);
    prm.enter_subsection("Output");
    prm.declare_entry("Fields every",
                      "0",
                      dealii::Patterns::Integer(0),
                      "Write velocity (cm/s) and pressure (dyn/cm^2) as "
                      "PVTU + solution.pvd every this many steps and at the "
                      "end (0: only at the end).");
    prm.declare_entry("Mesh-complete",
                      "false",
                      dealii::Patterns::Bool(),
                      "Also write the run's mesh as SimVascular's "
                      "mesh-complete folder (<Output directory>/mesh-complete: "
                      "mesh-complete.mesh.vtu, mesh-surfaces/, "
                      "walls_combined.vtp; lengths in cm), so that "
                      "svMultiPhysics can run exactly this mesh.");
    prm.leave_subsection();
    prm.leave_subsection();
  }



  void
  ThreeDRun::parse_parameters(dealii::ParameterHandler &prm,
                              const std::string        &directory)
  {
    output_directory =
      base::resolve_path(prm.get("Output directory"), directory);
    reduced.parse_parameters(prm, directory);
    mesh.geometry.parse_parameters(prm);
    mesh.meshing.parse_parameters(prm);
    prm.enter_subsection("Navier-Stokes");
    flow.parse_parameters(prm);
    mesh.parse_parameters(prm, directory);
    flow.wall.resolve_file(directory, mesh.length_unit.cm_per_unit());
    n_steps = prm.get_integer("Number of time steps");
    outlet_conditions =
      network::parse_outlet_condition_entries(prm, directory, "Navier-Stokes");
    until_periodic        = prm.get_bool("Run until periodic");
    periodicity_tolerance = prm.get_double("Periodicity tolerance");
    maximum_cycles        = prm.get_integer("Maximum number of cardiac cycles");
    outlet_acceleration   = prm.get("Outlet state acceleration");
    prm.enter_subsection("Inflow");
    inlet_name  = prm.get("Face");
    inflow_file = prm.get("File");
    if (!inflow_file.empty())
      inflow_file = base::resolve_path(inflow_file, directory);
    inflow_table = base::TimeSeries(prm.get_double("Steady flow"));
    if (!inflow_file.empty())
      inflow_table = base::read_time_series(inflow_file);
    inflow_positive_into_model = prm.get_bool("Inflow positive into model");
    profile                    = prm.get("Profile");
    fourier = prm.get("Interpolation") == "fourier" || profile == "womersley";
    fourier_modes = prm.get_integer("Fourier modes");
    prm.leave_subsection();
    prm.enter_subsection("Closed loop");
    closed_loop_file = prm.get("Network file");
    if (!closed_loop_file.empty())
      closed_loop_file = base::resolve_path(closed_loop_file, directory);
    closed_loop_faces.clear();
    for (const auto &entry :
         dealii::Utilities::split_string_list(prm.get("Coupled faces"), ';'))
      {
        const auto parts = dealii::Utilities::split_string_list(entry, ':');
        AssertThrow(parts.size() == 2 && !parts[0].empty() && !parts[1].empty(),
                    dealii::ExcMessage(
                      "Navier-Stokes/Closed loop: `" + entry +
                      "` in Coupled faces is not `cap: BLOCK`."));
        closed_loop_faces.emplace_back(parts[0], parts[1]);
      }
    if (!closed_loop_file.empty())
      closed_loop_period = lumped::read_svzerod_json(closed_loop_file)->period;
    AssertThrow(closed_loop_file.empty() == closed_loop_faces.empty(),
                dealii::ExcMessage(
                  "Navier-Stokes/Closed loop: a Network file needs its "
                  "Coupled faces, and Coupled faces need a Network file."));
    prm.leave_subsection();
    parse_initial_parameters(prm, directory);
    parse_checkpoint_parameters(prm);
    prm.enter_subsection("Output");
    output_every        = prm.get_integer("Fields every");
    write_mesh_complete = prm.get_bool("Mesh-complete");
    prm.leave_subsection();
    prm.leave_subsection();
  }



  double
  ThreeDRun::period() const
  {
    if (!closed_loop_file.empty())
      return closed_loop_period;
    return inflow_table.is_constant() ? 0. : inflow_table.period();
  }
} // namespace kessel::apps
