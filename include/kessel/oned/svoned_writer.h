#ifndef KESSEL_ONED_SVONED_WRITER_H
#define KESSEL_ONED_SVONED_WRITER_H

#include <kessel/oned/model.h>

#include <string>

namespace kessel::oned
{
  /**
   * Writes @p model as an svOneDSolver input file (the cards read_svoned()
   * reads: MODEL, NODE, JOINT/JOINTINLET/JOINTOUTLET, SEGMENT, DATATABLE,
   * MATERIAL, SOLVEROPTIONS, OUTPUT), atomically, so that generated models
   * run in svOneDSolver as well as in Kessel.
   */
  void
  write_svoned(const Model &model, const std::string &filename);
} // namespace kessel::oned

#endif
