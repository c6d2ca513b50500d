#ifndef KESSEL_NETWORK_LPN_MERGE_H
#define KESSEL_NETWORK_LPN_MERGE_H

#include <nlohmann/json.hpp>

#include <string>

namespace kessel::network
{
  /**
   * Merges the svZeroDSolver network of an LPN outlet into a 0D model's
   * JSON, so that svZeroDSolver (and Kessel's 0D solver) run the outlet as
   * the 1D and 3D models do. The network of @p file seen from its FLOW
   * block @p inlet (empty: the only one) is copied into @p model with every
   * name prefixed by "@p cap:" and its vessel ids moved past the model's;
   * the FLOW block goes, and a junction "@p cap:inlet" joins the model's
   * vessel @p vessel_id (whose outlet boundary condition goes) to the
   * vessel the FLOW block fed. Throws, naming the cap and the file, if the
   * FLOW block does not feed exactly one vessel or the network has blocks
   * that cannot be merged (chambers, closed-loop blocks, initial values).
   */
  void
  merge_outlet_network(nlohmann::ordered_json &model,
                       unsigned int            vessel_id,
                       const std::string      &cap,
                       const std::string      &file,
                       const std::string      &inlet);
} // namespace kessel::network

#endif
