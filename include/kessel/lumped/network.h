#ifndef KESSEL_LUMPED_NETWORK_H
#define KESSEL_LUMPED_NETWORK_H

#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <kessel/lumped/block.h>
#include <kessel/lumped/dae_system.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace kessel::lumped
{
  /**
   * A 0D network: blocks joined at connections. Every connection carries a
   * pressure and a flow unknown and must have exactly one upstream and one
   * downstream block; together with the blocks' equation counts this makes
   * the DAE square. finalize() numbers unknowns and equations and builds the
   * sparsity pattern of the Newton matrix once.
   */
  class Network : public DAESystem
  {
  public:
    /// Adds a connection and returns its index. @p name is used in
    /// messages ("outlet of vessel branch0_seg0").
    unsigned int
    add_connection(const std::string &name);

    /// Adds a block between the given connections; returns a reference to it.
    Block &
    add_block(std::unique_ptr<Block>           block,
              const std::vector<unsigned int> &inlets,
              const std::vector<unsigned int> &outlets);

    /// Numbers unknowns and equations, checks that every connection joins
    /// two blocks, and builds the sparsity pattern.
    void
    finalize();

    unsigned int
    n_unknowns() const override;

    unsigned int
    pressure_index(const unsigned int connection) const;

    unsigned int
    flow_index(const unsigned int connection) const;

    /**
     * Replaces the finalized network's block called @p name by @p block
     * (same name, connections and number of internal variables, which take
     * over its unknowns and equations): how a coupled solver puts its own
     * flow source where an input file has a FLOW table. Returns the new
     * block.
     */
    Block &
    replace_block(std::unique_ptr<Block> block);

    /// The block called @p name, or nullptr.
    const Block *
    find_block(const std::string &name) const;

    const std::vector<std::unique_ptr<Block>> &
    blocks() const;



    /**
     * Residual R(y, ydot, t) into @p residual (overwritten) and, if
     * @p jacobian is given, coefficient_y dR/dy + coefficient_ydot dR/dydot
     * into it (overwritten).
     */
    void
    assemble(const double                  time,
             const dealii::Vector<double> &y,
             const dealii::Vector<double> &ydot,
             dealii::Vector<double>       &residual,
             dealii::SparseMatrix<double> *jacobian,
             const double                  coefficient_y,
             const double                  coefficient_ydot) const override;

    /// Hands every block its local start values (Block::initialize).
    void
    initialize(const double                  time,
               const dealii::Vector<double> &y,
               const dealii::Vector<double> &ydot);

    /// Steady model (capacitors and inductors off, tables at their means).
    void
    set_steady(const bool steady);

    /// True if a block switches (Block::switches()).
    bool
    reference_iteration() const override;

    void
    post_solve(dealii::Vector<double> &y) const override;


  private:
    std::vector<std::string>            connection_names;
    std::vector<std::unique_ptr<Block>> block_list;
    std::map<std::string, unsigned int> block_by_name;
    unsigned int                        n_dofs = 0;
  };
} // namespace kessel::lumped

#endif
