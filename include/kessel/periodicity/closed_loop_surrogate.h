#ifndef KESSEL_PERIODICITY_CLOSED_LOOP_SURROGATE_H
#define KESSEL_PERIODICITY_CLOSED_LOOP_SURROGATE_H

#include <kessel/lumped/limit_cycle.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace kessel::periodicity
{
  /**
   * The periodic state of a coupled model inside a closed 0D loop (a 3D
   * aorta between a heart and its systemic beds). The loop has no
   * prescribed flow, so the outlet-wise asymptotic error does not apply,
   * and the loop's limit cycle depends on the coupled model as much as on
   * the network. The coupled model is therefore replaced by a 0D stand-in
   * fitted to its last cycle, and the limit cycle of that whole 0D loop is
   * found by shooting (lumped::find_limit_cycle()): the analogue of the
   * asymptotic error, which drives each RCR with the simulated flow.
   *
   * The stand-in is a star: from the inlet face (the network's coupling
   * block at location outlet, which drains the network into the coupled
   * model) one vessel to each outlet face, P_in - P_i = R_i Q_i + L_i
   * dQ_i/dt, R_i and L_i fitted by least squares to the cycle's face
   * pressures and flows (L_i >= 0, R_i >= 0). It keeps the network's names:
   * the coupling blocks become junctions of the same names, so that every
   * unknown of the network is an unknown of the stand-in loop of the same
   * name (the stand-in's vessels are `3D_<face block>`).
   */
  class ClosedLoopSurrogate
  {
  public:
    /**
     * @p network_json: the loop as svZeroDSolver JSON (CGS); @p faces: its
     * FLOW coupling blocks in the coupled model's face order, exactly one
     * of them at location outlet (the inlet).
     */
    ClosedLoopSurrogate(const std::string              &network_json,
                        const std::vector<std::string> &faces);

    /// The stand-in fitted to one cycle, per face (zero at the inlet).
    struct Fit
    {
      std::vector<double> resistance, inductance;
    };

    /**
     * Fits the stand-in to samples at spacing @p dt (s): @p flows[face][k]
     * the face flows (cm^3/s, outward of the coupled model), @p
     * pressures[face][k] the face pressures (dyn/cm^2).
     */
    Fit
    fit(const std::vector<std::vector<double>> &flows,
        const std::vector<std::vector<double>> &pressures,
        const double                            dt) const;

    /// The stand-in loop as svZeroDSolver JSON, @p points per cycle.
    std::string
    loop_json(const Fit &fit, const unsigned int points) const;

    /// The stand-in loop's limit cycle (its samples: the chambers'
    /// pressures and volumes and the face flows, all unknowns of the
    /// network) and its phase-0 state by name.
    struct Prediction
    {
      lumped::LimitCycle                               cycle;
      std::map<std::string, std::pair<double, double>> start;
    };

    /**
     * Shoots the stand-in loop of @p fit with @p points per cycle, from
     * @p guess: the network's state (y, y') by its names; the stand-in's
     * own unknowns start from the face values. Throws if the shooting
     * does not converge.
     */
    Prediction
    predict(const Fit                                              &fit,
            const unsigned int                                      points,
            const std::map<std::string, std::pair<double, double>> &guess,
            const double tolerance = 1e-8) const;

    /// Index of the inlet among the faces.
    unsigned int
    inlet() const;

    /// The network's connection at face @p i (`<upstream>:<downstream>`),
    /// whose pressure is the face's traction.
    std::string
    face_connection(const unsigned int i) const;

  private:
    std::string              network;
    std::vector<std::string> faces;
    /// Per face: the block it is connected to, and whether it is the inlet.
    std::vector<std::string> connected;
    unsigned int             inlet_face = 0;
  };
} // namespace kessel::periodicity

#endif
