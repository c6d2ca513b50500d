#ifndef KESSEL_APPS_THREED_HISTORY_H
#define KESSEL_APPS_THREED_HISTORY_H

#include <kessel/coupling/outlet_model.h>

#include <fstream>
#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace kessel::apps
{
  /**
   * The outlet history of a 3D run, one row per sample: time, then Q
   * (cm^3/s) and p (dyn/cm^2) of every cap, then the internal states of the
   * outlet models that have any (capacitor pressures, dyn/cm^2). Rank 0
   * writes the first part to outlets.csv and the states to
   * outlet_states.csv, flushed per row so that `kessel periodicity` can
   * read a running simulation; every rank keeps the rows, which a
   * checkpoint stores so that a resumed run rebuilds its monitor from them.
   */
  class ThreeDHistory
  {
  public:
    /// The internal states of one outlet model (or of the 0D network of a
    /// closed loop), by name, at the current step.
    using States = std::function<std::vector<std::pair<std::string, double>>()>;
    /// The models with states, by cap name (a state's column is
    /// `<state>_<cap>`, or `<state>` for an empty name), in the order of
    /// the columns of outlet_states.csv.
    using StateModels = std::vector<std::pair<std::string, States>>;

    /// Opens the files in @p directory (on @p root only) and writes their
    /// headers; @p caps in the solver's order.
    ThreeDHistory(bool                            root,
                  const std::string              &directory,
                  const std::vector<std::string> &caps,
                  StateModels                     state_models);

    /// A row at @p time with cap flows @p q and pressures @p p, followed by
    /// the outlet models' current states.
    std::vector<double>
    make_row(double                     time,
             const std::vector<double> &q,
             const std::vector<double> &p) const;

    /// Writes @p row to both files (rank 0) and keeps it.
    void
    write(const std::vector<double> &row);

    /// Every row written so far.
    const std::vector<std::vector<double>> &
    rows() const
    {
      return written;
    }

    /// Time, Q and p of every cap: the columns of outlets.csv.
    std::size_t
    n_columns() const
    {
      return columns;
    }

    /// The header line of outlets.csv (and of any table in its layout).
    void
    write_header(std::ostream &out) const;

  private:
    void
    write_row(std::ofstream             &out,
              const std::vector<double> &row,
              std::size_t                first,
              std::size_t                last) const;

    const std::vector<std::string>   caps;
    const StateModels                state_models;
    const std::size_t                columns;
    std::ofstream                    history, states;
    std::vector<std::vector<double>> written;
  };
} // namespace kessel::apps

#endif
