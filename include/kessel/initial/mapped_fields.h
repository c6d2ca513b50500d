#ifndef KESSEL_INITIAL_MAPPED_FIELDS_H
#define KESSEL_INITIAL_MAPPED_FIELDS_H

#include <deal.II/base/function.h>
#include <deal.II/base/tensor.h>

#include <kessel/initial/centerline_map.h>
#include <kessel/network/vessel_network.h>
#include <kessel/oned/simulation.h>

#include <memory>
#include <string>
#include <vector>

namespace kessel::initial
{
  /// A 1D solution at every centreline point (numbered as CenterlineMap):
  /// flow (cm^3/s) and pressure (dyn/cm^2).
  struct CenterlineState
  {
    std::vector<double> flow, pressure;
  };

  /**
   * The 1D solution @p segments (one per segment of @p network, in its
   * order, as oned::RunSummary::final_solution) at the centreline points:
   * each point lies in the segment of its branch whose sample range holds
   * it, at the arc length from the segment start; linear between the 1D
   * nodes.
   */
  CenterlineState
  sample_oned_solution(const network::Centerline                &centerline,
                       const network::VesselNetwork             &network,
                       const std::vector<oned::SegmentSolution> &segments,
                       const CenterlineMap                      &map);

  /// A state per network segment at t = 0 (one value per segment of the
  /// network, in its order): its flow (cm^3/s) and the pressures
  /// (dyn/cm^2) at its inlet and outlet node.
  struct SegmentStates
  {
    std::vector<double> flow, inlet_pressure, outlet_pressure;
  };

  /**
   * Sets every centreline point of @p state to @p states of its network
   * segment (the segments' point ranges as in sample_oned_solution()):
   * the segment's flow, and its pressure linear in arc length from the
   * inlet to the outlet node.
   */
  void
  replace_segment_states(const network::Centerline    &centerline,
                         const network::VesselNetwork &network,
                         const CenterlineMap          &map,
                         const SegmentStates          &states,
                         CenterlineState              &state);

  /**
   * Nodal velocity (cm/s, components 0-2) and pressure (dyn/cm^2,
   * component 3) from a centreline state: p of the node's centreline
   * point; u = 2 (Q/A)(1 - r^2) t with the point's flow Q, section area A
   * and tangent t, and the node's radial coordinate r; each point's
   * velocity rescaled so that the flux through its sections, the
   * volume integral of u.t over the nodes of the points within one radius
   * along the branch divided by their arc length, equals the 1D flow (points
   * whose nodes fill more than 1.25 or less than 0.75 of their share of
   * the arc times the section area, such as the first ones after a
   * junction, stay out of the windows); zero
   * on walls; blended (five Jacobi sweeps of the velocity) within one
   * parent radius of every junction, where the flux is not controlled
   * (blending before the rescaling overshoots: the window estimate of the
   * flux assumes pipe flow along the tangent).
   */
  std::vector<dealii::Tensor<1, 4>>
  mapped_fields(const network::VolumeMesh &mesh,
                const network::Centerline &centerline,
                const CenterlineMap       &map,
                const CenterlineState     &state);

  /**
   * Values given at the nodes of a VolumeMesh as a deal.II function, for
   * interpolation onto a finite-element space whose support points are
   * those nodes (P1 tetrahedra, Q1 hexahedra): each point takes the value
   * of the nearest node (an R-tree lookup).
   */
  class NodalFunction : public dealii::Function<3>
  {
  public:
    NodalFunction(const std::vector<dealii::Point<3>>     &nodes,
                  const std::vector<dealii::Tensor<1, 4>> &values);
    ~NodalFunction() override;

    void
    vector_value(const dealii::Point<3> &p,
                 dealii::Vector<double> &values) const override;
    double
    value(const dealii::Point<3> &p,
          const unsigned int      component = 0) const override;

  private:
    struct Index;
    std::unique_ptr<Index>            index;
    std::vector<dealii::Tensor<1, 4>> data;
  };

  /**
   * Writes the map and the fields for ParaView: a .vtu of @p mesh with the
   * point arrays CenterlineId (the centreline point), BranchId,
   * RadialCoordinate, SectionArea (cm^2), Tangent, velocity (cm/s) and
   * pressure (dyn/cm^2).
   */
  void
  write_map(const std::string                       &filename,
            const network::VolumeMesh               &mesh,
            const network::Centerline               &centerline,
            const CenterlineMap                     &map,
            const std::vector<dealii::Tensor<1, 4>> &fields);
} // namespace kessel::initial

#endif
