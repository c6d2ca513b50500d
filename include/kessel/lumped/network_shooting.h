#ifndef KESSEL_LUMPED_NETWORK_SHOOTING_H
#define KESSEL_LUMPED_NETWORK_SHOOTING_H

#include <kessel/lumped/model.h>

#include <memory>
#include <string>
#include <vector>

namespace kessel::lumped
{
  /**
   * The limit cycle of a 0D network (an svZeroDSolver model, with valves,
   * stenosis terms or any other nonlinearity) driven at its FLOW block by
   * one recorded cycle of an outlet flow Q(t), linear between samples. The
   * linear outlet theory (LinearOutlet) has no exact cycle for such a
   * network. The cycle is found by shooting, not by simulating until it
   * settles: Newton on the phase-0 state z = (y, y') of the cycle map Phi
   * (the network's own generalised-alpha steps, one per sample interval),
   *   z <- z - (J - I)^{-1} (Phi(z) - z),
   * with the monodromy matrix J = dPhi/dz by finite differences (2n + 1
   * cycles per iteration for n unknowns; the networks are small). The
   * moduli of J's eigenvalues (the Floquet multipliers) at the cycle give
   * the network's time constants on that cycle, tau = -T / ln|mu|.
   */
  class NetworkShooting
  {
  public:
    /**
     * The network of the svZeroDSolver JSON @p filename, seen from its FLOW
     * block @p inlet (empty: the only one), whose flow is replaced by the
     * recorded one; stepped with the file's rho_infinity.
     */
    NetworkShooting(const std::string &filename, const std::string &inlet);

    struct Cycle
    {
      /// The periodic pressure at the inlet at every sample (dyn/cm^2).
      std::vector<double> pressure;
      /// Newton iterations, and the final |Phi(z) - z| relative to |z|.
      unsigned int iterations = 0;
      double       residual   = 0.;
      /// Floquet multipliers' moduli, largest first.
      std::vector<double> multipliers;
    };

    /**
     * The periodic cycle under the flow samples @p flow at @p times (one
     * closed cycle: the last sample is the first one's phase a period
     * later; a repeated time is a zero-length interval). Throws if Newton
     * does not converge, saying so.
     */
    Cycle
    periodic_cycle(const std::vector<double> &times,
                   const std::vector<double> &flow) const;

    /// The time constants (s, slowest first) of the last periodic_cycle()
    /// (-T / ln|mu| of its multipliers below 1); empty before.
    std::vector<double>
    time_constants() const;

    const std::string &
    file() const
    {
      return filename;
    }

  private:
    std::string filename, inlet;
    double      rho_infinity;
    /// The last cycle's time constants (the monitors ask for them after
    /// computing the cycle).
    mutable std::vector<double> last_time_constants;
  };
} // namespace kessel::lumped

#endif
