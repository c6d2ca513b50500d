#include <deal.II/base/data_out_base.h>

#include <kessel/base/atomic_file.h>
#include <kessel/oned/field_output.h>

#include <iomanip>
#include <sstream>

namespace kessel::oned
{
  FieldOutput::FieldOutput(const System &system)
    : system(system)
  {}



  void
  FieldOutput::write(const std::string            &directory,
                     const std::string            &name,
                     const dealii::Vector<double> &y,
                     const double                  time)
  {
    // One patch per element: deal.II's low-level VTU writer, no DoFHandler
    // needed for linear elements on a line.
    const auto                                   &model = system.model();
    std::vector<dealii::DataOutBase::Patch<1, 3>> patches;
    for (unsigned int s = 0; s < model.segments.size(); ++s)
      {
        const auto  &tria = system.triangulation(s);
        unsigned int k    = 0;
        for (const auto &cell : tria.active_cell_iterators())
          {
            dealii::DataOutBase::Patch<1, 3> patch;
            patch.vertices[0]    = cell->vertex(0);
            patch.vertices[1]    = cell->vertex(1);
            patch.n_subdivisions = 1;
            patch.patch_index    = patches.size();
            patch.data.reinit(4, 2);
            for (unsigned int v = 0; v < 2; ++v)
              {
                const double P   = system.pressure(y, s, k + v);
                patch.data(0, v) = y[system.index(s, k + v, 0)];
                patch.data(1, v) = y[system.index(s, k + v, 1)];
                patch.data(2, v) = P;
                patch.data(3, v) = P / 1333.22;
              }
            patches.push_back(patch);
            ++k;
          }
      }
    std::ostringstream file_name;
    file_name << name << '_' << std::setw(5) << std::setfill('0')
              << written.size() << ".vtu";
    base::AtomicFile              file(directory + "/" + file_name.str());
    dealii::DataOutBase::VtkFlags flags;
    flags.time = time;
    dealii::DataOutBase::write_vtu(
      patches,
      {"area", "flow", "pressure", "pressure_mmHg"},
      {},
      flags,
      file.stream());
    file.commit();
    written.emplace_back(time, file_name.str());
  }



  void
  FieldOutput::write_pvd(const std::string &directory,
                         const std::string &name) const
  {
    base::AtomicFile file(directory + "/" + name + ".pvd");
    dealii::DataOutBase::write_pvd_record(file.stream(), written);
    file.commit();
  }
} // namespace kessel::oned
