// The fields of the 3D solver for ParaView: velocity, pressure, the
// membrane wall's displacement and the rank, as PVTU with a PVD record.
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/data_postprocessor.h>

#include <kessel/threed/navier_stokes.h>

#include "navier_stokes_data.h"

#include <filesystem>
#include <fstream>

namespace kessel::threed
{
  namespace
  {
    /// The first three components of a four-component field (cm).
    class WallDisplacement : public dealii::DataPostprocessorVector<3>
    {
    public:
      WallDisplacement()
        : dealii::DataPostprocessorVector<3>("wall_displacement",
                                             dealii::update_values)
      {}

      void
      evaluate_vector_field(
        const dealii::DataPostprocessorInputs::Vector<3> &inputs,
        std::vector<dealii::Vector<double>> &computed) const override
      {
        for (unsigned int q = 0; q < computed.size(); ++q)
          for (unsigned int c = 0; c < 3; ++c)
            computed[q](c) = inputs.solution_values[q](c);
      }
    };
  } // namespace



  void
  NavierStokes::write_fields(const std::string &directory)
  {
    dealii::TimerOutput::Scope scope(d->timer, "output");
    d->evaluation                  = d->old_solution;
    std::vector<std::string> names = {"velocity",
                                      "velocity",
                                      "velocity",
                                      "pressure"};
    std::vector<
      dealii::DataComponentInterpretation::DataComponentInterpretation>
      interpretation(
        3, dealii::DataComponentInterpretation::component_is_part_of_vector);
    interpretation.push_back(
      dealii::DataComponentInterpretation::component_is_scalar);
    dealii::DataOut<3> data_out;
    data_out.attach_dof_handler(d->dof);
    data_out.add_data_vector(d->evaluation,
                             names,
                             dealii::DataOut<3>::type_dof_data,
                             interpretation);
    // The membrane wall's displacement: the velocity components of a
    // second vector.
    const WallDisplacement wall_displacement;
    if (d->parameters.wall.cmm)
      {
        d->displacement_level = d->displacement;
        data_out.add_data_vector(d->displacement_level, wall_displacement);
      }
    dealii::Vector<float> subdomain(d->mesh.triangulation->n_active_cells());
    subdomain = dealii::Utilities::MPI::this_mpi_process(d->comm);
    data_out.add_data_vector(subdomain, "rank");
    data_out.build_patches(*d->mapping);
    const std::string pvtu = data_out.write_vtu_with_pvtu_record(
      directory + "/", "solution", d->output_count++, d->comm, 5);
    d->pvd_records.emplace_back(d->time, pvtu);
    if (dealii::Utilities::MPI::this_mpi_process(d->comm) == 0)
      {
        const std::string name = directory + "/solution.pvd";
        {
          std::ofstream pvd(name + ".tmp");
          dealii::DataOutBase::write_pvd_record(pvd, d->pvd_records);
        }
        std::filesystem::rename(name + ".tmp", name);
      }
  }
} // namespace kessel::threed
