// The preconditioner kept over time steps (Linear solver / Rebuild
// preconditioner = when slower): when to build a new one, and how a resumed
// run builds exactly the one the interrupted run was using.
#include <kessel/threed/navier_stokes.h>

#include "navier_stokes_data.h"

namespace kessel::threed
{
  bool
  NavierStokes::preconditioner_rebuild_due() const
  {
    const auto &linear = d->parameters.linear;
    const auto &age    = d->preconditioner_age;
    // A kept preconditioner of another step length (a substep, a steady
    // start's pseudo step) is not used: the mass term scales with 1/dt.
    return !linear.when_slower || !d->preconditioner.initialized() ||
           age.rebuild || age.steps >= linear.reuse_limit ||
           age.last_rate > linear.slower_factor * age.built_rate ||
           !d->origin || d->origin->dt != d->parameters.time_step;
  }



  void
  NavierStokes::build_preconditioner(const double continuity_scale,
                                     const double dt,
                                     const bool   record_origin)
  {
    d->preconditioner.initialize(d->jacobian,
                                 d->velocity_modes,
                                 d->coupling_vectors());
    auto &age            = d->preconditioner_age;
    age.steps            = 0;
    age.continuity_scale = continuity_scale;
    age.rebuild          = false;
    if (!d->parameters.linear.when_slower || !record_origin)
      return;
    // What the Jacobian was assembled from: three vectors, so that a
    // checkpoint can carry it.
    auto origin              = std::make_shared<Data::PreconditionerOrigin>();
    origin->old_solution     = d->old_solution;
    origin->old_rate         = d->old_rate;
    origin->solution         = d->solution;
    origin->dt               = dt;
    origin->continuity_scale = continuity_scale;
    d->origin                = origin;
  }



  void
  NavierStokes::rebuild_preconditioner_from_origin()
  {
    const auto origin = d->committed_origin;
    if (!origin)
      return;
    // The Jacobian of that iterate, scaled as then; the state vectors are
    // overwritten here and set by the caller afterwards.
    d->old_solution         = origin->old_solution;
    d->old_rate             = origin->old_rate;
    d->solution             = origin->solution;
    const double time_step  = d->parameters.time_step;
    d->parameters.time_step = origin->dt;
    BlockVector rate_new(d->old_rate);
    compute_levels(rate_new, origin->dt);
    assemble(true);
    scale_continuity_rows(origin->continuity_scale, true);
    d->parameters.time_step = time_step;
    const auto age          = d->committed_age;
    build_preconditioner(origin->continuity_scale, origin->dt, false);
    d->preconditioner_age = d->committed_age = age;
    d->origin                                = origin;
  }



  void
  NavierStokes::scale_continuity_rows(const double scale,
                                      const bool   with_matrix)
  {
    d->rhs.block(1) *= scale;
    if (with_matrix)
      {
        d->jacobian.block(1, 0) *= scale;
        d->jacobian.block(1, 1) *= scale;
      }
  }
} // namespace kessel::threed
