// The private data of threed::NavierStokes (not installed).
#ifndef KESSEL_THREED_NAVIER_STOKES_DATA_H
#define KESSEL_THREED_NAVIER_STOKES_DATA_H

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>

#include <kessel/coupling/lumped_network.h>
#include <kessel/threed/linear_solver.h>
#include <kessel/threed/navier_stokes.h>
#include <kessel/threed/point_values.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace kessel::threed
{
  namespace internal
  {
    /// Flux and area weights of one cap: Q = flux . u, mean p = weights . p
    /// / area; the coupling vector is the flux vector without the entries
    /// of constrained (no-slip, inflow) dofs.
    struct Cap
    {
      unsigned int                           id = 0;
      std::string                            name;
      BlockVector                            weights;
      Vector                                 coupling;
      double                                 area = 0.;
      dealii::Tensor<1, 3>                   normal;
      std::shared_ptr<coupling::OutletModel> outlet;
      /// The cap's place among the faces of the 0D network that couples
      /// several caps (NavierStokes::set_network), or -1.
      int    network_face = -1;
      double flow_start   = 0.;

      /// Whether a traction P(Q) closes the cap (an outlet model or the
      /// network), rather than a prescribed inflow.
      bool
      coupled() const
      {
        return outlet != nullptr || network_face >= 0;
      }
    };
  } // namespace internal



  /// The solver's state, shared by navier_stokes.cc and
  /// navier_stokes_state.cc.
  struct NavierStokes::Data
  {
    Data(FlowMesh &mesh, const FlowParameters &p, std::ostream &log)
      : mesh(mesh)
      , parameters(p)
      , comm(mesh.triangulation->get_communicator())
      , out(log, dealii::Utilities::MPI::this_mpi_process(comm) == 0)
      , dof(*mesh.triangulation)
      // Rank 0's times: a communicator-bound timer would synchronise in
      // its destructor, and warns when a failed step unwinds it.
      , timer(out, dealii::TimerOutput::never, dealii::TimerOutput::wall_times)
    {}

    FlowMesh                              &mesh;
    FlowParameters                         parameters;
    MPI_Comm                               comm;
    dealii::ConditionalOStream             out;
    std::unique_ptr<dealii::Mapping<3>>    mapping;
    std::unique_ptr<dealii::FESystem<3>>   fe;
    std::unique_ptr<dealii::Quadrature<3>> quadrature;
    std::unique_ptr<dealii::Quadrature<2>> face_quadrature;
    dealii::DoFHandler<3>                  dof;
    std::vector<dealii::IndexSet>          owned, relevant;
    dealii::AffineConstraints<double>      zero_constraints;
    std::vector<std::vector<bool>>         velocity_modes;
    BlockMatrix                            jacobian;
    BlockVector solution, old_solution, old_rate, rhs, increment;
    // Ghosted: u_{n+af} (velocity block), u_t at n+am, (u, p)_{n+1}.
    BlockVector                evaluation, rate, current;
    std::vector<internal::Cap> caps;
    std::vector<std::string>   cap_names;
    std::vector<unsigned int>  wall_ids;
    unsigned int               inlet_id = dealii::numbers::invalid_unsigned_int;
    std::shared_ptr<InflowProfile>                                 inlet;
    std::map<unsigned int, std::shared_ptr<coupling::OutletModel>> outlets;
    /// The 0D network coupled at several caps, and those caps in its face
    /// order.
    std::shared_ptr<coupling::LumpedNetworkCoupling> network;
    std::vector<unsigned int>                        network_faces;
    BlockPreconditioner                              preconditioner;
    /// The caps' coupling vectors (fixed by the mesh; built at the first
    /// step after setup(), kept with the preconditioner that refers to them).
    std::unique_ptr<CouplingVectors> couplings;
    const CouplingVectors &
    coupling_vectors()
    {
      if (!couplings)
        {
          std::vector<Vector> vectors;
          for (const auto &cap : caps)
            if (cap.coupled())
              vectors.push_back(cap.coupling);
          couplings = std::make_unique<CouplingVectors>(vectors);
        }
      return *couplings;
    }
    /// Reuse of the preconditioner over steps (when slower): steps it has
    /// served, the continuity scale it was built with, FGMRES iterations
    /// per Newton iteration of its first step and of the last step, and a
    /// rebuild asked for (after setup, a failed step or a new step length).
    struct PreconditionerAge
    {
      unsigned int steps            = 0;
      double       continuity_scale = 1.;
      double       built_rate = 0., last_rate = 0.;
      bool         rebuild = true;
    };
    /// What the kept preconditioner was built from: the committed state
    /// and the Newton iterate of that step, its length and scale.
    struct PreconditionerOrigin
    {
      BlockVector old_solution, old_rate, solution;
      double      dt = 0., continuity_scale = 1.;
    };
    /// The working age and origin, and those of the last committed step
    /// (what a checkpoint saves; a failed attempt does not commit).
    PreconditionerAge preconditioner_age, committed_age;
    std::shared_ptr<const PreconditionerOrigin> origin, committed_origin;
    dealii::TimerOutput                         timer;
    double                                      time           = 0.;
    unsigned int                                step           = 0;
    double                                      largest_inflow = 0.;
    std::vector<std::pair<double, std::string>> pvd_records;
    /// Per locally owned cell (in iteration order) and cell dof: its block
    /// and its position in that block's ghosted Trilinos data, so that
    /// assembly reads the states without a map lookup per entry.
    std::vector<unsigned char> cell_dof_block;
    std::vector<unsigned int>  cell_dof_position;
    /// Point evaluation (built on first use).
    mutable std::unique_ptr<PointValues> point_values;
    /// The four components of @p v at @p points (collective; through the
    /// ghosted vector current, so not during a step).
    std::vector<dealii::Tensor<1, 4>>
    evaluate(const BlockVector                   &v,
             const std::vector<dealii::Point<3>> &points,
             std::vector<bool>                   *inside = nullptr)
    {
      current = v;
      if (!point_values)
        point_values = std::make_unique<PointValues>(*mapping, dof);
      return point_values->evaluate(points, current, inside);
    }
    unsigned int output_count = 0;
    /// The membrane wall (Wall model = cmm): the velocity dofs on wall
    /// faces (locally relevant), a mask that is 1 on the owned ones, the
    /// flux weights int_wall N n, the committed displacement d_n and, ghosted,
    /// d at n+alpha_f of the current iterate.
    dealii::IndexSet wall_dofs;
    BlockVector      wall_mask, wall_weights, displacement;
    BlockVector      displacement_level;
    /// The wall's displacement under a unit pressure (wall_compliance()).
    BlockVector wall_unit;
    /// (E, h) at the quadrature points of each owned wall face, by
    /// (active cell index, face): WallPropertyField asked once.
    std::map<std::pair<unsigned int, unsigned int>,
             std::vector<std::pair<double, double>>>
      wall_properties;
    const std::vector<std::pair<double, double>> &
    wall_properties_of(const unsigned int cell, const unsigned int face) const
    {
      return wall_properties.at({cell, face});
    }
    /// The Stokes equations (project_velocity): no convection, SUPG or
    /// backflow terms.
    bool stokes = false;
    /// Step recovery: the substeps per step after a failed step, and the
    /// good steps taken with them since (step_recovery.cc).
    unsigned int substeps = 1, good_steps = 0;
    /// Per owned dof, the serial mesh's vertex * 4 + component at its
    /// support point (checkpoints; built on first use, cleared by setup()).
    std::vector<std::pair<dealii::types::global_dof_index, unsigned int>>
      owned_dof_vertex;
  };
} // namespace kessel::threed

#endif
