#include <kessel/lumped/model.h>

namespace kessel::lumped
{
  std::vector<std::pair<std::string, unsigned int>>
  Model::named_unknowns() const
  {
    std::vector<std::pair<std::string, unsigned int>> names;
    for (unsigned int c = 0; c < connection_names.size(); ++c)
      {
        names.emplace_back("flow:" + connection_names[c],
                           network.flow_index(c));
        names.emplace_back("pressure:" + connection_names[c],
                           network.pressure_index(c));
      }
    for (const auto &block : network.blocks())
      {
        const auto internal = block->internal_variable_names();
        // Internal variables follow the connections' (and precede any
        // foreign ones, Block::foreign_variables()).
        const unsigned int offset = 2 * (block->inlet_connections.size() +
                                         block->outlet_connections.size());
        for (unsigned int i = 0; i < internal.size(); ++i)
          names.emplace_back(internal[i] + ":" + block->name(),
                             block->variables[offset + i]);
      }
    return names;
  }
} // namespace kessel::lumped
