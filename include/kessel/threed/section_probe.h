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
   * effects at the caps; sample points outside the mesh (between a
   * polygonal section and the disc) are left out.
   */
  double
  section_mean_pressure(const NavierStokes         &solver,
                        const dealii::Point<3>     &centre,
                        const dealii::Tensor<1, 3> &normal,
                        const double                radius,
                        const unsigned int          n_radial  = 10,
                        const unsigned int          n_angular = 24);

  /**
   * Flux (cm^3/s) of the current velocity through the disc of @p radius
   * (cm) around @p centre along @p normal, by the same polar midpoint rule;
   * sample points outside the mesh count as zero, so a disc slightly larger
   * than the vessel integrates over the whole mesh section.
   */
  double
  section_flux(const NavierStokes         &solver,
               const dealii::Point<3>     &centre,
               const dealii::Tensor<1, 3> &normal,
               const double                radius,
               const unsigned int          n_radial  = 20,
               const unsigned int          n_angular = 48);

  /// A disc: centre (cm), normal, radius (cm).
  struct Disc
  {
    dealii::Point<3>     centre;
    dealii::Tensor<1, 3> normal;
    double               radius;
  };

  /// section_flux() of many discs with one point search (each search
  /// builds deal.II's vertex-to-cell map, which dominates on small sets).
  std::vector<double>
  section_fluxes(const NavierStokes      &solver,
                 const std::vector<Disc> &discs,
                 const unsigned int       n_radial  = 20,
                 const unsigned int       n_angular = 48);
} // namespace kessel::threed

#endif
