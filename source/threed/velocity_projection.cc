// The divergence-free projection of a mapped initial velocity: one Stokes
// step of the run's own discretisation, so that the field satisfies the
// run's discrete continuity equation and boundary conditions before its
// first step (otherwise that step projects it, with a pressure spike and a
// spurious u_t that takes several steps to decay).
#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <deal.II/fe/fe_values.h>

#include <kessel/threed/navier_stokes.h>

#include "navier_stokes_data.h"

#include <cmath>
#include <sstream>

namespace kessel::threed
{
  namespace
  {
    /// VelocityNorms of @p solution.
    VelocityNorms
    compute_norms(const dealii::Mapping<3>            &mapping,
                  const dealii::DoFHandler<3>         &dof,
                  const dealii::Quadrature<3>         &quadrature,
                  const std::vector<dealii::IndexSet> &owned,
                  const std::vector<dealii::IndexSet> &relevant,
                  const BlockVector                   &solution,
                  const MPI_Comm                       comm)
    {
      BlockVector ghosted(owned, relevant, comm);
      ghosted                                         = solution;
      const auto                                  &fe = dof.get_fe();
      dealii::FEValues<3>                          fe_values(mapping,
                                    fe,
                                    quadrature,
                                    dealii::update_values |
                                      dealii::update_gradients |
                                      dealii::update_JxW_values);
      const dealii::FEValuesExtractors::Vector     velocity(0);
      std::vector<dealii::Tensor<2, 3>>            gradients(quadrature.size());
      const unsigned int                           n = fe.n_dofs_per_cell();
      std::vector<dealii::types::global_dof_index> dofs(n);
      dealii::Vector<double>                       cell_weak(n), cell_mass(n);
      BlockVector weak(owned, relevant, comm, true), mass(weak);
      double      sums[3] = {0., 0., 0.};
      for (const auto &cell : dof.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            cell->get_dof_indices(dofs);
            fe_values[velocity].get_function_gradients(ghosted, gradients);
            cell_weak = 0.;
            cell_mass = 0.;
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              {
                const double div = dealii::trace(gradients[q]);
                const double JxW = fe_values.JxW(q);
                sums[0] += div * div * JxW;
                sums[1] += gradients[q].norm_square() * JxW;
                for (unsigned int i = 0; i < n; ++i)
                  if (fe.system_to_component_index(i).first == 3)
                    {
                      const double v = fe_values.shape_value(i, q) * JxW;
                      cell_weak(i) += v * div;
                      cell_mass(i) += v;
                    }
              }
            for (unsigned int i = 0; i < n; ++i)
              if (fe.system_to_component_index(i).first == 3)
                {
                  weak(dofs[i]) += cell_weak(i);
                  mass(dofs[i]) += cell_mass(i);
                }
          }
      weak.compress(dealii::VectorOperation::add);
      mass.compress(dealii::VectorOperation::add);
      for (const auto i : owned[1])
        {
          const double b = weak.block(1)(i), m = mass.block(1)(i);
          if (m > 0.)
            sums[2] += b * b / m;
        }
      dealii::Utilities::MPI::sum(dealii::ArrayView<const double>(sums, 3),
                                  comm,
                                  dealii::ArrayView<double>(sums, 3));
      VelocityNorms norms;
      norms.divergence      = std::sqrt(sums[0]);
      norms.gradient        = std::sqrt(sums[1]);
      norms.weak_divergence = std::sqrt(sums[2]);
      return norms;
    }
  } // namespace



  VelocityNorms
  NavierStokes::velocity_norms() const
  {
    return compute_norms(*d->mapping,
                         d->dof,
                         *d->quadrature,
                         d->owned,
                         d->relevant,
                         d->old_solution,
                         d->comm);
  }



  ProjectionReport
  NavierStokes::project_velocity()
  {
    dealii::Timer    wall;
    ProjectionReport report;
    report.before       = velocity_norms();
    report.flows_before = cap_flows();

    // What the step must not change: the clock, the outlets' states, the
    // pressure and the kept preconditioner's record.
    const double             time = d->time, largest_inflow = d->largest_inflow;
    const unsigned int       step = d->step;
    const BlockVector        start(d->old_solution);
    const BlockVector        displacement(d->displacement);
    std::vector<std::string> states;
    for (const auto &cap : d->caps)
      if (cap.outlet)
        {
          std::ostringstream out;
          cap.outlet->save(out);
          states.push_back(out.str());
        }
    if (d->network)
      {
        std::ostringstream out;
        d->network->save(out);
        states.push_back(out.str());
      }

    // The step ends at the current time: its inflow is the current one.
    const double dt = d->parameters.time_step;
    d->time         = time - dt;
    d->old_rate     = 0.;
    d->stokes       = true;
    StepReport r;
    try
      {
        r = attempt_step(dt);
      }
    catch (...)
      {
        d->stokes = false;
        throw;
      }
    d->stokes                = false;
    report.converged         = r.converged;
    report.failure           = r.failure;
    report.newton_iterations = r.newton_iterations;
    report.linear_iterations = r.linear_iterations;

    d->old_solution = r.converged ? d->solution : start;
    // The mapped pressure (the projection's own is its multiplier).
    d->old_solution.block(1) = start.block(1);
    d->solution              = d->old_solution;
    d->old_rate              = 0.;
    d->displacement          = displacement;
    d->time                  = time;
    d->step                  = step;
    d->largest_inflow        = largest_inflow;
    unsigned int k           = 0;
    for (auto &cap : d->caps)
      if (cap.outlet)
        {
          std::istringstream in(states[k++]);
          cap.outlet->load(in);
        }
    if (d->network)
      {
        std::istringstream in(states[k++]);
        d->network->load(in);
      }
    // The Stokes tangent is not the run's: the first step builds its own.
    d->preconditioner_age = d->committed_age = {};
    d->origin = d->committed_origin = nullptr;

    report.after       = velocity_norms();
    report.flows_after = cap_flows();
    report.wall_time   = wall.wall_time();
    return report;
  }
} // namespace kessel::threed
