#ifndef KESSEL_LUMPED_LINEAR_NETWORK_H
#define KESSEL_LUMPED_LINEAR_NETWORK_H

#include <kessel/lumped/linear_outlet.h>
#include <kessel/lumped/model.h>

#include <memory>
#include <string>

namespace kessel::lumped
{
  /**
   * A 0D network (an svZeroDSolver model) seen from one of its FLOW
   * boundary conditions, @p inlet, whose flow becomes the outlet flow Q of a
   * 1D or 3D model and whose pressure is that outlet's pressure: the
   * network's DAE E y' + F y + c(t) + B Q = 0 reduced to the LinearOutlet
   * dx/dt = M x + b Q + S s(t), P = c.x + d Q + e.s(t).
   *
   * E and F are the network's own Jacobians, c(t) its residual at y = 0
   * (every table of its blocks: Pd, Pim, P(t)), B the unit flow at the inlet
   * row. With the SVD E = U diag(sigma) V^T the algebraic part
   * (the rows of the zero singular values) is eliminated, which needs it to
   * be solvable for its unknowns (index 1; every svZeroDSolver network of
   * resistors, capacitors, inductors, RCR and coronary blocks is). The
   * states are the network's stored quantities, x = W y for independent
   * rows W of E scaled to a largest coefficient of 1 (a capacitor's
   * pressure, an inductor's flow), named `<block>:<equation>`.
   *
   * Throws, with the reason and @p where in the message, if @p inlet is no
   * FLOW block of @p model, if the network is not linear and
   * time-invariant (valves, stenosis terms, a time-varying resistance),
   * if its algebraic part is singular, or if a table's period differs from
   * @p period (s; not checked if 0).
   */
  LinearOutlet
  linear_outlet_of_network(std::shared_ptr<Model> model,
                           const std::string     &inlet,
                           const double           period,
                           const std::string     &where);

  /**
   * Why the network of @p model seen from its FLOW block @p inlet is not
   * linear and time-invariant (the checks of linear_outlet_of_network()),
   * or empty if it is: a network with valves or stenosis terms is coupled
   * through its own 0D blocks instead (coupling::LumpedOutlet), and its
   * periodic state found by shooting (lumped::NetworkShooting).
   */
  std::string
  network_nonlinearity(std::shared_ptr<Model> model,
                       const std::string     &inlet,
                       double                 period);

  /// The FLOW block of @p model that takes the outlet flow: @p inlet, or
  /// if that is empty the network's only FLOW boundary condition (@p
  /// filename names the network in messages).
  std::string
  outlet_network_inlet(const Model       &model,
                       const std::string &inlet,
                       const std::string &filename);

  /**
   * The network of the svZeroDSolver JSON @p filename with its inlet
   * @p inlet (empty: the one FLOW boundary condition) as a LinearOutlet
   * (linear_outlet_of_network()).
   */
  LinearOutlet
  read_linear_outlet_network(const std::string &filename,
                             const std::string &inlet,
                             const double       period);
} // namespace kessel::lumped

#endif
