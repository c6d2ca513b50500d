#ifndef KESSEL_APPS_THREED_RUN_H
#define KESSEL_APPS_THREED_RUN_H

#include <deal.II/base/parameter_handler.h>

#include <kessel/threed/flow_mesh.h>
#include <kessel/threed/navier_stokes.h>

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
    /// The mesh and the solver with its inlet and outlets, set up.
    struct Simulation
    {
      threed::FlowMesh                      mesh;
      std::unique_ptr<threed::NavierStokes> solver;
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
    write_outlet_bcs(const std::string &filename) const;

    /// Runs (initialising MPI if the launcher did not); returns the exit
    /// code.
    int
    run(std::ostream &log) const;

    threed::MeshSource     mesh;
    threed::FlowParameters flow;
    std::string            output_directory;
    unsigned int           n_steps = 10;
    std::string            inlet_name;
    std::string            inflow_file;
    double                 steady_inflow              = 1.;
    bool                   inflow_positive_into_model = true;
    std::string            profile                    = "parabolic";
    bool                   fourier                    = false;
    unsigned int           fourier_modes              = 10;
    std::string            outlet_conditions;
    bool                   until_periodic        = false;
    double                 periodicity_tolerance = 0.01;
    unsigned int           maximum_cycles        = 20;
    unsigned int           output_every          = 0;
  };
} // namespace kessel::apps

#endif
