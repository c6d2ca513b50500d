#ifndef KESSEL_INITIAL_STAR_NETWORK_H
#define KESSEL_INITIAL_STAR_NETWORK_H

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <kessel/lumped/linear_outlet.h>

#include <vector>

namespace kessel::initial
{
  /**
   * The star network of an outlet system, stepped the way a coupled 3D run
   * steps its outlets: every outlet k hangs on one node P_0 through a branch
   * of resistance R_k (dyn s/cm^5), inertance L_k (g/cm^4) and a constant
   * pressure drop, the 3D model's share of the path from the inlet to cap
   * k; the flows at each
   * step's end follow from sum_k Q_k = Q(t), the recorded total outflow;
   * each outlet takes its exact step with its flow linear over the step.
   *
   * Why: OutletShooting's continuous star leaves the 3D branches out. On
   * the coronary demo the small branches carry a 3D resistance of several
   * per cent of their Ra1, and the surrogate-Newton step then lands 1.3 %
   * off the periodic state; a third cycle is needed. Fitting the branches
   * to the cap flows of the cycle just run, and stepping with the run's
   * time step, gives a cycle map close to the 3D run's own (0.5 % after
   * the step; doc/initial.md).
   */
  class StarNetwork
  {
  public:
    /// The branches (one value per outlet).
    struct Branches
    {
      std::vector<double> resistance, inertance;
      /// A constant pressure drop (dyn/cm^2) as well: the 3D model's
      /// convective losses and recovery, which would otherwise bias R_k.
      std::vector<double> pressure_drop;
    };

    /**
     * The star of @p outlets (their sources included) over @p n_steps
     * steps of @p time_step (s) from @p start_time (s).
     */
    StarNetwork(const std::vector<lumped::LinearOutlet> &outlets,
                double                                   start_time,
                double                                   time_step,
                unsigned int                             n_steps);

    /// The branches of the continuous star: none.
    Branches
    no_branches() const;

    /**
     * Steps the star from the states @p start (all outlets' stacked) and
     * cap flows @p first_flows (cm^3/s) at the start time, the total
     * outflow at the end of step i being @p total[i]; returns the end
     * states. @p flows, if given, gets the cap flows at every step's end.
     */
    std::vector<double>
    run(const std::vector<double>        &start,
        const std::vector<double>        &first_flows,
        const std::vector<double>        &total,
        const Branches                   &branches,
        std::vector<std::vector<double>> *flows = nullptr) const;

    /// The cycle map of the states: the homogeneous part of run().
    dealii::FullMatrix<double>
    cycle_map(const Branches &branches) const;

    /// The result of fit().
    struct Fit
    {
      Branches branches;
      /// RMS cap-flow misfit relative to the RMS cap flow, without
      /// branches and with the fitted ones.
      double misfit_before = 0., misfit_after = 0.;
    };

    /**
     * The branches (R, L >= 0) whose star, run from @p start under the
     * total outflow of the recorded cycle @p flows (n_steps + 1 rows from
     * the start time on, one flow per outlet), reproduces its cap flows
     * best in least squares (Levenberg-Marquardt, finite-difference
     * Jacobian).
     */
    Fit
    fit(const std::vector<double>              &start,
        const std::vector<std::vector<double>> &flows) const;

  private:
    /// One outlet's step, affine in its state and flows: x_{i+1} = E x_i +
    /// f0[i] + Q_i f1 + Q_{i+1} s; P_{i+1} = c.x_{i+1} + d Q_{i+1} + g[i].
    struct Outlet
    {
      dealii::FullMatrix<double>          E;
      dealii::Vector<double>              f1, s, c;
      std::vector<dealii::Vector<double>> f0;
      std::vector<double>                 g;
      double                              d     = 0.;
      unsigned int                        first = 0;
    };

    double              time_step;
    unsigned int        n_steps, n_states = 0;
    std::vector<Outlet> outlets;
  };
} // namespace kessel::initial

#endif
