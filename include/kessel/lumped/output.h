#ifndef KESSEL_LUMPED_OUTPUT_H
#define KESSEL_LUMPED_OUTPUT_H

#include <kessel/lumped/model.h>
#include <kessel/lumped/simulator.h>

#include <ostream>

namespace kessel::lumped
{
  /**
   * Writes results in svZeroDSolver's CSV layout, following the model's
   * output options: vessel-based (name,time,flow_in,flow_out,pressure_in,
   * pressure_out [,d_...]) or variable-based (name,time,y [,ydot]), all
   * stored times or their mean only. Numbers as %.16e. CGS units.
   */
  void
  write_svzerod_csv(const Model   &model,
                    const Results &results,
                    std::ostream  &out);

  /**
   * Writes the outlet histories `time,Q_<name>,p_<name>,...` for every
   * boundary condition at a vessel outlet (flow out of the network in
   * cm^3/s, pressure in dyn/cm^2): the layout `kessel periodicity` reads.
   */
  void
  write_outlet_history(const Model   &model,
                       const Results &results,
                       std::ostream  &out);
} // namespace kessel::lumped

#endif
