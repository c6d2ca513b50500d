#ifndef KESSEL_INITIAL_OUTLET_SHOOTING_H
#define KESSEL_INITIAL_OUTLET_SHOOTING_H

#include <deal.II/lac/full_matrix.h>

#include <kessel/lumped/linear_outlet.h>
#include <kessel/lumped/windkessel.h>

#include <vector>

namespace kessel::initial
{
  /**
   * Surrogate-Newton shooting of the outlet capacitor pressures (Kessel's
   * own, METHODS.md "Outlet-state shooting"). In a rigid-wall model the slow
   * states are the m RCR capacitor pressures P; one cycle maps them affinely,
   * P_end = A P_start + b. After each cycle one Newton step on
   * F(P) = P_end(P) - P with a surrogate's Jacobian,
   *   P <- P + (I - A_s)^{-1} (P_end - P),
   * replaces the capacitor pressures. The surrogate is the star network of
   * the outlet RCRs around one node (the rigid vessel's resistance is small
   * against the proximal resistances; incompressible, so the inflow only
   * enters b): C_k dP_k/dt = (P_0 - P_k)/Rp_k - (P_k - Pd_k)/Rd_k with
   * sum_k (P_0 - P_k)/Rp_k = Q_in; A_s = exp(M T) of its homogeneous part,
   * by RK4 over one period for each unit vector. The naive jump of every
   * P_k to its own limit cycle is unstable for tau/T > 1.44 (outlets trade
   * flow); this step is not.
   *
   * The same for any linear outlet networks (coronaries, LPNs; the
   * whole state vector of each): outlet k is dx_k/dt = M_k x_k + b_k Q_k,
   * P_k = c_k.x_k + d_k Q_k (lumped::LinearOutlet without its sources),
   * its flow Q_k = (P_0 - c_k.x_k)/d_k from the common node P_0 with
   * sum_k Q_k = 0; for RCRs this is the star above. Each outlet needs a
   * series resistance d_k > 0 (Rp, Ra1).
   */
  /**
   * dx/dt = M x of the star network of @p outlets (see OutletShooting)
   * without inflow and sources. With a @p centre compliance > 0 (cm^5/dyn:
   * a deformable 3D wall's dV/dp) the centre node stores volume, C_0 dP_0/dt
   * = Q_in - sum_k (P_0 - c_k.x_k)/d_k, and its pressure P_0 is the last
   * state; without, P_0 follows the outlets at once.
   */
  dealii::FullMatrix<double>
  star_matrix(const std::vector<lumped::LinearOutlet> &outlets, double centre);

  /// The time constants (s, slowest first) of star_matrix(): the whole
  /// model's modes. A compliant wall lengthens the slowest one, about
  /// Rd (C + C_0) for one RCR with Rp << Rd.
  std::vector<double>
  star_time_constants(const std::vector<lumped::LinearOutlet> &outlets,
                      double                                   centre);

  class OutletShooting
  {
  public:
    OutletShooting(const std::vector<lumped::RCRParameters> &outlets,
                   double                                    period);
    /// The star of linear outlet networks; the states of all outlets
    /// stacked in their order. With a @p centre compliance (a deformable
    /// wall's, star_matrix()) its pressure P_0 is the last state.
    OutletShooting(const std::vector<lumped::LinearOutlet> &outlets,
                   double                                   period,
                   double                                   centre = 0.);

    /// The Newton step of any surrogate's cycle map @p cycle_map (e.g.
    /// StarNetwork's, fitted to a cycle of the run); time_constants() is
    /// then empty.
    explicit OutletShooting(const dealii::FullMatrix<double> &cycle_map);

    /// The capacitor pressures (dyn/cm^2; every network state, stacked)
    /// for the next cycle from those at the start and the end of the last
    /// one.
    std::vector<double>
    step(const std::vector<double> &start,
         const std::vector<double> &end) const;

    /// The surrogate's cycle map A_s.
    const dealii::FullMatrix<double> &
    cycle_map() const;

    /// The time constants (s, slowest first) of the star network: the
    /// whole outlet system's modes, whose slowest predicts the cycles from
    /// rest better than any single outlet's (the outlets exchange flow).
    std::vector<double>
    time_constants() const;

  private:
    /// exp(M T) by RK4 per unit vector.
    static dealii::FullMatrix<double>
    exponential_map(const dealii::FullMatrix<double> &M, double period);

    void
    set_map(const dealii::FullMatrix<double> &cycle_map);

    dealii::FullMatrix<double> star, map, newton;
  };
} // namespace kessel::initial

#endif
