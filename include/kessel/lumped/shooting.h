#ifndef KESSEL_LUMPED_SHOOTING_H
#define KESSEL_LUMPED_SHOOTING_H

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <functional>
#include <string>
#include <vector>

namespace kessel::lumped
{
  /**
   * Newton's method on the fixed point z = Phi(z) of a cycle map (the
   * periodic state of a 0D network at phase 0, z = (y, y')):
   *   z <- z - lambda (J - I)^+ (Phi(z) - z),
   * the monodromy matrix J = dPhi/dz by forward differences (one cycle per
   * column), lambda halved until the error falls. Multipliers of exactly 1
   * (a closed loop conserves its blood volume: every volume has its own
   * cycle) make J - I singular; the step then leaves the map's invariant
   * g.z (g the left null vector of J - I) unchanged, so that the cycle
   * found has the start's volume, as a long run has.
   */
  struct ShootingResult
  {
    /// The periodic state at phase 0.
    dealii::Vector<double> z;
    /// Newton iterations, and the final max|Phi(z) - z| over the first
    /// n_y entries relative to max|z| over them.
    unsigned int iterations = 0;
    double       residual   = 0.;
    /// The error before each iteration and at the end.
    std::vector<double> history;
    /// The monodromy matrix at (or next to) the periodic state.
    dealii::FullMatrix<double> monodromy;
    /// Moduli of its eigenvalues (Floquet multipliers), largest first.
    std::vector<double> multipliers;
    /// Multipliers taken as neutral (invariants of the map).
    unsigned int n_neutral = 0;
  };

  /**
   * Shoots from @p start. @p n_y: how many leading entries of z the error
   * measures (the y part). Throws with @p what in the message if the error
   * does not reach @p tolerance in @p max_iterations. With @p central the
   * monodromy matrix is taken by central differences (twice the cycles):
   * the invariants it finds are then exact to ~1e-10 instead of ~1e-7,
   * and so is the kept blood volume of a closed loop. With @p scales (a
   * typical size of every entry of z, > 0) the error is measured entry by
   * entry relative to them, the difference steps are relative to them, and
   * the singular values are those of the scaled J - I (unknowns of very
   * different sizes: m^3 and Pa).
   */
  ShootingResult
  shoot(
    const std::function<dealii::Vector<double>(const dealii::Vector<double> &)>
                                 &cycle,
    const dealii::Vector<double> &start,
    const unsigned int            n_y,
    const double                  tolerance,
    const unsigned int            max_iterations,
    const std::string            &what,
    const bool                    central = false,
    const std::vector<double>    &scales  = {});
} // namespace kessel::lumped

#endif
