#ifndef KESSEL_ONED_MODEL_H
#define KESSEL_ONED_MODEL_H

#include <deal.II/base/point.h>

#include <kessel/oned/material.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace kessel::oned
{
  /// A vessel segment between two nodes (CGS: lengths in cm, areas in cm^2,
  /// flows in cm^3/s).
  struct Segment
  {
    std::string  name;
    unsigned int id         = 0;
    double       length     = 0.;
    unsigned int n_elements = 1;
    unsigned int inlet_node = 0, outlet_node = 0;
    /// Reference areas S0 at the inlet and outlet (linear in between).
    double      area_in = 0., area_out = 0.;
    double      initial_flow = 0.;
    std::string material;
    /// svOneDSolver loss type (NONE, STENOSIS).
    std::string loss = "NONE";
    /// Outlet boundary condition type (NOBOUND, RESISTANCE, RCR, PRESSURE,
    /// ...) and the name of its data table.
    std::string outlet_condition = "NOBOUND";
    std::string outlet_table;
    /// LPN outlets (Kessel only; svOneDSolver's files cannot hold them):
    /// the svZeroDSolver JSON network and its FLOW condition that takes the
    /// outlet flow (empty: its only one).
    std::string outlet_network, outlet_network_inlet;
    /// svOneDSolver's upstreamSeg (used by STENOSIS).
    unsigned int upstream_segment = 0;

    /// Radius at z (cm): linear between the end radii (svOneDSolver).
    double
    reference_radius(const double z) const
    {
      const double r_in  = std::sqrt(area_in / M_PI);
      const double r_out = std::sqrt(area_out / M_PI);
      return r_in + (r_out - r_in) * z / length;
    }

    /// S0(z) = pi r0(z)^2 in cm^2.
    double
    reference_area(const double z) const
    {
      const double r = reference_radius(z);
      return M_PI * r * r;
    }

    /// dS0/dz at z (cm).
    double
    reference_area_derivative(const double z) const
    {
      const double r_in  = std::sqrt(area_in / M_PI);
      const double r_out = std::sqrt(area_out / M_PI);
      return 2. * M_PI * reference_radius(z) * (r_out - r_in) / length;
    }
  };

  /// A junction at a node: inlet segments end there, outlet ones start
  /// (indices into Model::segments, as svOneDSolver's JOINTINLET/OUTLET).
  struct Joint
  {
    std::string               name;
    unsigned int              node = 0;
    std::vector<unsigned int> inlet_segments, outlet_segments;
  };

  /// svOneDSolver's SOLVEROPTIONS.
  struct SolverOptions
  {
    double       time_step           = 0.;
    unsigned int steps_between_saves = 1;
    unsigned int max_steps           = 0;
    unsigned int quadrature_points   = 2;
    std::string  inlet_table;
    /// FLOW or PRESSURE (PRESSURE_WAVE is read as PRESSURE).
    std::string inlet_condition = "FLOW";
    double      tolerance       = 1e-8;
    bool        stabilization   = true;
  };

  /// A 1D network as svOneDSolver describes it.
  struct Model
  {
    std::string                                                   name;
    std::map<unsigned int, dealii::Point<3>>                      nodes;
    std::vector<Segment>                                          segments;
    std::vector<Joint>                                            joints;
    std::map<std::string, std::vector<std::pair<double, double>>> tables;
    std::map<std::string, Material>                               materials;
    SolverOptions                                                 options;
    /// OUTPUT card: TEXT, VTK or BOTH.
    std::string output_format = "TEXT";
    /**
     * Junctions: equal total pressure P + rho Q^2/(2 S^2) instead of equal
     * static pressure (svOneDSolver's choice, the default).
     */
    bool                     total_pressure_junctions = false;
    std::vector<std::string> warnings;

    /// Index into segments of the segment with id @p id (throws if none).
    unsigned int
    segment_index(const unsigned int id) const;
  };
} // namespace kessel::oned

#endif
