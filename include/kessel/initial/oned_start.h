#ifndef KESSEL_INITIAL_ONED_START_H
#define KESSEL_INITIAL_ONED_START_H

#include <deal.II/base/tensor.h>

#include <kessel/initial/centerline_map.h>
#include <kessel/initial/mapped_fields.h>
#include <kessel/network/vessel_network.h>

#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace kessel::initial
{
  /// How the 1D initial condition is computed.
  struct OneDStartOptions
  {
    /// The reduced-model parameters, with the 3D run's inflow, outlet
    /// conditions, density and viscosity filled in.
    network::NetworkParameters network;
    /// Periodicity tolerance of the 1D run (fraction) and its cycle limit.
    double       tolerance      = 1e-3;
    unsigned int maximum_cycles = 60;
    /// Where the 1D run writes its results (svOneDSolver .dat files,
    /// outlets.csv, periodicity.csv) and the map (map.vtu).
    std::string output_directory;
    /// The 1D run's checkpoints there: at every cycle end and every this
    /// many minutes of wall time (0: cycle ends only); @p resume continues
    /// from the newest.
    double checkpoint_minutes = 30.;
    bool   resume             = false;
    /// If set, the flow and pressures of each network segment to map
    /// instead of the 1D model's (the 3D model's expected state at t = 0
    /// of the Pressure calibration).
    std::function<SegmentStates(const network::VesselNetwork &)> segment_states;
  };

  /// The 1D solution mapped onto a 3D mesh.
  struct OneDStart
  {
    network::VesselNetwork network;
    CenterlineMap          map;
    CenterlineState        state;
    /// Nodal velocity (cm/s) and pressure (dyn/cm^2) of the mesh.
    std::vector<dealii::Tensor<1, 4>> fields;
    /// The 1D outlets' capacitor pressures (dyn/cm^2) by cap name.
    std::map<std::string, double> capacitor_pressures;
    /// The states of the other outlet networks (a coronary's P_Ca and
    /// dP_Cc, dyn/cm^2) by cap name.
    std::map<std::string, std::vector<double>> outlet_states;
    /// Each watched outlet's mean flow (cm^3/s, out of the model) over the
    /// last, periodic 1D cycle, by cap name.
    std::map<std::string, double> mean_outlet_flows;
    unsigned int                  oned_cycles   = 0;
    bool                          oned_periodic = false;
    double                        oned_seconds = 0., map_seconds = 0.;
  };

  /**
   * The 1D initial condition of a 3D run (Pfaller et al. 2021): the 1D
   * model of @p centerline (outlets named after the mesh's caps), run until
   * periodic, its state at the end of the last cycle (phase 0) mapped onto
   * @p mesh (map_centerline(), mapped_fields()); writes map.vtu and the 1D
   * results into the output directory. Serial: call it on one rank.
   */
  OneDStart
  compute_oned_start(const network::VolumeMesh &mesh,
                     const network::Centerline &centerline,
                     const OneDStartOptions    &options,
                     std::ostream              &log);

  /// Cap names and centroids (cm) of @p mesh, to name the network's ends.
  std::vector<std::pair<std::string, dealii::Point<3>>>
  cap_centroids(const network::VolumeMesh &mesh);
} // namespace kessel::initial

#endif
