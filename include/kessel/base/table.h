#ifndef KESSEL_BASE_TABLE_H
#define KESSEL_BASE_TABLE_H

#include <istream>
#include <map>
#include <string>
#include <vector>

namespace kessel::base
{
  /**
   * A table of results as svZeroDSolver and Kessel write them: an optional
   * text column `name` and numeric columns (one of them usually `time`).
   * Read from CSV with a header row, or from pandas' JSON (orient
   * "columns": {"column": {"0": value, ...}}), the format of svZeroDSolver's
   * reference results.
   */
  struct Table
  {
    /// Row labels (the `name` column); empty strings if there is none.
    std::vector<std::string> names;
    /// Numeric columns by header name, each with one entry per row.
    std::map<std::string, std::vector<double>> columns;
    /// Header names of the numeric columns in file order.
    std::vector<std::string> column_order;

    std::size_t
    n_rows() const;

    /// The column @p name; throws with the list of columns if absent.
    const std::vector<double> &
    column(const std::string &name) const;

    /// A copy without the rows whose name is in @p names.
    Table
    without_names(const std::vector<std::string> &names) const;

    /// Reads .csv or .json (by extension).
    static Table
    read(const std::string &filename);

    static Table
    parse_csv(std::istream &in, const std::string &source);

    static Table
    parse_pandas_json(const std::string &text, const std::string &source);
  };



  /// The largest difference of one column between a result and a reference.
  struct ColumnComparison
  {
    std::string column;
    /// max_i |result_i - reference_i| / max_i |reference_i|.
    double relative_error = 0.;
    /// max_i |result_i - reference_i| / (1 + |reference_i|): svZeroDSolver's
    /// own test criterion (|d| <= tol + tol |reference| at every entry), with
    /// the reference in CGS units.
    double      pointwise_error = 0.;
    std::size_t n_compared      = 0;
  };

  /**
   * Compares @p columns of @p result with @p reference row by row, rows
   * matched by name and by time (within @p time_tolerance s), so that a
   * reference holding every k-th time of the result works. Every reference
   * row must find its partner; an unmatched row throws.
   */
  std::vector<ColumnComparison>
  compare_tables(const Table                    &result,
                 const Table                    &reference,
                 const std::vector<std::string> &columns,
                 const double                    time_tolerance);
} // namespace kessel::base

#endif
