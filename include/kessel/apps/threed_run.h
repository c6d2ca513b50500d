#ifndef KESSEL_APPS_THREED_RUN_H
#define KESSEL_APPS_THREED_RUN_H

#include <deal.II/base/parameter_handler.h>

#include <kessel/apps/threed_checkpoint.h>
#include <kessel/coupling/outlet_model.h>
#include <kessel/initial/oned_start.h>
#include <kessel/initial/steady_start.h>
#include <kessel/network/vessel_network.h>
#include <kessel/threed/flow_mesh.h>
#include <kessel/threed/navier_stokes.h>

#include <map>
#include <memory>
#include <ostream>
#include <string>

namespace kessel::apps
{
  /**
   * A 3D run from a parameter file (`set Model = navier-stokes`, prm
   * `subsection Navier-Stokes`): mesh, inlet flow and profile, outlet
   * conditions by cap name, time stepping; writes outlets.csv every step
   * (rank 0, flushed, readable by `kessel periodicity`) and PVTU/PVD fields.
   */
  class ThreeDRun
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);
    void
    parse_parameters(dealii::ParameterHandler &prm,
                     const std::string        &base_directory);
    /// prm `Navier-Stokes/Checkpoint` (in threed_checkpoint.cc).
    static void
    declare_checkpoint_parameters(dealii::ParameterHandler &prm);
    void
    parse_checkpoint_parameters(dealii::ParameterHandler &prm);
    /// prm `Navier-Stokes/Initial condition` (in threed_start.cc).
    static void
    declare_initial_parameters(dealii::ParameterHandler &prm);
    void
    parse_initial_parameters(dealii::ParameterHandler &prm,
                             const std::string        &base_directory);
    /// The mesh and the solver with its inlet and outlets, set up.
    struct Simulation
    {
      threed::FlowMesh                       mesh;
      std::unique_ptr<threed::NavierStokes>  solver;
      unsigned int                           inlet_id = 0;
      std::shared_ptr<threed::InflowProfile> inflow;
      /// Outlet models by face id (RCRs start at Pc = Pd).
      std::map<unsigned int, std::shared_ptr<coupling::OutletModel>> outlets;
      /// The closed loop's 0D network (null without one).
      std::shared_ptr<coupling::LumpedNetworkCoupling> network;
      /// Time spent building the mesh (s).
      double mesh_seconds = 0.;
    };

    /// Builds the simulation on @p comm (MPI must be initialised); @p log
    /// receives rank 0's messages.
    std::unique_ptr<Simulation>
    make_simulation(const MPI_Comm comm, std::ostream &log) const;

    /// Writes every outlet's model in the BC.json layout of `kessel
    /// periodicity` ({"period_s": T, "rcr": {cap: {Rp, C, Rd, Po, Pc0}}},
    /// Pc0 the capacitor pressure at t = 0; resistance and pressure
    /// outlets under "resistance" and "pressure"), so that an outlet
    /// history can be checked without the parameter file.
    void
    write_outlet_bcs(const std::string                   &filename,
                     const std::map<std::string, double> &pc0 = {}) const;

    /**
     * Applies the Initial condition (prm `subsection Initial condition`):
     * zero (u = 0, p = 0, capacitors at Pd); steady (a steady solve at the
     * mean inflow with each RCR as Rp + Rd, capacitors charged to
     * Pd + Rd Q); 1d (the periodic 1D solution of the centreline's model
     * mapped onto the mesh, capacitors from the 1D outlets). Returns each RCR
     * cap's initial capacitor pressure (dyn/cm^2) by name. Collective.
     */
    std::map<std::string, double>
    apply_initial_condition(Simulation &simulation, std::ostream &log) const;

    /// The steady solve of the steady start (and of the 1d start's
    /// calibration): the mean inflow, each RCR as Rp + Rd and each linear
    /// outlet network as its DC resistance, the pulsatile conditions put
    /// back after. Leaves the steady fields in the solver. Collective.
    initial::SteadyStart
    steady_solve(Simulation &simulation, std::ostream &log) const;

    /// Restores the solver and outlet states of the newest readable
    /// checkpoint in the output directory (read on rank 0, broadcast) and
    /// returns it. Collective.
    ThreeDCheckpoint
    load_checkpoint(Simulation &simulation, std::ostream &log) const;

    /// The centreline of the 1D initial condition: the Centerline file (in
    /// the mesh's Length unit, converted to cm; a warning to @p log if the
    /// unit looks wrong; its inlet end nearest the inflow cap of @p mesh
    /// where the file does not tell), or the exact one of a built-in model.
    network::Centerline
    initial_centerline(std::ostream              &log,
                       const network::VolumeMesh *mesh = nullptr) const;

    /// The options of the 1D initial condition: Reduced models with this
    /// run's inflow, outlet conditions, density and viscosity; results in
    /// <Output directory>/initial.
    initial::OneDStartOptions
    oned_start_options(const network::VolumeMesh &mesh) const;

    /// What a run did and how long its stages took (wall s, rank 0).
    struct Statistics
    {
      double       mesh_seconds = 0., initial_seconds = 0., solve_seconds = 0.;
      unsigned int steps = 0, cycles = 0;
      bool         periodic = false;
      /// With Run until periodic: per complete cycle, the largest asymptotic
      /// error and flow cyclic error over the RCR outlets, and each outlet's
      /// mean pressure (dyn/cm^2) and asymptotic error.
      std::vector<double>              asymptotic_error, flow_error;
      std::vector<std::string>         outlets;
      std::vector<std::vector<double>> mean_pressure, outlet_error;
    };

    /// Runs (initialising MPI if the launcher did not); returns the exit
    /// code and fills @p statistics if given.
    int
    run(std::ostream &log, Statistics *statistics = nullptr) const;

    threed::MeshSource     mesh;
    threed::FlowParameters flow;
    std::string            output_directory;
    /// The parameter file and its complete parameter set (written to
    /// parameters.used.prm beside the results once the run has started).
    std::string  parameter_file, used_parameters;
    unsigned int n_steps = 10;
    std::string  inlet_name;
    std::string  inflow_file;
    /// The inflow table, read once (constant Steady flow without a file).
    base::TimeSeries inflow_table;
    bool             inflow_positive_into_model = true;
    std::string      profile                    = "parabolic";
    bool             fourier                    = false;
    unsigned int     fourier_modes              = 10;
    /// A closed loop (prm `Closed loop`): the svZeroDSolver network file
    /// and its coupling block for each cap it closes (cap, block), in the
    /// order given; empty without one.
    std::string                                      closed_loop_file;
    std::vector<std::pair<std::string, std::string>> closed_loop_faces;
    /// The closed loop's cardiac period (s), from its network file.
    double closed_loop_period = 0.;

    /// The cardiac period (s): the closed loop's, else the inflow File's
    /// (0 for a steady inflow).
    double
    period() const;
    /// The outlet conditions by cap, from the inline list or the files.
    network::OutletConditions outlet_conditions;
    bool                      until_periodic        = false;
    double                    periodicity_tolerance = 0.01;
    unsigned int              maximum_cycles        = 20;
    /// none or surrogate-newton (initial::OutletShooting after every
    /// cycle of a run until periodic).
    std::string  outlet_acceleration = "none";
    unsigned int output_every        = 0;
    /// Write the mesh as SimVascular's mesh-complete folder too.
    bool write_mesh_complete = false;
    /// Checkpoints every this many steps (0: none) and at the end of every
    /// cycle of a run until periodic; the newest kept of them survive.
    unsigned int checkpoint_every = 0, checkpoints_kept = 2;
    /// Wall time between checkpoints in minutes (0: never by time).
    double checkpoint_minutes = 30.;
    /// Continue from the newest checkpoint instead of the initial condition.
    bool resume = false;
    /// `kessel pipeline --resume` of a start without a 3D checkpoint: the
    /// 1d initial condition recorded in <Output directory>/initial/start.bin
    /// by an earlier run with the same parameters is used as it is, and an
    /// unfinished 1D run continues from its newest checkpoint.
    bool resume_stages = false;
    /// Initial condition: zero, steady or 1d.
    std::string  initial_condition = "zero";
    std::string  centerline_file;
    double       oned_tolerance      = 1e-3;
    unsigned int oned_maximum_cycles = 60;
    /// Projection of the mapped 1D velocity: none or stokes.
    std::string projection = "stokes";
    /// Calibration of the 1D start's capacitor charges: none or steady.
    std::string calibration = "none";
    /// Factor on the 1D model's wall stiffness (the 3D walls are rigid).
    double       oned_stiffness       = 10.;
    double       steady_time_step     = 0.;
    unsigned int steady_maximum_steps = 40;
    double       steady_tolerance     = 1e-6;
    /// The reduced-model parameters (prm `Reduced models`) for the 1D
    /// initial condition; inflow and outlets are the 3D run's.
    network::NetworkParameters reduced;
  };
} // namespace kessel::apps

#endif
