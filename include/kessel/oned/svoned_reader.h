#ifndef KESSEL_ONED_SVONED_READER_H
#define KESSEL_ONED_SVONED_READER_H

#include <kessel/oned/model.h>

#include <string>

namespace kessel::oned
{
  /**
   * Reads an svOneDSolver input file (cards MODEL, NODE, JOINT, JOINTINLET,
   * JOINTOUTLET, SEGMENT, DATATABLE ... ENDDATATABLE, SOLVEROPTIONS,
   * MATERIAL, OUTPUT; '#' starts a comment line; tokens separated by
   * spaces, commas or tabs; keywords case-insensitive). Every problem is
   * reported with the file name, the line and the card.
   */
  Model
  read_svoned(const std::string &filename);

  /// The same for the text of a file; @p source names it in messages.
  Model
  parse_svoned(const std::string &text, const std::string &source);
} // namespace kessel::oned

#endif
