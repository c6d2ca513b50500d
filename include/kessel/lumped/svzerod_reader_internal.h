#ifndef KESSEL_LUMPED_SVZEROD_READER_INTERNAL_H
#define KESSEL_LUMPED_SVZEROD_READER_INTERNAL_H

#include <deal.II/base/exceptions.h>

#include <kessel/base/time_series.h>
#include <kessel/lumped/model.h>

#include <nlohmann/json.hpp>

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

/**
 * @file The reader of svZeroDSolver input files, shared by the files that
 * read its parts (svzerod_reader.cc: simulation parameters, vessels,
 * boundary conditions, junctions; svzerod_heart_reader.cc: valves,
 * chambers, closed-loop blocks, external coupling blocks). Not part of the
 * library's interface: use read_svzerod_json().
 */
namespace kessel::lumped::internal
{
  using json = nlohmann::json;

  /// Collects what the reader needs while it builds a model.
  class Reader
  {
  public:
    Reader(const std::string &source, Model &model)
      : source(source)
      , model(model)
    {}

    void
    read(const json &root);

  private:
    [[noreturn]] void
    fail(const std::string &message) const
    {
      AssertThrow(false, dealii::ExcMessage(source + ": " + message));
      std::abort();
    }

    void
    warn(const std::string &message)
    {
      model.warnings.push_back(source + ": " + message);
    }

    /// Warns about keys of @p object that are in neither list.
    void
    check_keys(const json                  &object,
               const std::string           &where,
               const std::set<std::string> &used,
               const std::set<std::string> &ignored);

    double
    number(const json                 &object,
           const std::string          &key,
           const std::string          &where,
           const std::optional<double> default_value = {}) const;

    base::TimeSeries
    table(const json &values, const std::string &key, const std::string &where);

    void
    read_simulation_parameters(const json &p);
    void
    read_vessels(const json &vessels);
    void
    read_boundary_conditions(const json &bcs);
    void
    read_junctions(const json &junctions);
    /// Records a connection; make_connections() joins them all.
    void
    connect(const std::string &upstream, const std::string &downstream);
    void
    make_connections();

    // svzerod_heart_reader.cc:

    /// Reads the closed-loop boundary conditions (ClosedLoopRCR,
    /// ClosedLoopCoronaryLeft/Right) and CORONARY_VAR_RES; false for other
    /// types. @p keys: the keys @p values may have.
    bool
    read_special_boundary(const std::string     &type,
                          const std::string     &name,
                          const json            &values,
                          const std::string     &where,
                          std::set<std::string> &keys);
    /// The ClosedLoopHeartAndPulmonary's parameters and period, read before
    /// the boundary conditions (the coronaries need iml and imr).
    void
    read_heart_parameters(const json &closed_loop_blocks);
    std::unique_ptr<Block>
    read_chamber_sphere(const std::string &name,
                        const json        &values,
                        const std::string &where);
    void
    read_coupling_blocks(const json &blocks);
    void
    read_closed_loop_blocks(const json &blocks);
    void
    read_valves(const json &valves);
    void
    read_chambers(const json &chambers);
    /// The cardiac period the chambers' activations use: the tables', the
    /// heart's, cardiac_period, or 1 s.
    double
    current_period() const;

    const std::string source;
    Model            &model;

    // Blocks in creation order with the connections they touch.
    struct PendingBlock
    {
      std::unique_ptr<Block>    block;
      std::vector<unsigned int> inlets, outlets;
    };
    std::vector<PendingBlock>                                  pending;
    std::map<std::string, std::size_t>                         pending_index;
    std::map<long, std::string>                                vessel_by_id;
    std::map<std::string, std::pair<std::string, std::string>> vessel_bcs;
    std::optional<std::pair<double, std::string>>              period;
    std::set<std::string>                                      warned_keys;
    /// Boundary conditions that return flow to the heart (svZeroDSolver's
    /// closed_loop_outlet), in input order.
    std::vector<std::string>                         closed_loop_bcs;
    std::vector<std::pair<std::string, std::string>> connections;
    /// bc_name -> bc_type.
    std::map<std::string, std::string> bc_types;
    /// The ClosedLoopHeartAndPulmonary block's parameters and period.
    std::optional<std::array<double, 27>> heart_parameters;
    double                                heart_period = -1.;
    /// The vessels are the first blocks.
    std::size_t n_vessels = 0;

    void
    add(std::unique_ptr<Block> block)
    {
      const std::string name = block->name();
      if (pending_index.count(name) != 0)
        fail("two blocks are called '" + name +
             "'; vessel, boundary condition, junction and valve names "
             "must be unique.");
      pending_index[name] = pending.size();
      pending.push_back({std::move(block), {}, {}});
    }
  };
} // namespace kessel::lumped::internal

#endif
