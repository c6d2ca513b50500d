#include <deal.II/base/exceptions.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>

#include <kessel/lumped/network.h>

#include <random>

namespace kessel::lumped
{
  unsigned int
  Network::add_connection(const std::string &name)
  {
    connection_names.push_back(name);
    return static_cast<unsigned int>(connection_names.size() - 1);
  }



  Block &
  Network::add_block(std::unique_ptr<Block>           block,
                     const std::vector<unsigned int> &inlets,
                     const std::vector<unsigned int> &outlets)
  {
    AssertThrow(block_by_name.count(block->name()) == 0,
                dealii::ExcMessage("Two 0D blocks are called '" +
                                   block->name() +
                                   "': every block needs its own name."));
    block->inlet_connections     = inlets;
    block->outlet_connections    = outlets;
    block_by_name[block->name()] = static_cast<unsigned int>(block_list.size());
    block_list.push_back(std::move(block));
    return *block_list.back();
  }



  Block &
  Network::replace_block(std::unique_ptr<Block> block)
  {
    const auto it = block_by_name.find(block->name());
    AssertThrow(it != block_by_name.end(),
                dealii::ExcMessage("The 0D network has no block '" +
                                   block->name() + "' to replace."));
    auto &old = block_list[it->second];
    AssertThrow(block->n_internal_variables() == old->n_internal_variables(),
                dealii::ExcMessage("0D block '" + block->name() +
                                   "': a replacement needs as many internal "
                                   "variables."));
    block->inlet_connections  = old->inlet_connections;
    block->outlet_connections = old->outlet_connections;
    block->variables          = old->variables;
    block->equations          = old->equations;
    old                       = std::move(block);
    return *old;
  }



  void
  Network::finalize()
  {
    const unsigned int        n_connections = connection_names.size();
    std::vector<unsigned int> n_upstream(n_connections, 0),
      n_downstream(n_connections, 0);
    for (const auto &block : block_list)
      {
        for (const unsigned int c : block->inlet_connections)
          ++n_downstream[c];
        for (const unsigned int c : block->outlet_connections)
          ++n_upstream[c];
      }
    for (unsigned int c = 0; c < n_connections; ++c)
      {
        AssertThrow(n_upstream[c] <= 1 && n_downstream[c] <= 1,
                    dealii::ExcMessage("The " + connection_names[c] +
                                       " is claimed by more than one block."));
        AssertThrow(n_upstream[c] == 1 && n_downstream[c] == 1,
                    dealii::ExcMessage(
                      "The " + connection_names[c] +
                      " is connected to nothing: give it a boundary "
                      "condition or join it to a junction."));
      }

    // Two unknowns (pressure, flow) per connection, then internal ones.
    n_dofs                  = 2 * n_connections;
    unsigned int n_equation = 0;
    for (const auto &block : block_list)
      {
        block->variables.clear();
        for (const unsigned int c : block->inlet_connections)
          {
            block->variables.push_back(2 * c);
            block->variables.push_back(2 * c + 1);
          }
        for (const unsigned int c : block->outlet_connections)
          {
            block->variables.push_back(2 * c);
            block->variables.push_back(2 * c + 1);
          }
        for (unsigned int i = 0; i < block->n_internal_variables(); ++i)
          block->variables.push_back(n_dofs++);

        const unsigned int n_block_equations =
          block->inlet_connections.size() + block->outlet_connections.size() +
          block->n_internal_variables();
        block->equations.resize(n_block_equations);
        for (unsigned int &e : block->equations)
          e = n_equation++;
      }
    // Each connection has two ends, each end brings one equation: the
    // system is square by construction once every connection is joined.
    Assert(n_equation == n_dofs, dealii::ExcInternalError());

    // Variables of other blocks (after all are numbered).
    for (const auto &block : block_list)
      for (const auto &[other, local] : block->foreign_variables())
        {
          const Block *source = find_block(other);
          AssertThrow(source != nullptr && local < source->variables.size(),
                      dealii::ExcMessage("0D block '" + block->name() +
                                         "' refers to the block '" + other +
                                         "', which the network does not "
                                         "have."));
          block->variables.push_back(source->variables[local]);
        }

    // Every equation of a block may depend on every variable of the block;
    // most do not. Stored zeros mislead the direct solver's ordering (its
    // transversal picks structurally present but numerically zero entries,
    // and pivoting then fills the factors almost densely), so the pattern
    // keeps only entries that are non-zero at a generic state, probed with
    // pseudo-random values in transient and steady mode.
    dealii::DynamicSparsityPattern block_dsp(n_dofs, n_dofs);
    for (const auto &block : block_list)
      for (const unsigned int e : block->equations)
        for (const unsigned int v : block->variables)
          block_dsp.add(e, v);
    dealii::SparsityPattern block_pattern;
    block_pattern.copy_from(block_dsp);
    dealii::SparseMatrix<double> probe(block_pattern);
    dealii::Vector<double>       y(n_dofs), ydot(n_dofs), residual(n_dofs);
    std::mt19937                 random(2021);
    std::uniform_real_distribution<double> uniform(0.5, 1.5);
    dealii::DynamicSparsityPattern        &dsp = matrix_structure;
    dsp.reinit(n_dofs, n_dofs);
    // Switching blocks (valves) drop terms in some states: they are probed
    // at several states, so that each switch is seen open at least once
    // (a quarter of random states closes a heart valve; eight miss it with
    // probability 2e-5).
    const unsigned int n_probes = reference_iteration() ? 8 : 1;
    for (unsigned int probe_state = 0; probe_state < n_probes; ++probe_state)
      {
        for (unsigned int i = 0; i < n_dofs; ++i)
          {
            y[i]    = uniform(random) * (probe_state == 0 ?
                                           (i % 2 == 0 ? 1. : -1.) :
                                           (uniform(random) < 1. ? 1. : -1.));
            ydot[i] = uniform(random);
          }
        for (const bool steady : {false, true})
          {
            set_steady(steady);
            for (const double coefficient_ydot : {0., 1.})
              {
                assemble(
                  0.1234, y, ydot, residual, &probe, 1., coefficient_ydot);
                for (unsigned int i = 0; i < n_dofs; ++i)
                  for (auto it = probe.begin(i); it != probe.end(i); ++it)
                    if (it->value() != 0.)
                      dsp.add(i, it->column());
              }
          }
      }
    set_steady(false);
    finalize_structure();
  }



