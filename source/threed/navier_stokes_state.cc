// Saving and restoring the state of threed::NavierStokes for checkpoints:
// by vertex of the serial mesh, so that a run saved on p ranks resumes on
// any number of ranks.
#include <deal.II/base/mpi.h>
#include <deal.II/numerics/rtree.h>

#include "navier_stokes_data.h"

#include <algorithm>
#include <cmath>

namespace kessel::threed
{
  namespace
  {
    /// Calls f(dof, vertex, component) for every locally owned dof: the
    /// serial mesh's vertex at the dof's support point (P1 and Q1 dofs sit
    /// on the cell's vertices, in the order of the vertices). The map is
    /// found once (a nearest-vertex search per cell dof, seconds on a
    /// patient mesh) and kept, so that checkpoints cost a gather only.
    template <typename Data, typename F>
    void
    for_owned_dofs(Data &d, const F &f)
    {
      auto &map = d.owned_dof_vertex;
      if (map.empty())
        {
          namespace bgi      = boost::geometry::index;
          const auto &serial = d.mesh.serial;
          const auto &fe     = *d.fe;
          const auto  owned  = d.dof.locally_owned_dofs();
          std::vector<std::pair<dealii::Point<3>, unsigned int>> entries;
          for (unsigned int i = 0; i < serial.points.size(); ++i)
            entries.emplace_back(serial.points[i], i);
          const bgi::rtree<std::pair<dealii::Point<3>, unsigned int>,
                           bgi::linear<16>>
            tree(entries.begin(), entries.end());
          std::vector<dealii::types::global_dof_index> indices(
            fe.dofs_per_cell);
          std::vector<std::pair<dealii::Point<3>, unsigned int>> hit;
          std::vector<bool> done(owned.n_elements(), false);
          for (const auto &cell : d.dof.active_cell_iterators())
            if (cell->is_locally_owned())
              {
                cell->get_dof_indices(indices);
                for (unsigned int i = 0; i < fe.dofs_per_cell; ++i)
                  if (owned.is_element(indices[i]) &&
                      !done[owned.index_within_set(indices[i])])
                    {
                      done[owned.index_within_set(indices[i])] = true;
                      const auto [component, vertex] =
                        fe.system_to_component_index(i);
                      hit.clear();
                      tree.query(bgi::nearest(cell->vertex(vertex), 1),
                                 std::back_inserter(hit));
                      AssertThrow(
                        hit.front().first.distance(cell->vertex(vertex)) <=
                          1e-9 * (1. + hit.front().first.norm()),
                        dealii::ExcMessage("Checkpoint: a mesh vertex is not a "
                                           "vertex of the serial mesh."));
                      map.emplace_back(indices[i],
                                       4 * hit.front().second + component);
                    }
              }
        }
      for (const auto &[dof, code] : map)
        f(dof, code / 4, code % 4);
    }
  } // namespace



  std::pair<dealii::Point<3>, double>
  NavierStokes::largest_residual() const
  {
    // Per rank: the owned velocity dof with the largest |R|, then the
    // largest over ranks (NaN counts as largest).
    std::vector<double> local = {-1., 0., 0., 0.};
    const auto         &rhs   = d->rhs;
    for_owned_dofs(
      *d,
      [&](const auto         dof,
          const unsigned int vertex,
          const unsigned int component) {
        if (component == 3)
          return;
        const double r = std::abs(rhs(dof));
        if (!(r <= local[0]))
          {
            const auto &x = d->mesh.serial.points[vertex];
            local         = {std::isfinite(r) ? r : 1e300, x[0], x[1], x[2]};
          }
      });
    const auto all = dealii::Utilities::MPI::all_gather(d->comm, local);
    std::vector<double> best = all.front();
    for (const auto &a : all)
      if (a[0] > best[0])
        best = a;
    return {dealii::Point<3>(best[1], best[2], best[3]), best[0]};
  }



