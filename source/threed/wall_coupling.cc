// The membrane wall of the coupled momentum method in the 3D solver: its
// dofs and flux weights, its terms in the Newton system, its displacement
// as a state of the generalised-alpha step.
#include <deal.II/base/bounding_box.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_precondition.h>

#include <kessel/threed/membrane_wall.h>
#include <kessel/threed/navier_stokes.h>
#include <kessel/threed/wall_properties.h>

#include "navier_stokes_data.h"

#include <set>

namespace kessel::threed
{



  void
  NavierStokes::hold_wall_rims()
  {
    const dealii::FEValuesExtractors::Vector velocities(0);
    const auto mask = d->fe->component_mask(velocities);
    const std::set<dealii::types::boundary_id> walls(d->wall_ids.begin(),
                                                     d->wall_ids.end());
    AssertThrow(!walls.empty(),
                dealii::ExcMessage("Wall model = cmm, but the mesh has no "
                                   "wall faces."));
    std::set<dealii::types::boundary_id> caps;
    for (const auto &cap : d->caps)
      caps.insert(cap.id);
    d->wall_dofs = dealii::DoFTools::extract_boundary_dofs(d->dof, mask, walls);
    // The membrane's edges on the caps are clamped (its ring nodes, as
    // usual for the coupled momentum method): a free edge would be pulled
    // along the axis by the cap's traction, and the cut through the vessel
    // is not a physical end.
    const auto rims =
      d->wall_dofs &
      dealii::DoFTools::extract_boundary_dofs(d->dof, mask, caps);
    for (const auto i : rims)
      if (!d->zero_constraints.is_constrained(i))
        d->zero_constraints.add_line(i);
  }



  void
  NavierStokes::setup_wall()
  {
    const auto &p = d->parameters.wall;
    for (BlockVector *v : {&d->wall_mask, &d->wall_weights, &d->displacement})
      v->reinit(d->owned, d->comm);
    d->displacement_level.reinit(d->owned, d->relevant, d->comm);
    d->wall_unit = BlockVector();
    if (!p.cmm)
      return;
    const std::set<dealii::types::boundary_id> walls(d->wall_ids.begin(),
                                                     d->wall_ids.end());
    for (const auto i : d->owned[0])
      if (d->wall_dofs.is_element(i))
        d->wall_mask(i) = 1.;
    d->wall_mask.compress(dealii::VectorOperation::insert);

    // int_wall N n: Q_wall = weights . u; E and h at the quadrature points.
    const WallPropertyField field(d->parameters.wall, d->mesh.serial);
    d->wall_properties.clear();
    double                  E[2] = {1e300, 0.}, h[2] = {1e300, 0.};
    dealii::FEFaceValues<3> face_values(*d->mapping,
                                        *d->fe,
                                        *d->face_quadrature,
                                        dealii::update_values |
                                          dealii::update_quadrature_points |
                                          dealii::update_normal_vectors |
                                          dealii::update_JxW_values);
    const unsigned int      n = d->fe->n_dofs_per_cell();
    std::vector<dealii::types::global_dof_index> dofs(n);
    dealii::Vector<double>                       local(n);
    for (const auto &cell : d->dof.active_cell_iterators())
      if (cell->is_locally_owned() && cell->at_boundary())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary() &&
              walls.count(cell->face(f)->boundary_id()))
            {
              face_values.reinit(cell, f);
              auto &at_q = d->wall_properties[{cell->active_cell_index(), f}];
              for (const auto &x : face_values.get_quadrature_points())
                {
                  at_q.push_back(field.at(x, cell->face(f)->boundary_id()));
                  E[0] = std::min(E[0], at_q.back().first);
                  E[1] = std::max(E[1], at_q.back().first);
                  h[0] = std::min(h[0], at_q.back().second);
                  h[1] = std::max(h[1], at_q.back().second);
                }
              local = 0.;
              for (unsigned int q = 0; q < face_values.n_quadrature_points; ++q)
                for (unsigned int i = 0; i < n; ++i)
                  {
                    const unsigned int c =
                      d->fe->system_to_component_index(i).first;
                    if (c < 3)
                      local(i) += face_values.shape_value(i, q) *
                                  face_values.normal_vector(q)[c] *
                                  face_values.JxW(q);
                  }
              cell->get_dof_indices(dofs);
              d->wall_weights.add(dofs, local);
            }
    d->wall_weights.compress(dealii::VectorOperation::add);

