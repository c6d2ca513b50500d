#include <deal.II/base/exceptions.h>

#include <kessel/apps/threed_history.h>

#include <algorithm>
#include <iomanip>

namespace kessel::apps
{
  ThreeDHistory::ThreeDHistory(const bool                      root,
                               const std::string              &directory,
                               const std::vector<std::string> &caps,
                               StateModels                     models)
    : caps(caps)
    , state_models(std::move(models))
    , columns(1 + 2 * caps.size())
  {
    if (!root)
      return;
    history.open(directory + "/outlets.csv");
    AssertThrow(history,
                dealii::ExcMessage("Cannot write " + directory +
                                   "/outlets.csv"));
    write_header(history);
    if (state_models.empty())
      return;
    states.open(directory + "/outlet_states.csv");
    states << "time";
    for (const auto &[name, model] : state_models)
      for (const auto &[state, value] : model())
        states << ',' << state << (name.empty() ? "" : "_" + name);
    states << '\n' << std::setprecision(12);
  }



  void
  ThreeDHistory::write_header(std::ostream &out) const
  {
    out << "time";
    for (const auto &name : caps)
      out << ",Q_" << name << ",p_" << name;
    out << '\n' << std::setprecision(12);
  }



  std::vector<double>
  ThreeDHistory::make_row(const double               time,
                          const std::vector<double> &q,
                          const std::vector<double> &p) const
  {
    std::vector<double> row = {time};
    for (unsigned int k = 0; k < q.size(); ++k)
      {
        row.push_back(q[k]);
        row.push_back(p[k]);
      }
    for (const auto &[name, model] : state_models)
      for (const auto &[state, value] : model())
        row.push_back(value);
    return row;
  }



  void
  ThreeDHistory::write(const std::vector<double> &row)
  {
    write_row(history, row, 0, columns);
    write_row(states, row, columns, row.size());
    written.push_back(row);
  }



  void
  ThreeDHistory::write_row(std::ofstream             &out,
                           const std::vector<double> &row,
                           const std::size_t          first,
                           std::size_t                last) const
  {
    if (!out.is_open())
      return;
    last = std::min(last, row.size());
    if (first > 0)
      out << row[0] << ',';
    for (std::size_t j = first; j < last; ++j)
      out << (j > first ? "," : "") << row[j];
    out << std::endl;
  }
} // namespace kessel::apps
