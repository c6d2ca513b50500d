#ifndef KESSEL_LUMPED_LINEAR_OUTLET_H
#define KESSEL_LUMPED_LINEAR_OUTLET_H

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <kessel/base/time_series.h>

#include <complex>
#include <functional>
#include <string>
#include <vector>

namespace kessel::lumped
{
  /**
   * A linear outlet network driven by its outlet flow Q(t) (cm^3/s, out of
   * the 3D/1D model) and its own periodic sources s(t) (distal and
   * intramyocardial pressures, dyn/cm^2), reduced to its states x
   * (capacitor pressures):
   *   dx/dt = M x + b Q(t) + S s(t),   P = c.x + d Q + e.s(t),
   * P the outlet pressure (dyn/cm^2). Every linear 0D outlet (RCR,
   * resistance, coronary) is one; its time constants are -1/Re(lambda) for
   * the eigenvalues lambda of M, and its periodic state under a periodic
   * Q is the fixed point of the cycle map, which for inputs linear between
   * samples is exact (the matrix exponentials of the steps).
   */
  struct LinearOutlet
  {
    dealii::FullMatrix<double> M, S;
    dealii::Vector<double>     b, c, e;
    double                     d = 0.;
    /// The states' names (in outputs).
    std::vector<std::string> state_names;
    /// The sources s(t) at a time (as many as S has columns).
    std::function<std::vector<double>(double)> sources;
    /// The times in (t0, t1) at which a source table has a sample (a kink
    /// of s(t)): the exact steps are split there.
    std::function<std::vector<double>(double, double)> kinks;

    unsigned int
    n_states() const
    {
      return b.size();
    }

    /// One step of length h with inputs linear over it:
    /// x_1 = E x_0 + F0 u_0 + F1 u_1 (u = b Q + S s).
    struct Step
    {
      dealii::FullMatrix<double> E, F0, F1;
    };
    Step
    step(const double h) const;

    /// The affine map x(t1) = E x(t0) + f of the interval [t0, t1] with Q
    /// linear from @p q0 to @p q1 and the sources linear between their
    /// kinks (exact; split at the kinks).
    struct Interval
    {
      dealii::FullMatrix<double> E;
      dealii::Vector<double>     f;
      /// df/dq1 (f is affine in q1): what an implicit coupling needs.
      dealii::Vector<double> df_dq1;
    };
    Interval
    interval(const double t0,
             const double t1,
             const double q0,
             const double q1) const;

    /// u = b Q + S s(t), and the sources s(t).
    dealii::Vector<double>
    input(const double flow, const std::vector<double> &s) const;
    std::vector<double>
    sources_at(const double time) const;
    std::vector<double>
    kinks_in(const double t0, const double t1) const;

    /// P = c.x + d Q + e.s.
    double
    output(const dealii::Vector<double> &x,
           const double                  flow,
           const std::vector<double>    &s) const;

    /// The states of a constant flow @p flow and sources @p s: the
    /// solution of M x + b Q + S s = 0 (a start at rest: Q = 0).
    dealii::Vector<double>
    steady_state(const double flow, const std::vector<double> &s) const;

    /// Time constants (s), slowest first; empty without states.
    std::vector<double>
    time_constants() const;

    /**
     * The periodic outlet pressure at @p times (one closed cycle: the last
     * sample is the first one's phase a period later) of the flow samples
     * @p flow, with Q linear between samples and s linear between its
     * kinks: x_0 solves
     * (I - Phi) x_0 = g for the cycle map x_N = Phi x_0 + g, stepped with
     * x_{k+1} = e^{M h} x_k + h phi_1(M h) u_k + h phi_2(M h)(u_{k+1} - u_k)
     * (u = b Q + S s). For an RCR this is RCRParameters::
     * periodic_capacitor_pressure() plus Rp Q, to round-off.
     */
    std::vector<double>
    periodic_pressure(const std::vector<double> &times,
                      const std::vector<double> &flow) const;

    /// The periodic states x_0 at phase 0 (times[0]) of periodic_pressure():
    /// what a start on the periodic state of a known flow sets.
    dealii::Vector<double>
    periodic_state(const std::vector<double> &times,
                   const std::vector<double> &flow) const;

    /**
     * The input impedance P/Q (dyn s/cm^5) of a flow oscillating at the
     * angular frequency @p omega (1/s), sources off: c.(i omega - M)^-1 b +
     * d. The flow split of a network of such outlets at each harmonic.
     */
    std::complex<double>
    impedance(const double omega) const;

  private:
    /// The cycle's steps x_{k+1} = E_k x_k + f_k, its sources and x_0.
    struct PeriodicCycle
    {
      std::vector<dealii::FullMatrix<double>> E;
      std::vector<dealii::Vector<double>>     f;
      std::vector<std::vector<double>>        sources;
      dealii::Vector<double>                  start;
    };

    PeriodicCycle
    periodic_cycle(const std::vector<double> &times,
                   const std::vector<double> &flow) const;
  };

  /**
   * e^A, e^A's phi_1 and phi_2 blocks: returns the 3n x 3n exponential of
   * [[A, I, 0], [0, 0, I], [0, 0, 0]] (Van Loan 1978), whose first block row
   * is [e^A, phi_1(A), phi_2(A)]; scaling and squaring with a Taylor
   * series to round-off (the matrices here are a few states).
   */
  dealii::FullMatrix<double>
  exponential_with_phi(const dealii::FullMatrix<double> &A);

  /// The sample times of a periodic @p table in (t0, t1) (none for a
  /// constant), where its linear interpolation has kinks.
  std::vector<double>
  table_kinks(const base::TimeSeries &table, const double t0, const double t1);
} // namespace kessel::lumped

#endif