  namespace
  {
    /// The values of @p vectors at every (vertex, component) of the serial
    /// mesh, on rank 0 (empty elsewhere): 4 * vectors.size() per vertex,
    /// the vectors' four components in turn. Collective.
    template <typename Data>
    std::vector<double>
    gather_by_vertex(Data &d, const std::vector<const BlockVector *> &vectors)
    {
      const std::size_t   m = vectors.size();
      std::vector<double> local;
      for_owned_dofs(d,
                     [&](const auto         dof,
                         const unsigned int vertex,
                         const unsigned int component) {
                       local.push_back(4. * vertex + component);
                       for (const BlockVector *v : vectors)
                         local.push_back((*v)(dof));
                     });
      const auto gathered = dealii::Utilities::MPI::gather(d.comm, local, 0);
      std::vector<double> values;
      if (dealii::Utilities::MPI::this_mpi_process(d.comm) != 0)
        return values;
      const std::size_t n = d.mesh.serial.points.size();
      values.assign(4 * m * n, 0.);
      std::vector<bool> seen(4 * n, false);
      for (const auto &part : gathered)
        for (std::size_t k = 0; k + m < part.size(); k += m + 1)
          {
            const auto        i      = static_cast<std::size_t>(part[k]);
            const std::size_t vertex = i / 4, component = i % 4;
            for (std::size_t j = 0; j < m; ++j)
              values[4 * m * vertex + 4 * j + component] = part[k + 1 + j];
            seen[i] = true;
          }
      AssertThrow(std::all_of(seen.begin(),
                              seen.end(),
                              [](bool b) { return b; }),
                  dealii::ExcMessage("Checkpoint: some vertices carry no "
                                     "degree of freedom."));
      return values;
    }



    /// The inverse of gather_by_vertex (every rank passes all values).
    template <typename Data>
    void
    scatter_by_vertex(Data                             &d,
                      const std::vector<double>        &values,
                      const std::vector<BlockVector *> &vectors)
    {
      const std::size_t m = vectors.size();
      const std::size_t n = d.mesh.serial.points.size();
      AssertThrow(values.size() == 4 * m * n,
                  dealii::ExcMessage("Checkpoint: it holds " +
                                     std::to_string(values.size() / (4 * m)) +
                                     " vertices, but the mesh has " +
                                     std::to_string(n) +
                                     " (a checkpoint of another mesh?)."));
      for_owned_dofs(d,
                     [&](const auto         dof,
                         const unsigned int vertex,
                         const unsigned int component) {
                       for (std::size_t j = 0; j < m; ++j)
                         (*vectors[j])(dof) =
                           values[4 * m * vertex + 4 * j + component];
                     });
      for (BlockVector *v : vectors)
        v->compress(dealii::VectorOperation::insert);
    }
  } // namespace



  NavierStokes::State
  NavierStokes::save_state() const
  {
    State state;
    state.values = gather_by_vertex(*d, {&d->old_solution, &d->old_rate});
    if (d->parameters.wall.cmm)
      state.wall_displacement = gather_by_vertex(*d, {&d->displacement});
    state.time           = d->time;
    state.step           = d->step;
    state.largest_inflow = d->largest_inflow;
    state.output_count   = d->output_count;
    state.pvd_records    = d->pvd_records;
    // The kept preconditioner's origin and age, so that the resumed run
    // builds the same one.
    if (const auto origin = d->committed_origin)
      {
        state.preconditioner_origin = gather_by_vertex(
          *d, {&origin->old_solution, &origin->old_rate, &origin->solution});
        state.origin_dt      = origin->dt;
        state.origin_scale   = origin->continuity_scale;
        const auto &age      = d->committed_age;
        state.age_steps      = age.steps;
        state.age_built_rate = age.built_rate;
        state.age_last_rate  = age.last_rate;
        state.age_rebuild    = age.rebuild;
      }
    return state;
  }



  void
  NavierStokes::load_state(const State &state)
  {
    if (!state.preconditioner_origin.empty() &&
        d->parameters.linear.when_slower)
      {
        auto origin          = std::make_shared<Data::PreconditionerOrigin>();
        origin->old_solution = d->old_solution;
        origin->old_rate     = d->old_rate;
        origin->solution     = d->solution;
        scatter_by_vertex(*d,
                          state.preconditioner_origin,
                          {&origin->old_solution,
                           &origin->old_rate,
                           &origin->solution});
        origin->dt               = state.origin_dt;
        origin->continuity_scale = state.origin_scale;
        d->committed_origin      = origin;
        auto &age                = d->committed_age;
        age.steps                = state.age_steps;
        age.continuity_scale     = state.origin_scale;
        age.built_rate           = state.age_built_rate;
        age.last_rate            = state.age_last_rate;
        age.rebuild              = state.age_rebuild;
        rebuild_preconditioner_from_origin();
      }
    scatter_by_vertex(*d, state.values, {&d->solution, &d->old_rate});
    d->old_solution = d->solution;
    if (d->parameters.wall.cmm)
      {
        AssertThrow(!state.wall_displacement.empty(),
                    dealii::ExcMessage("Checkpoint: Wall model = cmm, but "
                                       "the checkpoint is of a rigid-wall "
                                       "run."));
        scatter_by_vertex(*d, state.wall_displacement, {&d->displacement});
      }
    d->time           = state.time;
    d->step           = state.step;
    d->largest_inflow = state.largest_inflow;
    d->output_count   = state.output_count;
    d->pvd_records    = state.pvd_records;
  }
} // namespace kessel::threed
