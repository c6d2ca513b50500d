#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/lac/block_sparsity_pattern.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/numerics/vector_tools.h>

#include <kessel/threed/backflow.h>
#include <kessel/threed/cell_kernel.h>
#include <kessel/threed/navier_stokes.h>
#include <kessel/threed/point_values.h>
#include <kessel/threed/stabilization.h>

#include "navier_stokes_data.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace kessel::threed
{
  NavierStokes::NavierStokes(FlowMesh             &mesh,
                             const FlowParameters &parameters,
                             std::ostream         &log)
    : d(std::make_unique<Data>(mesh, parameters, log))
  {}



  NavierStokes::~NavierStokes() = default;



  void
  NavierStokes::set_initial_condition(const dealii::Function<3> &initial)
  {
    AssertThrow(initial.n_components == 4,
                dealii::ExcMessage("A 3D initial condition has 4 components "
                                   "(velocity, pressure)."));
    dealii::VectorTools::interpolate(*d->mapping, d->dof, initial, d->solution);
    set_boundary_values(d->time);
    d->old_solution = d->solution;
    d->old_rate     = 0.;
  }



  void
  NavierStokes::reset_time(const double time)
  {
    d->time           = time;
    d->step           = 0;
    d->largest_inflow = 0.;
    d->old_rate       = 0.;
  }



  void
  NavierStokes::set_time_step(const double time_step)
  {
    d->parameters.time_step = time_step;
  }



  void
  NavierStokes::set_rho_infinity(const double rho_infinity)
  {
    d->parameters.rho_infinity = rho_infinity;
  }



  double
  NavierStokes::rho_infinity() const
  {
    return d->parameters.rho_infinity;
  }



  void
  NavierStokes::setup()
  {
    dealii::TimerOutput::Scope scope(d->timer, "setup");
    d->owned_dof_vertex.clear();
    d->couplings.reset();
    d->preconditioner_age = d->committed_age = {};
    d->origin = d->committed_origin = nullptr;
    const bool simplex              = d->mesh.simplex;
    if (simplex)
      {
        d->fe =
          std::make_unique<dealii::FESystem<3>>(dealii::FE_SimplexP<3>(1), 4);
        d->mapping =
          std::make_unique<dealii::MappingFE<3>>(dealii::FE_SimplexP<3>(1));
        d->quadrature      = std::make_unique<dealii::QGaussSimplex<3>>(2);
        d->face_quadrature = std::make_unique<dealii::QGaussSimplex<2>>(2);
      }
    else
      {
        d->fe = std::make_unique<dealii::FESystem<3>>(dealii::FE_Q<3>(1), 4);
        d->mapping         = std::make_unique<dealii::MappingQ<3>>(1);
        d->quadrature      = std::make_unique<dealii::QGauss<3>>(2);
        d->face_quadrature = std::make_unique<dealii::QGauss<2>>(2);
      }

    // Faces: walls are no-slip, the inlet has its profile, every other cap
    // needs an outlet model.
    for (const auto &[id, info] : d->mesh.serial.faces)
      if (info.type == network::FaceType::wall)
        d->wall_ids.push_back(id);
      else
        {
          const auto in_network =
            std::find(d->network_faces.begin(), d->network_faces.end(), id);
          const bool coupled = in_network != d->network_faces.end();
          AssertThrow(id == d->inlet_id || d->outlets.count(id) || coupled,
                      dealii::ExcMessage("The cap '" + info.name +
                                         "' has no boundary condition."));
          AssertThrow(!coupled || (id != d->inlet_id && !d->outlets.count(id)),
                      dealii::ExcMessage(
                        "The cap '" + info.name +
                        "' has two boundary conditions: the 0D network's "
                        "face and an inflow or outlet model."));
          internal::Cap cap;
          cap.id   = id;
          cap.name = info.name;
          if (coupled)
            cap.network_face = in_network - d->network_faces.begin();
          else if (id != d->inlet_id)
            cap.outlet = d->outlets.at(id);
          d->caps.push_back(std::move(cap));
          d->cap_names.push_back(info.name);
        }
    AssertThrow(d->inlet != nullptr || d->network != nullptr,
                dealii::ExcMessage("The 3D model has no inlet."));
    for (const unsigned int id : d->network_faces)
      AssertThrow(std::any_of(d->caps.begin(),
                              d->caps.end(),
                              [&](const auto &cap) { return cap.id == id; }),
                  dealii::ExcMessage("The 0D network's face " +
                                     std::to_string(id) +
                                     " is not a cap of the mesh."));

    d->dof.distribute_dofs(*d->fe);
    const std::vector<unsigned int> blocks = {0, 0, 0, 1};
    dealii::DoFRenumbering::component_wise(d->dof, blocks);
    const auto per_block =
      dealii::DoFTools::count_dofs_per_fe_block(d->dof, blocks);
    d->owned = d->dof.locally_owned_dofs().split_by_block(per_block);
    dealii::IndexSet relevant;
    dealii::DoFTools::extract_locally_relevant_dofs(d->dof, relevant);
    d->relevant = relevant.split_by_block(per_block);

    const dealii::FEValuesExtractors::Vector velocities(0);
    const dealii::ComponentMask              velocity_mask =
      d->fe->component_mask(velocities);
    d->zero_constraints.clear();
    d->zero_constraints.reinit(relevant);
    // No slip on rigid walls; a membrane wall moves but for its rims on
    // the caps (wall_coupling.cc).
    if (d->parameters.wall.cmm)
      hold_wall_rims();
    for (const unsigned int id : d->wall_ids)
      if (!d->parameters.wall.cmm)
        dealii::VectorTools::interpolate_boundary_values(
          *d->mapping,
          d->dof,
          id,
          dealii::Functions::ZeroFunction<3>(4),
          d->zero_constraints,
          velocity_mask);
    if (d->inlet)
      dealii::VectorTools::interpolate_boundary_values(
        *d->mapping,
        d->dof,
        d->inlet_id,
        dealii::Functions::ZeroFunction<3>(4),
        d->zero_constraints,
        velocity_mask);
    d->zero_constraints.close();

    dealii::TrilinosWrappers::BlockSparsityPattern sp(d->owned,
                                                      d->owned,
                                                      d->relevant,
                                                      d->comm);
    dealii::DoFTools::make_sparsity_pattern(
      d->dof,
      sp,
      d->zero_constraints,
      false,
      dealii::Utilities::MPI::this_mpi_process(d->comm));
    sp.compress();
    d->jacobian.reinit(sp);
    dealii::DoFTools::extract_constant_modes(d->dof,
                                             velocity_mask,
                                             d->velocity_modes);

    for (BlockVector *v :
         {&d->solution, &d->old_solution, &d->old_rate, &d->rhs, &d->increment})
      v->reinit(d->owned, d->comm);
    d->evaluation.reinit(d->owned, d->relevant, d->comm);
    d->rate.reinit(d->owned, d->relevant, d->comm);
    d->current.reinit(d->owned, d->relevant, d->comm);
    {
      // Where each owned cell's dofs sit in the ghosted vectors' local
      // data (deal.II lays them out in the order of the relevant set).
      const unsigned int                           n = d->fe->n_dofs_per_cell();
      std::vector<dealii::types::global_dof_index> cell_dofs(n);
      d->cell_dof_block.clear();
      d->cell_dof_position.clear();
      for (const auto &cell : d->dof.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            cell->get_dof_indices(cell_dofs);
            for (const auto g : cell_dofs)
              {
                const unsigned int b     = g < per_block[0] ? 0 : 1;
                const auto         local = g - (b == 0 ? 0 : per_block[0]);
                d->cell_dof_block.push_back(b);
                d->cell_dof_position.push_back(
                  d->relevant[b].index_within_set(local));
              }
          }
      // The layout checked once: a ghosted vector holding its own indices.
      BlockVector indices(d->owned, d->comm);
      for (unsigned int b = 0; b < 2; ++b)
        for (const auto i : d->owned[b])
          indices.block(b)(i) = i;
      indices.compress(dealii::VectorOperation::insert);
      d->current           = indices;
      std::size_t position = 0;
      for (const auto &cell : d->dof.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            cell->get_dof_indices(cell_dofs);
            for (unsigned int i = 0; i < n; ++i, ++position)
              {
                const unsigned int b = d->cell_dof_block[position];
                const double *data   = d->current.block(b).trilinos_vector()[0];
                AssertThrow(data[d->cell_dof_position[position]] ==
                              cell_dofs[i] - (b == 0 ? 0 : per_block[0]),
                            dealii::ExcInternalError());
              }
          }
      d->current = 0.;
    }

    // Cap weights: int N n (velocity rows), int N (pressure rows).
    dealii::FEFaceValues<3>              face_values(*d->mapping,
                                        *d->fe,
                                        *d->face_quadrature,
                                        dealii::update_values |
                                          dealii::update_normal_vectors |
                                          dealii::update_JxW_values);
    std::map<unsigned int, unsigned int> cap_index;
    for (unsigned int k = 0; k < d->caps.size(); ++k)
      {
        cap_index[d->caps[k].id] = k;
        d->caps[k].weights.reinit(d->owned, d->comm);
      }
    const unsigned int n_cell_dofs = d->fe->n_dofs_per_cell();
    std::vector<dealii::types::global_dof_index> dofs(n_cell_dofs);
    dealii::Vector<double>                       local(n_cell_dofs);
    for (const auto &cell : d->dof.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary() &&
              cap_index.count(cell->face(f)->boundary_id()))
            {
              internal::Cap &cap =
                d->caps[cap_index[cell->face(f)->boundary_id()]];
              face_values.reinit(cell, f);
              local = 0.;
              for (unsigned int q = 0; q < face_values.n_quadrature_points; ++q)
                {
                  const double JxW = face_values.JxW(q);
                  const auto  &n   = face_values.normal_vector(q);
                  cap.area += JxW;
                  cap.normal += n * JxW;
                  for (unsigned int i = 0; i < n_cell_dofs; ++i)
                    {
                      const unsigned int c =
                        d->fe->system_to_component_index(i).first;
                      local(i) += face_values.shape_value(i, q) * JxW *
                                  (c < 3 ? n[c] : 1.);
                    }
                }
              cell->get_dof_indices(dofs);
              cap.weights.add(dofs, local);
            }
    for (auto &cap : d->caps)
      {
        cap.weights.compress(dealii::VectorOperation::add);
        cap.area = dealii::Utilities::MPI::sum(cap.area, d->comm);
        for (unsigned int i = 0; i < 3; ++i)
          cap.normal[i] = dealii::Utilities::MPI::sum(cap.normal[i], d->comm);
        cap.normal /= cap.normal.norm();
        cap.coupling = cap.weights.block(0);
        for (const auto i : cap.coupling.locally_owned_elements())
          if (d->zero_constraints.is_constrained(i))
            cap.coupling(i) = 0.;
        cap.coupling.compress(dealii::VectorOperation::insert);
        if (cap.id == d->inlet_id && d->inlet)
          d->inlet->set_outward_normal(cap.normal);
      }

    setup_wall();
    d->out << "3D mesh: " << d->mesh.triangulation->n_global_active_cells()
           << (simplex ? " tetrahedra, " : " hexahedra, ")
           << d->mesh.triangulation->n_vertices() << " vertices on rank 0, "
           << d->dof.n_dofs() << " unknowns (" << per_block[0] << " velocity, "
           << per_block[1] << " pressure) on "
           << dealii::Utilities::MPI::n_mpi_processes(d->comm) << " rank(s)\n";
    set_boundary_values(0.);
    d->old_solution = d->solution;
  }



  void
  NavierStokes::set_boundary_values(const double t)
  {
    const dealii::FEValuesExtractors::Vector velocities(0);
    const dealii::ComponentMask              velocity_mask =
      d->fe->component_mask(velocities);
    std::map<dealii::types::global_dof_index, double> values;
    if (d->inlet)
      {
        d->inlet->set_time(t);
        dealii::VectorTools::interpolate_boundary_values(
          *d->mapping, d->dof, d->inlet_id, *d->inlet, values, velocity_mask);
      }
    // No slip wins on the inlet rim (a membrane's rim is held).
    if (d->parameters.wall.cmm)
      {
        for (auto &[i, v] : values)
          if (d->wall_dofs.is_element(i))
            v = 0.;
      }
    else
      for (const unsigned int id : d->wall_ids)
        dealii::VectorTools::interpolate_boundary_values(
          *d->mapping,
          d->dof,
          id,
          dealii::Functions::ZeroFunction<3>(4),
          values,
          velocity_mask);
    for (const auto &[i, v] : values)
      if (d->solution.locally_owned_elements().is_element(i))
        d->solution(i) = v;
    d->solution.compress(dealii::VectorOperation::insert);
  }



  void
  NavierStokes::assemble(const bool with_matrix)
  {
    dealii::TimerOutput::Scope scope(d->timer, "assemble");
    const auto                &p = d->parameters;
    const double rho = p.density, mu = p.viscosity, dt = p.time_step;
    const auto [alpha_m, alpha_f, gamma] = p.levels();
    const double       cm = alpha_m / (gamma * dt); // d(u_t,n+am)/du_{n+1}
    const double       cf = alpha_f;                // d(u_n+af)/du_{n+1}
    const unsigned int n  = d->fe->n_dofs_per_cell();
    KernelCoefficients coefficients;
    coefficients.rho               = rho;
    coefficients.mu                = mu;
    coefficients.dt                = dt;
    coefficients.cm                = cm;
    coefficients.cf                = cf;
    coefficients.c_inverse         = p.c_inverse;
    coefficients.c_time            = p.c_time;
    coefficients.symmetric_viscous = p.symmetric_viscous;
    coefficients.simplex           = d->mesh.simplex;
    coefficients.convection        = !d->stokes;

    dealii::FEValues<3>    fe_values(*d->mapping,
                                  *d->fe,
                                  *d->quadrature,
                                  dealii::update_values |
                                    dealii::update_gradients |
                                    dealii::update_JxW_values |
                                    dealii::update_inverse_jacobians);
    dealii::Vector<double> local_evaluation(n), local_current(n), local_rate(n);
    const DofTable         dof = dof_table(*d->fe);
    // Backflow stabilisation on the faces of outlets closed by tractions
    // (not on a closed loop's inlet, where the flow enters by design).
    std::set<dealii::types::boundary_id> outlet_ids;
    for (const internal::Cap &cap : d->caps)
      if (cap.coupled() && p.backflow > 0. && !d->stokes &&
          !(cap.network_face >= 0 && d->network->feeds_model(cap.network_face)))
        outlet_ids.insert(cap.id);
    dealii::FEFaceValues<3>                      face_values(*d->mapping,
                                        *d->fe,
                                        *d->face_quadrature,
                                        dealii::update_values |
                                          dealii::update_normal_vectors |
                                          dealii::update_JxW_values);
    dealii::FullMatrix<double>                   cell_matrix(n, n);
    dealii::Vector<double>                       cell_rhs(n);
    std::vector<dealii::types::global_dof_index> dofs(n);

    if (with_matrix)
      d->jacobian = 0.;
    d->rhs = 0.;
    // The states' ghosted local data, read through the cell dofs'
    // positions (an element access of a Trilinos vector is a map lookup).
    const auto data = [](const BlockVector &v, const unsigned int b) {
      return static_cast<const double *>(v.block(b).trilinos_vector()[0]);
    };
    const double *evaluation[2] = {data(d->evaluation, 0),
                                   data(d->evaluation, 1)};
    const double *current[2]    = {data(d->current, 0), data(d->current, 1)};
    const double *rate[2]       = {data(d->rate, 0), data(d->rate, 1)};
    std::size_t   position      = 0;
    for (const auto &cell : d->dof.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          for (unsigned int i = 0; i < n; ++i, ++position)
            {
              const unsigned int b = d->cell_dof_block[position];
              const unsigned int k = d->cell_dof_position[position];
              local_evaluation(i)  = evaluation[b][k];
              local_current(i)     = current[b][k];
              local_rate(i)        = rate[b][k];
            }
          cell_matrix = 0.;
          cell_rhs    = 0.;
          assemble_cell(fe_values,
                        dof,
                        local_evaluation,
                        local_current,
                        local_rate,
                        coefficients,
                        with_matrix ? &cell_matrix : nullptr,
                        cell_rhs);
          if (!outlet_ids.empty() && cell->at_boundary())
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary() &&
                  outlet_ids.count(cell->face(f)->boundary_id()))
                {
                  face_values.reinit(cell, f);
                  add_backflow_terms(face_values,
                                     dof,
                                     local_evaluation,
                                     p.backflow * rho,
                                     cf,
                                     cell_rhs,
                                     with_matrix ? &cell_matrix : nullptr);
                }
          cell->get_dof_indices(dofs);
          if (with_matrix)
            d->zero_constraints.distribute_local_to_global(
              cell_matrix, cell_rhs, dofs, d->jacobian, d->rhs);
          else
            d->zero_constraints.distribute_local_to_global(cell_rhs,
                                                           dofs,
                                                           d->rhs);
        }
    if (d->parameters.wall.cmm)
      assemble_wall(with_matrix);
    if (with_matrix)
      d->jacobian.compress(dealii::VectorOperation::add);
    d->rhs.compress(dealii::VectorOperation::add);
  }



  double
  NavierStokes::time() const
  {
    return d->time;
  }



  unsigned int
  NavierStokes::step() const
  {
    return d->step;
  }



  const std::vector<std::string> &
  NavierStokes::cap_names() const
  {
    return d->cap_names;
  }



  std::vector<double>
  NavierStokes::cap_flows() const
  {
    std::vector<double> q;
    for (const auto &cap : d->caps)
      q.push_back(cap.weights.block(0) * d->old_solution.block(0));
    return q;
  }



  std::vector<double>
  NavierStokes::cap_pressures() const
  {
    std::vector<double> pressures;
    for (const auto &cap : d->caps)
      pressures.push_back(cap.weights.block(1) * d->old_solution.block(1) /
                          cap.area);
    return pressures;
  }



  std::vector<dealii::Tensor<1, 4>>
  NavierStokes::evaluate(const std::vector<dealii::Point<3>> &points,
                         std::vector<bool>                   *inside) const
  {
    return d->evaluate(d->old_solution, points, inside);
  }



  unsigned long
  NavierStokes::n_dofs() const
  {
    return d->dof.n_dofs();
  }



  dealii::TimerOutput &
  NavierStokes::timer()
  {
    return d->timer;
  }
} // namespace kessel::threed
