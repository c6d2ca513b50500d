#ifndef KESSEL_ONED_DAT_FILE_H
#define KESSEL_ONED_DAT_FILE_H

#include <string>
#include <vector>

namespace kessel::oned
{
  /**
   * Reads an svOneDSolver-format result file (<MODEL><segment>_flow.dat and
   * the like): one row per node from inlet to outlet, one column per saved
   * state, the first column the start.
   */
  std::vector<std::vector<double>>
  read_dat_file(const std::string &filename);

  /// The last saved value at the first (inlet) or last (outlet) node.
  double
  last_saved_value(const std::string &filename, const bool outlet_node);
} // namespace kessel::oned

#endif
