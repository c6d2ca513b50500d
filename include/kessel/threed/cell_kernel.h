#ifndef KESSEL_THREED_CELL_KERNEL_H
#define KESSEL_THREED_CELL_KERNEL_H

#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <array>
#include <vector>

namespace kessel::threed
{
  /// What one evaluation of the cell equations needs besides the states
  /// (CGS): density, viscosity, time step, the generalised-alpha factors
  /// cm = d(u_t at n+alpha_m)/du_{n+1} and cf = d(u at n+alpha_f)/du_{n+1},
  /// the stabilisation constants and the viscous form.
  struct KernelCoefficients
  {
    double rho = 1.06, mu = 0.04, dt = 1e-3, cm = 0., cf = 0.;
    double c_inverse = 36., c_time = 4.;
    bool   symmetric_viscous = true, simplex = true;
    /// false: the Stokes equations (no u.grad u, no SUPG), for the
    /// projection of an initial velocity (NavierStokes::project_velocity).
    bool convection = true;
  };

  /// dof[a][c]: the cell dof of component c (velocity 0-2, pressure 3) at
  /// node a (an FESystem of four equal scalar elements).
  using DofTable = std::vector<std::array<unsigned int, 4>>;

  /// The DofTable of @p fe (an FESystem of four equal scalar elements).
  DofTable
  dof_table(const dealii::FiniteElement<3> &fe);

  /**
   * The stabilised (SUPG/PSPG/LSIC) equations of NavierStokes on one cell,
   * separate from the assembly loop so that they can be tested and tuned
   * alone: subtracts the residual R from @p cell_rhs and, given
   * @p cell_matrix, adds the tangent dR/du_{n+1} (exact but for the frozen
   * tau_M, tau_C). The momentum equation is evaluated at the cell's dofs
   * @p evaluation (u at n+alpha_f), the continuity and pressure terms at
   * @p current (n+1), the time derivative at @p rate (n+alpha_m).
   */
  void
  assemble_cell(const dealii::FEValues<3>    &fe_values,
                const DofTable               &dof,
                const dealii::Vector<double> &evaluation,
                const dealii::Vector<double> &current,
                const dealii::Vector<double> &rate,
                const KernelCoefficients     &coefficients,
                dealii::FullMatrix<double>   *cell_matrix,
                dealii::Vector<double>       &cell_rhs);
} // namespace kessel::threed

#endif
