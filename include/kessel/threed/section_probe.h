#ifndef KESSEL_THREED_SECTION_PROBE_H
#define KESSEL_THREED_SECTION_PROBE_H

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

namespace kessel::threed
{
  class NavierStokes;

  /**
   * Mean pressure (dyn/cm^2) over the disc of @p radius (cm) around
   * @p centre normal to @p normal, sampled on a polar grid (area-weighted
   * midpoint rule). Interior sections give pressure drops free of the end
   * effects at the caps; every sample point must lie in the mesh.
   */
  double
  section_mean_pressure(const NavierStokes         &solver,
                        const dealii::Point<3>     &centre,
                        const dealii::Tensor<1, 3> &normal,
                        const double                radius,
                        const unsigned int          n_radial  = 10,
                        const unsigned int          n_angular = 24);
} // namespace kessel::threed

#endif
