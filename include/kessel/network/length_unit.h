#ifndef KESSEL_NETWORK_LENGTH_UNIT_H
#define KESSEL_NETWORK_LENGTH_UNIT_H

#include <kessel/network/centerline.h>
#include <kessel/network/surface.h>
#include <kessel/network/volume_mesh.h>

#include <string>

namespace kessel::network
{
  /**
   * The length unit of a project's geometry files (surfaces, meshes,
   * centrelines): cm, mm or m. Kessel computes in cm; files in another unit
   * are scaled when read, so everything downstream stays CGS. Only lengths
   * are converted: inflow tables and outlet values are read in CGS.
   */
  struct LengthUnit
  {
    std::string name = "cm";

    /// Throws naming the allowed units unless @p unit is cm, mm or m.
    explicit LengthUnit(const std::string &unit = "cm");

    /// cm per unit: 1, 0.1 or 100.
    double
    cm_per_unit() const;

    bool
    is_cm() const;
  };

  /**
   * Converts the lengths of @p surface from @p unit to cm. mm are divided
   * by 10 rather than multiplied by 0.1 (which is not a binary fraction),
   * so a model written in mm from cm numbers reads back to exactly them.
   */
  void
  to_cm(Surface &surface, const LengthUnit &unit);

  /// The same for a volume mesh.
  void
  to_cm(VolumeMesh &mesh, const LengthUnit &unit);

  /// The same for a centreline: points, arc lengths and radii, and the
  /// areas (by the square).
  void
  to_cm(Centerline &centerline, const LengthUnit &unit);

  /// The inverse: a centreline in cm written in @p unit.
  void
  from_cm(Centerline &centerline, const LengthUnit &unit);

  /**
   * A warning if a vessel model in cm looks implausible for the unit it
   * was read in: its largest cap (or centreline) radius @p radius and its
   * bounding-box diagonal @p size (both cm after scaling) against the
   * range of human and animal vessel models (largest radius 0.02-3 cm,
   * size 0.2-200 cm). The warning names the unit that would fit; empty if
   * the model is plausible or no unit would fit better.
   */
  std::string
  length_unit_warning(const double       radius,
                      const double       size,
                      const LengthUnit  &unit,
                      const std::string &what);

  /// length_unit_warning() for a surface (radius from its largest cap).
  std::string
  length_unit_warning(const Surface     &surface,
                      const LengthUnit  &unit,
                      const std::string &what);

  /// length_unit_warning() for a centreline (its largest radius).
  std::string
  length_unit_warning(const Centerline  &centerline,
                      const LengthUnit  &unit,
                      const std::string &what);
} // namespace kessel::network

#endif