  unsigned int
  Network::n_unknowns() const
  {
    return n_dofs;
  }



  unsigned int
  Network::pressure_index(const unsigned int connection) const
  {
    return 2 * connection;
  }



  unsigned int
  Network::flow_index(const unsigned int connection) const
  {
    return 2 * connection + 1;
  }



  const Block *
  Network::find_block(const std::string &name) const
  {
    const auto it = block_by_name.find(name);
    return it == block_by_name.end() ? nullptr : block_list[it->second].get();
  }



  const std::vector<std::unique_ptr<Block>> &
  Network::blocks() const
  {
    return block_list;
  }



  void
  Network::assemble(const double                  time,
                    const dealii::Vector<double> &y,
                    const dealii::Vector<double> &ydot,
                    dealii::Vector<double>       &residual,
                    dealii::SparseMatrix<double> *jacobian,
                    const double                  coefficient_y,
                    const double                  coefficient_ydot) const
  {
    residual = 0.;
    if (jacobian != nullptr)
      *jacobian = 0.;
    for (const auto &block : block_list)
      {
        LocalAssembler local(residual,
                             jacobian,
                             coefficient_y,
                             coefficient_ydot,
                             block->equations,
                             block->variables,
                             y,
                             ydot);
        block->assemble(time, local);
      }
  }



  void
  Network::initialize(const double                  time,
                      const dealii::Vector<double> &y,
                      const dealii::Vector<double> &ydot)
  {
    for (auto &block : block_list)
      {
        std::vector<double> local_y, local_ydot;
        for (const unsigned int v : block->variables)
          {
            local_y.push_back(y[v]);
            local_ydot.push_back(ydot[v]);
          }
        block->initialize(time, local_y, local_ydot);
      }
  }



  void
  Network::set_steady(const bool steady)
  {
    for (auto &block : block_list)
      block->set_steady(steady);
  }



  bool
  Network::reference_iteration() const
  {
    for (const auto &block : block_list)
      if (block->switches())
        return true;
    return false;
  }



  void
  Network::post_solve(dealii::Vector<double> &y) const
  {
    for (const auto &block : block_list)
      block->post_solve(y);
  }
} // namespace kessel::lumped
