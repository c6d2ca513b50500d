#ifndef KESSEL_PERIODICITY_OUTLET_MODELS_H
#define KESSEL_PERIODICITY_OUTLET_MODELS_H

#include <kessel/periodicity/outlet_model.h>

#include <map>
#include <string>

namespace kessel::periodicity
{
  /// The cardiac period and the 0D model of every outlet.
  struct OutletModels
  {
    /// T in s.
    double period = 0.;
    /// The file's "geometry" and "category" (empty if it has none).
    std::string                        geometry, category;
    std::map<std::string, OutletModel> outlets;
  };

  /**
   * Reads outlet models from either
   * - a boundary-condition file {"period_s": T, "rcr": {"<outlet>": {"Rp":
   *   .., "C": .., "Rd": .., "Po": ..}}, "resistance": {"<outlet>": {"R": ..,
   *   "Po": ..}}, "coronary": {"<outlet>": {"Ra1", "Ra2", "Rv1", "Ca", "Cc",
   *   "P_v", "t": [..], "Pim": [..]}}} with any of the three blocks (Po, the
   *   distal pressure, optional; the layout of data/vmr-caps/ *_rcr.json,
   *   data/vmr-cohort/ *_bc.json and Kessel's outlet_bcs.json), or
   * - an svZeroDSolver input, whose RCR boundary conditions and cardiac
   *   period are used.
   * An outlet named in two blocks is an error.
   * Missing or non-positive values are reported with the outlet's name.
   */
  OutletModels
  read_outlet_models(const std::string &filename);
} // namespace kessel::periodicity

#endif
