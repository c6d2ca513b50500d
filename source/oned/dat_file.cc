#include <deal.II/base/exceptions.h>

#include <kessel/oned/dat_file.h>

#include <fstream>
#include <sstream>

namespace kessel::oned
{
  std::vector<std::vector<double>>
  read_dat_file(const std::string &filename)
  {
    std::ifstream in(filename);
    AssertThrow(in,
                dealii::ExcMessage("Cannot open the 1D result file '" +
                                   filename + "'."));
    std::vector<std::vector<double>> rows;
    std::string                      line;
    while (std::getline(in, line))
      {
        std::istringstream  row(line);
        std::vector<double> values;
        double              x;
        while (row >> x)
          values.push_back(x);
        if (!values.empty())
          rows.push_back(values);
      }
    AssertThrow(!rows.empty(),
                dealii::ExcMessage("The 1D result file '" + filename +
                                   "' is empty."));
    return rows;
  }



  double
  last_saved_value(const std::string &filename, const bool outlet_node)
  {
    const auto rows = read_dat_file(filename);
    return (outlet_node ? rows.back() : rows.front()).back();
  }
} // namespace kessel::oned
