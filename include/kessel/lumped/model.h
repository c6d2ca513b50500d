#ifndef KESSEL_LUMPED_MODEL_H
#define KESSEL_LUMPED_MODEL_H

#include <kessel/lumped/network.h>
#include <kessel/lumped/simulation_parameters.h>
#include <kessel/lumped/windkessel.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace kessel::lumped
{
  /**
   * A 0D model ready to run: the network, the simulation parameters, the
   * cardiac period, and what the outputs need to know (vessels with their
   * connections, outlets, the order of unknowns svZeroDSolver uses).
   */
  struct Model
  {
    Network              network;
    SimulationParameters parameters;
    /// Cardiac cycle period T in s.
    double period = 1.;

    struct Vessel
    {
      std::string  name;
      unsigned int inlet_connection;
      unsigned int outlet_connection;
    };
    /// Vessels in input order (the vessel-based CSV rows).
    std::vector<Vessel> vessels;

    struct Boundary
    {
      std::string  name;
      std::string  type;
      unsigned int connection;
      /// True where the condition closes a vessel outlet.
      bool is_outlet;
      /// Set for RCR outlets.
      std::optional<RCRParameters> rcr;
    };
    /// Boundary conditions in input order.
    std::vector<Boundary> boundaries;

    /// Connection names "<upstream>:<downstream>" in creation order.
    std::vector<std::string> connection_names;

    /// Start values {unknown name: value} (svZeroDSolver initial_condition).
    std::map<std::string, double> initial_values, initial_derivatives;

    /// Warnings found while reading (ignored keys and the like).
    std::vector<std::string> warnings;

    /**
     * Unknown names and global indices in svZeroDSolver's order
     * (flow:<c>, pressure:<c> per connection, then internal variables as
     * <variable>:<block>), for variable-based output and initial values.
     */
    std::vector<std::pair<std::string, unsigned int>>
    named_unknowns() const;
  };
} // namespace kessel::lumped

#endif
