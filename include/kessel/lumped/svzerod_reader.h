#ifndef KESSEL_LUMPED_SVZEROD_READER_H
#define KESSEL_LUMPED_SVZEROD_READER_H

#include <kessel/lumped/model.h>

#include <memory>
#include <string>

namespace kessel::lumped
{
  /**
   * Reads an svZeroDSolver input file (JSON: simulation_parameters,
   * vessels, junctions, boundary_conditions, valves, initial_condition) into
   * a finalized Model. Every problem is reported by an exception whose
   * message names the file and the item; keys that svZeroDSolver accepts but
   * Kessel does not use end up in Model::warnings.
   */
  std::unique_ptr<Model>
  read_svzerod_json(const std::string &filename);

  /// The same for JSON text; @p source names it in messages.
  std::unique_ptr<Model>
  parse_svzerod_json(const std::string &text, const std::string &source);
} // namespace kessel::lumped

#endif
