#ifndef KESSEL_ONED_SYSTEM_H
#define KESSEL_ONED_SYSTEM_H

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/grid/tria.h>

#include <kessel/base/time_series.h>
#include <kessel/coupling/outlet_model.h>
#include <kessel/lumped/dae_system.h>
#include <kessel/oned/model.h>
#include <kessel/periodicity/outlet_model.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace kessel::oned
{
  /**
   * The 1D blood-flow equations on a network of segments, as one DAE for the
   * generalised-alpha integrator:
   * @f[ \partial_t S + \partial_z Q = 0,\qquad
   *     \partial_t Q + \partial_z(\alpha Q^2/S) + \frac{S}{\rho}\partial_z P
   *     = -N \frac{Q}{S} + \nu \partial_z^2 Q, @f]
   * P = P(S; S0(z)) from the wall law (with its explicit z-dependence
   * through a tapering S0). Continuous P1 elements on a deal.II
   * Triangulation<1,3> per segment (placed at the segment's node
   * coordinates), Galerkin plus SUPG with the scalar
   * tau = h / (2 max|lambda|) from the characteristic speeds, the Jacobian by
   * forward automatic differentiation (Sacado) of the element residual.
   *
   * At each segment end one characteristic enters, so one condition per end
   * replaces the momentum equation of the end node: Q = Q_in(t) or
   * P(S) = P_in(t) at the inlet; P(S) = P_outlet(Q) at an outlet (through a
   * coupling::OutletModel: resistance, RCR, pressure); at a junction, mass
   * conservation and equal static pressure. These rows hold at t_{n+1}.
   */
  class System : public lumped::DAESystem
  {
  public:
    explicit System(const Model &model);

    unsigned int
    n_unknowns() const override;
    void
    begin_step(const lumped::StepInfo &step) override;
    void
    assemble(const double                  time,
             const dealii::Vector<double> &y,
             const dealii::Vector<double> &ydot,
             dealii::Vector<double>       &residual,
             dealii::SparseMatrix<double> *jacobian,
             const double                  coefficient_y,
             const double                  coefficient_ydot) const override;
    void
    end_step(const lumped::State &new_state, const double time) override;

    /// The start state: S = S0(z), Q = the segment's initial flow.
    lumped::State
    initial_state() const;

    /// Unknown index of area (component 0) or flow (1) at node k of
    /// segment s.
    unsigned int
    index(const unsigned int s,
          const unsigned int k,
          const unsigned int c) const;

    unsigned int
    n_nodes(const unsigned int segment) const;

    /// Reference area S0 and pressure at node k of segment s.
    double
    reference_area(const unsigned int s, const unsigned int k) const;
    double
    pressure(const dealii::Vector<double> &y,
             const unsigned int            s,
             const unsigned int            k) const;

    struct Outlet
    {
      std::string                            name;
      unsigned int                           segment;
      std::unique_ptr<coupling::OutletModel> model;
      /// The outlet's 0D model for the run-until-periodic monitor (RCR and
      /// coronary; none for resistance and pressure).
      std::optional<periodicity::OutletModel> periodic;
    };
    const std::vector<Outlet> &
    outlets() const;

    const Model &
    model() const;

    /// The mesh of segment @p s (placed at its node coordinates).
    const dealii::Triangulation<1, 3> &
    triangulation(const unsigned int s) const;

    /// The segment with the inlet condition.
    unsigned int
    inlet_segment() const;

  private:
    struct SegmentMesh
    {
      dealii::Triangulation<1, 3> triangulation;
      unsigned int                offset   = 0;
      const Material             *material = nullptr;
      /// Element length and shape data at the quadrature points (all
      /// elements of a segment are alike).
      double              h = 0.;
      std::vector<double> phi0, phi1, weight;
    };

    const Model                              &network;
    std::vector<std::unique_ptr<SegmentMesh>> meshes;
    dealii::FE_Q<1, 3>                        fe;
    dealii::QGauss<1>                         quadrature;
    unsigned int                              n_dofs = 0;
    unsigned int                              inlet  = 0;
    base::TimeSeries                          inlet_table;
    bool                                      pressure_inlet = false;
    std::vector<Outlet>                       outlet_list;
    /// Rows replaced by a condition (momentum rows of end nodes).
    std::vector<bool> replaced;
    lumped::StepInfo  step;

    /// The viscous loss coefficient N of segment @p s (material, or the
    /// STENOSIS model at the current state).
    double
    viscous_loss(const unsigned int s, const dealii::Vector<double> &y) const;

    /// y at t_{n+1} from y at t_{n+alpha_f}.
    double
    end_value(const dealii::Vector<double> &y_af, const unsigned int i) const;
  };
} // namespace kessel::oned

#endif
