#include <kessel/lumped/output.h>

#include <charconv>
#include <string>

namespace kessel::lumped
{
  namespace
  {
    std::string
    format(const double x)
    {
      // %.16e, but several times faster than printf (output dominated the
      // run time of large networks).
      char       buffer[40];
      const auto end = std::to_chars(buffer,
                                     buffer + sizeof(buffer),
                                     x,
                                     std::chars_format::scientific,
                                     16)
                         .ptr;
      return std::string(buffer, end);
    }
  } // namespace



  void
  write_svzerod_csv(const Model   &model,
                    const Results &results,
                    std::ostream  &out)
  {
    const auto &p = model.parameters;
    const auto  n = results.times.size();
    // One output "row source": a name and the unknown indices of its columns.
    struct Row
    {
      std::string               name;
      std::vector<unsigned int> indices;
    };
    std::vector<Row> rows;
    if (p.output_variable_based)
      {
        out << "name,time,y" << (p.output_derivative ? ",ydot" : "") << '\n';
        for (const auto &[name, index] : model.named_unknowns())
          rows.push_back({name, {index}});
      }
    else
      {
        out << "name,time,flow_in,flow_out,pressure_in,pressure_out";
        if (p.output_derivative)
          out << ",d_flow_in,d_flow_out,d_pressure_in,d_pressure_out";
        out << '\n';
        const auto &net = model.network;
        for (const auto &v : model.vessels)
          rows.push_back({v.name,
                          {net.flow_index(v.inlet_connection),
                           net.flow_index(v.outlet_connection),
                           net.pressure_index(v.inlet_connection),
                           net.pressure_index(v.outlet_connection)}});
      }

    for (const auto &row : rows)
      {
        if (p.output_mean_only)
          {
            out << row.name << ',';
            for (const bool derivative : {false, true})
              {
                if (derivative && !p.output_derivative)
                  break;
                for (const unsigned int index : row.indices)
                  {
                    double mean = 0.;
                    for (std::size_t k = 0; k < n; ++k)
                      mean += derivative ? results.ydot[k][index] :
                                           results.y[k][index];
                    out << ',' << format(mean / n);
                  }
              }
            out << '\n';
            continue;
          }
        for (std::size_t k = 0; k < n; ++k)
          {
            out << row.name << ',' << format(results.times[k]);
            for (const unsigned int index : row.indices)
              out << ',' << format(results.y[k][index]);
            if (p.output_derivative)
              for (const unsigned int index : row.indices)
                out << ',' << format(results.ydot[k][index]);
            out << '\n';
          }
      }
  }



  void
  write_outlet_history(const Model   &model,
                       const Results &results,
                       std::ostream  &out)
  {
    out << "time";
    std::vector<const Model::Boundary *> outlets;
    for (const auto &b : model.boundaries)
      if (b.is_outlet)
        {
          outlets.push_back(&b);
          out << ",Q_" << b.name << ",p_" << b.name;
        }
    out << '\n';
    for (std::size_t k = 0; k < results.times.size(); ++k)
      {
        out << format(results.times[k]);
        for (const auto *b : outlets)
          out << ','
              << format(results.y[k][model.network.flow_index(b->connection)])
              << ','
              << format(
                   results.y[k][model.network.pressure_index(b->connection)]);
        out << '\n';
      }
  }
} // namespace kessel::lumped
