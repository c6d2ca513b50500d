#ifndef KESSEL_ONED_FIELD_OUTPUT_H
#define KESSEL_ONED_FIELD_OUTPUT_H

#include <deal.II/lac/vector.h>

#include <kessel/oned/system.h>

#include <string>
#include <utility>
#include <vector>

namespace kessel::oned
{
  /**
   * The network's fields over time for ParaView: one VTU file per saved
   * state (every segment's elements placed at their node coordinates, point
   * data area [cm^2], flow [cm^3/s], pressure [dyn/cm^2] and pressure_mmHg)
   * and a PVD file that lists them with their times.
   */
  class FieldOutput
  {
  public:
    explicit FieldOutput(const System &system);

    /// Writes <directory>/<name>_<index>.vtu for the state @p y at @p time.
    void
    write(const std::string            &directory,
          const std::string            &name,
          const dealii::Vector<double> &y,
          const double                  time);

    /// Writes <directory>/<name>.pvd listing everything written so far.
    void
    write_pvd(const std::string &directory, const std::string &name) const;

  private:
    const System                               &system;
    std::vector<std::pair<double, std::string>> written;
  };
} // namespace kessel::oned

#endif
