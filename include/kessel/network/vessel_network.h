#ifndef KESSEL_NETWORK_VESSEL_NETWORK_H
#define KESSEL_NETWORK_VESSEL_NETWORK_H

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>

#include <kessel/network/centerline.h>
#include <kessel/network/outlet_conditions.h>
#include <kessel/oned/model.h>

#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace kessel::network
{
  /// How the reduced models are built from a centreline, and their physics
  /// (CGS).
  struct NetworkParameters
  {
    double max_segment_length = 2.;
    double max_area_change    = 0.25;
    double element_size       = 0.1;
    double density = 1.06, viscosity = 0.04;
    /// Olufsen wall law Eh/r0 = k1 exp(k2 r0) + k3 (dyn/cm^2, 1/cm).
    double k1 = 2e7, k2 = -22.5267, k3 = 8.65e5;
    /// E h of a membrane wall (dyn/cm): when positive, the 1D and 0D
    /// models take the membrane law of the 3D model's coupled momentum
    /// method (oned::Material::Law::membrane) instead of Olufsen's. Set by
    /// a 3D run with Wall model = cmm, not a parameter of its own.
    double membrane_eh = 0.;
    /// E h (dyn/cm) at a centreline sample where the membrane varies (a
    /// 3D run's Wall properties); empty: membrane_eh everywhere.
    std::function<double(const dealii::Point<3> &)> membrane_eh_at;
    double                                          reference_pressure = 0.;
    /// Inflow table (t [s], Q [cm^3/s]) and its sign convention.
    std::string      inflow_file;
    bool             inflow_positive_into_model = true;
    double           time_step                  = 1e-3;
    unsigned int     cycles                     = 10;
    unsigned int     zerod_steps_per_cycle      = 500;
    OutletConditions outlets;

    static void
    declare_parameters(dealii::ParameterHandler &prm);
    /// @p base_directory resolves the inflow file.
    void
    parse_parameters(dealii::ParameterHandler &prm,
                     const std::string        &base_directory);
  };

  /// A straight-line piece of a centreline branch with constant-taper
  /// geometry and its 0D elements.
  struct VesselSegment
  {
    std::string  name;
    unsigned int branch  = 0;
    double       length  = 0.;
    double       area_in = 0., area_out = 0.;
    /// Poiseuille resistance int 8 mu / (pi r^4) ds (dyn s/cm^5),
    /// compliance int 3 A r / (2 Eh) ds (Olufsen) or int 2 A r / (E h) ds
    /// (membrane) (cm^5/dyn), inductance
    /// int rho / A ds (g/cm^4).
    double resistance = 0., capacitance = 0., inductance = 0.;
    /// The membrane's E h along the segment (its length mean, dyn/cm; 0
    /// without a membrane wall): the 1D model's wall of the segment.
    double       membrane_eh = 0.;
    unsigned int inlet_node = 0, outlet_node = 0;
    /// Index range [first_point, last_point] of the segment's samples in its
    /// centreline branch (the 1D-to-3D map locates centreline points in it).
    std::size_t first_point = 0, last_point = 0;
    /// The cap this segment ends in (outlet segments only).
    std::string outlet;
  };

  /**
   * The reduced-order vessel network of a centreline: segments split by
   * length and area change, junctions at the bifurcations, the inlet and
   * outlets named after the caps nearest to the branch ends.
   */
  struct VesselNetwork
  {
    std::vector<dealii::Point<3>> nodes;
    std::vector<VesselSegment>    segments;
    struct Junction
    {
      unsigned int              node = 0;
      std::vector<unsigned int> inlets, outlets;
    };
    std::vector<Junction> junctions;
    std::string           inlet;

    double
    total_length() const;

    /// The svOneDSolver-style 1D model (segment 0 at the inlet).
    oned::Model
    oned_model(const NetworkParameters &parameters,
               const std::string       &name) const;

    /// The svZeroDSolver JSON (BloodVessel R, C, L; NORMAL_JUNCTIONs).
    nlohmann::ordered_json
    zerod_model(const NetworkParameters &parameters) const;
  };

  /**
   * Builds the network of @p centerline; @p caps are the cap names and
   * centroids (cm). Each outlet branch end takes the nearest cap, the inlet
   * likewise; a cap used twice or farther than three radii from its branch
   * end is an error.
   */
  VesselNetwork
  build_vessel_network(
    const Centerline                                            &centerline,
    const std::vector<std::pair<std::string, dealii::Point<3>>> &caps,
    const NetworkParameters                                     &parameters);
} // namespace kessel::network

#endif