    // What the wall got, and how far its file's surface was.
    E[0] = dealii::Utilities::MPI::min(E[0], d->comm);
    h[0] = dealii::Utilities::MPI::min(h[0], d->comm);
    E[1] = dealii::Utilities::MPI::max(E[1], d->comm);
    h[1] = dealii::Utilities::MPI::max(h[1], d->comm);
    const double distance =
      dealii::Utilities::MPI::max(field.largest_distance(), d->comm);
    d->out << "Wall: E " << E[0] << " to " << E[1] << " dyn/cm^2, h " << h[0]
           << " to " << h[1] << " cm";
    if (p.properties == WallParameters::Properties::file)
      d->out << " (from " << p.properties_file << "; the wall lies within "
             << distance << " cm of its surface)";
    d->out << '\n';
    // A file of another model or in another length unit.
    dealii::BoundingBox<3> box(d->mesh.serial.points);
    const double           size = box.get_boundary_points().first.distance(
      box.get_boundary_points().second);
    AssertThrow(distance <= 0.05 * size,
                dealii::ExcMessage(
                  "The wall properties file '" + p.properties_file +
                  "' lies up to " + std::to_string(distance) +
                  " cm from the wall (more than 5 % of the mesh's size "
                  "of " +
                  std::to_string(size) +
                  " cm): another model, or another length unit?"));
  }



  void
  NavierStokes::compute_wall_level(const double dt)
  {
    if (!d->parameters.wall.cmm)
      return;
    const auto  l = d->parameters.levels();
    BlockVector level(d->old_solution);
    level.sadd(1. - l.gamma, l.gamma, d->solution);
    level.sadd(l.alpha_f * dt, 1., d->displacement);
    d->displacement_level = level;
  }



  double
  NavierStokes::commit_wall(const double dt)
  {
    if (!d->parameters.wall.cmm)
      return 0.;
    const auto  l = d->parameters.levels();
    BlockVector level(d->old_solution);
    level.sadd(1. - l.gamma, l.gamma, d->solution);
    level.sadd(dt, 1., d->displacement);
    level.scale(d->wall_mask);
    d->displacement = level;
    return d->wall_weights.block(0) * d->solution.block(0);
  }



  void
  NavierStokes::assemble_wall(const bool with_matrix)
  {
    const auto  &p  = d->parameters;
    const auto   l  = p.levels();
    const double dt = p.time_step;
    const double cm = l.alpha_m / (l.gamma * dt);
    const double cd = l.alpha_f * l.gamma * dt; // d(d_{n+af})/du_{n+1}
    const std::set<dealii::types::boundary_id> walls(d->wall_ids.begin(),
                                                     d->wall_ids.end());
    const unsigned int                         n   = d->fe->n_dofs_per_cell();
    const DofTable                             dof = dof_table(*d->fe);
    dealii::FEFaceValues<3>                    face_values(*d->mapping,
                                        *d->fe,
                                        *d->face_quadrature,
                                        dealii::update_values |
                                          dealii::update_gradients |
                                          dealii::update_normal_vectors |
                                          dealii::update_JxW_values);
    dealii::FullMatrix<double>                 cell_matrix(n, n);
    dealii::Vector<double> cell_rhs(n), displacement(n), rate(n);
    std::vector<dealii::types::global_dof_index> dofs(n);
    for (const auto &cell : d->dof.active_cell_iterators())
      if (cell->is_locally_owned() && cell->at_boundary())
        {
          bool any = false;
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary() &&
                walls.count(cell->face(f)->boundary_id()))
              {
                if (!any)
                  {
                    cell_matrix = 0.;
                    cell_rhs    = 0.;
                    cell->get_dof_values(d->displacement_level, displacement);
                    cell->get_dof_values(d->rate, rate);
                    any = true;
                  }
                face_values.reinit(cell, f);
                add_membrane_terms(
                  face_values,
                  dof,
                  displacement,
                  rate,
                  p.wall,
                  d->wall_properties_of(cell->active_cell_index(), f),
                  cm,
                  cd,
                  with_matrix ? &cell_matrix : nullptr,
                  cell_rhs);
              }
          if (!any)
            continue;
          cell->get_dof_indices(dofs);
          if (with_matrix)
            d->zero_constraints.distribute_local_to_global(
              cell_matrix, cell_rhs, dofs, d->jacobian, d->rhs);
          else
            d->zero_constraints.distribute_local_to_global(cell_rhs,
                                                           dofs,
                                                           d->rhs);
        }
  }



  double
  NavierStokes::charge_wall()
  {
    return solve_wall_charge(false);
  }



  double
  NavierStokes::wall_compliance()
  {
    const BlockVector kept(d->displacement);
    const double      volume = solve_wall_charge(true);
    d->wall_unit             = d->displacement;
    d->displacement          = kept;
    return volume;
  }



  void
  NavierStokes::shift_wall(const double dp)
  {
    if (!d->parameters.wall.cmm)
      return;
    if (d->wall_unit.size() == 0)
      wall_compliance();
    d->displacement.add(dp, d->wall_unit);
  }



  double
  NavierStokes::solve_wall_charge(const bool unit_pressure)
  {
    if (!d->parameters.wall.cmm)
      return 0.;
    const std::set<dealii::types::boundary_id> walls(d->wall_ids.begin(),
                                                     d->wall_ids.end());
    const unsigned int                         n   = d->fe->n_dofs_per_cell();
    const DofTable                             dof = dof_table(*d->fe);
    // K alone: the prestress enters the load below.
    WallParameters stiffness_only = d->parameters.wall;
    stiffness_only.prestress      = 0.;
    // The velocity block's pattern holds every wall coupling.
    dealii::TrilinosWrappers::SparseMatrix stiffness;
    stiffness.reinit(d->jacobian.block(0, 0));
    stiffness = 0.;
    Vector load(d->owned[0], d->comm), x(d->owned[0], d->comm);
    d->current = d->old_solution;
    dealii::FEFaceValues<3>    face_values(*d->mapping,
                                        *d->fe,
                                        *d->face_quadrature,
                                        dealii::update_values |
                                          dealii::update_gradients |
                                          dealii::update_normal_vectors |
                                          dealii::update_JxW_values);
    dealii::FullMatrix<double> cell_matrix(n, n), velocity_matrix;
    dealii::Vector<double>     cell_rhs(n), zero(n), state(n), velocity_rhs;
    std::vector<dealii::types::global_dof_index> dofs(n), velocity_dofs;
    for (const auto &cell : d->dof.active_cell_iterators())
      if (cell->is_locally_owned() && cell->at_boundary())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary() &&
              walls.count(cell->face(f)->boundary_id()))
            {
              face_values.reinit(cell, f);
              cell->get_dof_values(d->current, state);
              cell_matrix = 0.;
              cell_rhs    = 0.;
              // K (no inertia: cm = 0; d(d)/d(d) = 1), then the load.
              add_membrane_terms(
                face_values,
                dof,
                zero,
                zero,
                stiffness_only,
                d->wall_properties_of(cell->active_cell_index(), f),
                0.,
                1.,
                &cell_matrix,
                cell_rhs);
              for (unsigned int q = 0; q < face_values.n_quadrature_points; ++q)
                {
                  // The membrane holds p - p0 (its prestress p0).
                  double p = unit_pressure ? 1. : -d->parameters.wall.prestress;
                  if (!unit_pressure)
                    for (const auto &node : dof)
                      p += face_values.shape_value(node[3], q) * state(node[3]);
                  for (const auto &node : dof)
                    for (unsigned int c = 0; c < 3; ++c)
                      cell_rhs(node[c]) +=
                        p * face_values.shape_value(node[c], q) *
                        face_values.normal_vector(q)[c] * face_values.JxW(q);
                }
              // The wall's velocity rows and columns (global velocity
              // indices are the block's); the cell's others stay empty
              // (identity below).
              cell->get_dof_indices(dofs);
              velocity_dofs.clear();
              std::vector<unsigned int> local;
              for (unsigned int i = 0; i < n; ++i)
                if (d->fe->system_to_component_index(i).first < 3 &&
                    d->wall_dofs.is_element(dofs[i]))
                  {
                    velocity_dofs.push_back(dofs[i]);
                    local.push_back(i);
                  }
              velocity_matrix.reinit(local.size(), local.size());
              velocity_rhs.reinit(local.size());
              for (unsigned int i = 0; i < local.size(); ++i)
                {
                  velocity_rhs(i) = cell_rhs(local[i]);
                  for (unsigned int j = 0; j < local.size(); ++j)
                    velocity_matrix(i, j) = cell_matrix(local[i], local[j]);
                }
              d->zero_constraints.distribute_local_to_global(
                velocity_matrix, velocity_rhs, velocity_dofs, stiffness, load);
            }
    stiffness.compress(dealii::VectorOperation::add);
    load.compress(dealii::VectorOperation::add);
    // Dofs off the wall: identity rows.
    for (const auto i : d->owned[0])
      if (stiffness.diag_element(i) == 0.)
        stiffness.set(i, i, 1.);
    stiffness.compress(dealii::VectorOperation::insert);

    dealii::TrilinosWrappers::PreconditionAMG                 amg;
    dealii::TrilinosWrappers::PreconditionAMG::AdditionalData data;
    data.elliptic = true;
    amg.initialize(stiffness, data);
    dealii::SolverControl    control(2000, 1e-10 * load.l2_norm());
    dealii::SolverCG<Vector> cg(control);
    cg.solve(stiffness, x, load, amg);
    d->displacement.block(0) = x;
    d->displacement.scale(d->wall_mask);
    return wall_volume_change();
  }



  double
  NavierStokes::wall_flow() const
  {
    return d->wall_weights.block(0) * d->old_solution.block(0);
  }



  double
  NavierStokes::wall_volume_change() const
  {
    return d->wall_weights.block(0) * d->displacement.block(0);
  }



  std::vector<dealii::Tensor<1, 3>>
  NavierStokes::wall_displacement(
    const std::vector<dealii::Point<3>> &points) const
  {
    const auto values = d->evaluate(d->displacement, points);
    std::vector<dealii::Tensor<1, 3>> result(values.size());
    for (std::size_t i = 0; i < values.size(); ++i)
      for (unsigned int c = 0; c < 3; ++c)
        result[i][c] = values[i][c];
    return result;
  }
} // namespace kessel::threed
