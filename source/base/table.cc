#include <deal.II/base/exceptions.h>

#include <kessel/base/table.h>
#include <kessel/base/text_file.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace kessel::base
{
  namespace
  {
    std::vector<std::string>
    split(const std::string &line)
    {
      std::vector<std::string> fields;
      std::string              field;
      std::istringstream       in(line);
      while (std::getline(in, field, ','))
        fields.push_back(field);
      if (!line.empty() && line.back() == ',')
        fields.emplace_back();
      for (auto &f : fields)
        {
          while (!f.empty() && (f.back() == '\r' || f.back() == ' '))
            f.pop_back();
          while (!f.empty() && f.front() == ' ')
            f.erase(f.begin());
        }
      return fields;
    }
  } // namespace



  std::size_t
  Table::n_rows() const
  {
    return names.size();
  }



  const std::vector<double> &
  Table::column(const std::string &name) const
  {
    const auto it = columns.find(name);
    if (it == columns.end())
      {
        std::string list;
        for (const auto &c : column_order)
          list += (list.empty() ? "" : ", ") + c;
        AssertThrow(false,
                    dealii::ExcMessage("The table has no column '" + name +
                                       "' (it has: " + list + ")."));
      }
    return it->second;
  }



  Table
  Table::without_names(const std::vector<std::string> &skip) const
  {
    Table kept;
    kept.column_order = column_order;
    for (const auto &c : column_order)
      kept.columns[c];
    for (std::size_t i = 0; i < n_rows(); ++i)
      {
        if (std::find(skip.begin(), skip.end(), names[i]) != skip.end())
          continue;
        kept.names.push_back(names[i]);
        for (const auto &c : column_order)
          kept.columns[c].push_back(columns.at(c)[i]);
      }
    return kept;
  }



  Table
  Table::parse_csv(std::istream &in, const std::string &source)
  {
    Table       table;
    std::string line;
    AssertThrow(static_cast<bool>(std::getline(in, line)),
                dealii::ExcMessage(source + " is empty: a CSV table needs a "
                                            "header row."));
    const auto header   = split(line);
    int        name_col = -1;
    for (std::size_t c = 0; c < header.size(); ++c)
      if (header[c] == "name")
        name_col = static_cast<int>(c);
      else
        {
          table.column_order.push_back(header[c]);
          table.columns[header[c]];
        }
    std::size_t row = 1;
    while (std::getline(in, line))
      {
        ++row;
        if (line.empty() || line == "\r")
          continue;
        const auto fields = split(line);
        AssertThrow(fields.size() == header.size(),
                    dealii::ExcMessage(source + ", line " +
                                       std::to_string(row) + ": " +
                                       std::to_string(fields.size()) +
                                       " fields, but the header has " +
                                       std::to_string(header.size()) + "."));
        table.names.push_back(name_col >= 0 ? fields[name_col] : "");
        for (std::size_t c = 0; c < header.size(); ++c)
          {
            if (static_cast<int>(c) == name_col)
              continue;
            double value = std::numeric_limits<double>::quiet_NaN();
            if (!fields[c].empty())
              {
                std::size_t used = 0;
                try
                  {
                    value = std::stod(fields[c], &used);
                  }
                catch (...)
                  {
                    used = 0;
                  }
                AssertThrow(used == fields[c].size(),
                            dealii::ExcMessage(
                              source + ", line " + std::to_string(row) + ": '" +
                              fields[c] + "' in column '" + header[c] +
                              "' is not a number."));
              }
            table.columns[header[c]].push_back(value);
          }
      }
    return table;
  }



  Table
  Table::parse_pandas_json(const std::string &text, const std::string &source)
  {
    const auto root = parse_json(text, source);
    AssertThrow(root.is_object() && !root.empty(),
                dealii::ExcMessage(source + ": expected pandas JSON "
                                            "{column: {row: value}}."));
    Table       table;
    std::size_t n = 0;
    for (const auto &[column, rows] : root.items())
      {
        AssertThrow(rows.is_object(),
                    dealii::ExcMessage(source + ": column '" + column +
                                       "' is not an object of rows."));
        n = std::max(n, rows.size());
      }
    table.names.assign(n, "");
    for (const auto &[column, rows] : root.items())
      {
        std::vector<double> values(n, std::numeric_limits<double>::quiet_NaN());
        for (const auto &[key, value] : rows.items())
          {
            const std::size_t i = std::stoul(key);
            AssertThrow(i < n,
                        dealii::ExcMessage(source + ": row index " + key +
                                           " out of range."));
            if (column == "name")
              table.names[i] = value.get<std::string>();
            else if (value.is_number())
              values[i] = value.get<double>();
          }
        if (column != "name")
          {
            table.column_order.push_back(column);
            table.columns[column] = std::move(values);
          }
      }
    return table;
  }



  Table
  Table::read(const std::string &filename)
  {
    std::ifstream in(filename);
    AssertThrow(in,
                dealii::ExcMessage("Cannot open the table '" + filename +
                                   "'."));
    if (filename.size() >= 5 &&
        filename.compare(filename.size() - 5, 5, ".json") == 0)
      {
        return parse_pandas_json(read_text_file(filename, "table"), filename);
      }
    return parse_csv(in, filename);
  }



  std::vector<ColumnComparison>
  compare_tables(const Table                    &result,
                 const Table                    &reference,
                 const std::vector<std::string> &columns,
                 const double                    time_tolerance)
  {
    const auto &result_time    = result.column("time");
    const auto &reference_time = reference.column("time");

    // Result rows by name, in time order (tables are grouped by name).
    std::map<std::string, std::vector<std::size_t>> rows_by_name;
    for (std::size_t i = 0; i < result.n_rows(); ++i)
      rows_by_name[result.names[i]].push_back(i);

    // svZeroDSolver's extra cycles (use_cycle_to_cycle_error) restart the
    // time of its output at 0: such a reference's times are continued.
    std::vector<double>                              times(reference_time);
    std::map<std::string, std::pair<double, double>> last_and_offset;
    for (std::size_t r = 0; r < reference.n_rows(); ++r)
      {
        if (std::isnan(times[r]))
          continue;
        auto it = last_and_offset.find(reference.names[r]);
        if (it == last_and_offset.end())
          it = last_and_offset
                 .emplace(reference.names[r], std::make_pair(-1e300, 0.))
                 .first;
        auto &[last, offset] = it->second;
        if (times[r] + offset < last - time_tolerance)
          offset = last;
        times[r] += offset;
        last = times[r];
      }

    std::vector<std::size_t> partner(reference.n_rows());
    for (std::size_t r = 0; r < reference.n_rows(); ++r)
      {
        const auto it = rows_by_name.find(reference.names[r]);
        AssertThrow(it != rows_by_name.end(),
                    dealii::ExcMessage("The reference has rows for '" +
                                       reference.names[r] +
                                       "', but the result has none."));
        const auto  &rows = it->second;
        const double t    = times[r];
        if (std::isnan(t))
          {
            // Mean-only output has no time: match the (single) row by name.
            AssertThrow(rows.size() == 1,
                        dealii::ExcMessage("The reference row '" +
                                           reference.names[r] +
                                           "' has no time, but the result "
                                           "has several rows of that name."));
            partner[r] = rows[0];
            continue;
          }
        const auto pos =
          std::lower_bound(rows.begin(),
                           rows.end(),
                           t,
                           [&](const std::size_t i, const double x) {
                             return result_time[i] < x - time_tolerance;
                           });
        AssertThrow(pos != rows.end() &&
                      std::abs(result_time[*pos] - t) <= time_tolerance,
                    dealii::ExcMessage("The result has no row for '" +
                                       reference.names[r] +
                                       "' at t = " + std::to_string(t) +
                                       " s, which the reference has."));
        partner[r] = *pos;
      }

    std::vector<ColumnComparison> comparisons;
    for (const auto &name : columns)
      {
        const auto &a              = result.column(name);
        const auto &b              = reference.column(name);
        double      max_difference = 0., max_reference = 0., pointwise = 0.;
        for (std::size_t r = 0; r < reference.n_rows(); ++r)
          {
            const double d = std::abs(a[partner[r]] - b[r]);
            max_difference = std::max(max_difference, d);
            max_reference  = std::max(max_reference, std::abs(b[r]));
            pointwise      = std::max(pointwise, d / (1. + std::abs(b[r])));
          }
        ColumnComparison c;
        c.pointwise_error = pointwise;
        c.column          = name;
        c.n_compared      = reference.n_rows();
        c.relative_error =
          max_reference > 0. ? max_difference / max_reference : max_difference;
        comparisons.push_back(c);
      }
    return comparisons;
  }
} // namespace kessel::base
