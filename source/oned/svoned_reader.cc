#include <deal.II/base/exceptions.h>

#include <kessel/base/text_file.h>
#include <kessel/oned/svoned_reader.h>

#include <algorithm>
#include <cctype>
#include <sstream>

namespace kessel::oned
{
  namespace
  {
    std::string
    upper(std::string s)
    {
      for (char &c : s)
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      return s;
    }

    std::vector<std::string>
    tokens(const std::string &line)
    {
      std::vector<std::string> result;
      std::string              token;
      for (const char c : line)
        if (c == ' ' || c == ',' || c == '\t' || c == '\r')
          {
            if (!token.empty())
              result.push_back(token);
            token.clear();
          }
        else
          token += c;
      if (!token.empty())
        result.push_back(token);
      return result;
    }
  } // namespace



  Model
  parse_svoned(const std::string &text, const std::string &source)
  {
    Model                                            model;
    std::istringstream                               in(text);
    std::string                                      line;
    unsigned int                                     line_number = 0;
    std::vector<std::string>                         t;
    std::string                                      open_table;
    std::vector<double>                              table_values;
    std::map<std::string, std::vector<unsigned int>> joint_lists;
    std::vector<std::pair<Joint, std::pair<std::string, std::string>>> joints;
    bool have_options = false;

    auto fail = [&](const std::string &message) {
      // After the last card (t cleared), checks across cards: no line.
      AssertThrow(false,
                  dealii::ExcMessage(
                    source +
                    (t.empty() ? std::string(": ") :
                                 ", line " + std::to_string(line_number) +
                                   " (" + t[0] + "): ") +
                    message));
    };
    auto number = [&](const std::size_t i) {
      double      x    = 0.;
      std::size_t used = 0;
      try
        {
          x = std::stod(t.at(i), &used);
        }
      catch (...)
        {
          used = 0;
        }
      if (used == 0 || used != t[i].size())
        fail("field " + std::to_string(i) + " '" +
             (i < t.size() ? t[i] : std::string()) + "' is not a number");
      return x;
    };
    auto integer = [&](const std::size_t i) {
      const double x = number(i);
      if (x < 0. || x != static_cast<long>(x))
        fail("field " + std::to_string(i) + " must be a non-negative integer");
      return static_cast<unsigned int>(x);
    };
    auto expect = [&](const std::size_t  n_min,
                      const std::size_t  n_max,
                      const std::string &form) {
      if (t.size() < n_min || t.size() > n_max)
        fail("expected '" + form + "' (" + std::to_string(t.size()) +
             " fields found)");
    };

    while (std::getline(in, line))
      {
        ++line_number;
        t = tokens(line);
        if (!open_table.empty())
          {
            if (t.empty() || upper(t[0]) == "ENDDATATABLE")
              {
                if (table_values.size() % 2 != 0)
                  fail("the data table '" + open_table +
                       "' needs pairs of time and value");
                auto &rows = model.tables[upper(open_table)];
                for (std::size_t i = 0; i < table_values.size(); i += 2)
                  rows.emplace_back(table_values[i], table_values[i + 1]);
                open_table.clear();
                table_values.clear();
                continue;
              }
            if (t[0][0] == '#')
              continue;
            for (std::size_t i = 0; i < t.size(); ++i)
              table_values.push_back(number(i));
            continue;
          }
        if (t.empty() || t[0][0] == '#')
          continue;
        const std::string card = upper(t[0]);
        if (card == "MODEL")
          {
            expect(2, 2, "MODEL name");
            model.name = t[1];
          }
        else if (card == "NODE")
          {
            expect(5, 5, "NODE name x y z");
            model.nodes[integer(1)] =
              dealii::Point<3>(number(2), number(3), number(4));
          }
        else if (card == "JOINT")
          {
            expect(5, 5, "JOINT name node inletList outletList");
            Joint j;
            j.name = t[1];
            j.node = integer(2);
            joints.push_back({j, {upper(t[3]), upper(t[4])}});
          }
        else if (card == "JOINTINLET" || card == "JOINTOUTLET")
          {
            if (t.size() < 3)
              fail("expected '" + card + " name n s1 ... sn'");
            const unsigned int        n = integer(2);
            std::vector<unsigned int> list;
            for (unsigned int i = 0; i < n; ++i)
              list.push_back(integer(3 + i));
            if (t.size() != 3 + n)
              fail("the list gives " + std::to_string(n) + " segments but " +
                   std::to_string(t.size() - 3) + " follow");
            joint_lists[upper(t[1])] = list;
          }
        else if (card == "SEGMENT")
          {
            expect(17,
                   17,
                   "SEGMENT name id length nEls inNode outNode Ain Aout Q0 "
                   "material lossType angle upstreamSeg branchSeg BCtype "
                   "datatable");
            Segment s;
            s.name             = t[1];
            s.id               = integer(2);
            s.length           = number(3);
            s.n_elements       = integer(4);
            s.inlet_node       = integer(5);
            s.outlet_node      = integer(6);
            s.area_in          = number(7);
            s.area_out         = number(8);
            s.initial_flow     = number(9);
            s.material         = upper(t[10]);
            s.loss             = t[11];
            s.upstream_segment = integer(13);
            s.outlet_condition = t[15];
            s.outlet_table     = upper(t[16]);
            if (s.length <= 0. || s.n_elements == 0 || s.area_in <= 0. ||
                s.area_out <= 0.)
              fail("segment '" + s.name +
                   "': length (cm), number of elements and areas (cm^2) "
                   "must be positive");
            if (s.loss != "NONE" && s.loss != "STENOSIS")
              model.warnings.push_back(source + ", line " +
                                       std::to_string(line_number) +
                                       ": loss type '" + s.loss +
                                       "' has no effect (as in svOneDSolver)");
            model.segments.push_back(s);
          }
        else if (card == "DATATABLE")
          {
            expect(3, 3, "DATATABLE name LIST");
            if (upper(t[2]) != "LIST")
              fail("only LIST data tables are supported");
            open_table = t[1];
          }
        else if (card == "SOLVEROPTIONS")
          {
            expect(10,
                   10,
                   "SOLVEROPTIONS dt stepsBetweenSaves maxSteps quadPoints "
                   "inletTable inletBC tol formulation stabilization");
            auto &o               = model.options;
            o.time_step           = number(1);
            o.steps_between_saves = integer(2);
            o.max_steps           = integer(3);
            o.quadrature_points   = integer(4);
            o.inlet_table         = upper(t[5]);
            o.inlet_condition     = upper(t[6]);
            o.tolerance           = number(7);
            o.stabilization       = integer(9) != 0;
            if (o.time_step <= 0. || o.steps_between_saves == 0)
              fail("dt (s) and stepsBetweenSaves must be positive");
            if (o.inlet_condition != "FLOW" &&
                o.inlet_condition != "PRESSURE_WAVE" &&
                o.inlet_condition != "PRESSURE")
              fail("the inlet condition must be FLOW or PRESSURE_WAVE, not '" +
                   o.inlet_condition + "'");
            if (integer(8) != 1)
              model.warnings.push_back(
                source + ": SOLVEROPTIONS formulation 0 (advective) is read "
                         "as Kessel's single formulation");
            have_options = true;
          }
        else if (card == "MATERIAL")
          {
            if (t.size() < 3)
              fail("expected 'MATERIAL name OLUFSEN|LINEAR ...'");
            Material m;
            m.name                = upper(t[1]);
            const std::string law = upper(t[2]);
            if (law == "OLUFSEN")
              {
                expect(10,
                       10,
                       "MATERIAL name OLUFSEN rho mu Pref exponent k1 "
                       "k2 k3");
                m.law = Material::Law::olufsen;
                m.k1  = number(7);
                m.k2  = number(8);
                m.k3  = number(9);
              }
            else if (law == "LINEAR")
              {
                expect(8, 8, "MATERIAL name LINEAR rho mu Pref exponent EHR");
                m.law       = Material::Law::linear;
                m.stiffness = number(7);
              }
            else
              fail("unknown material law '" + t[2] + "' (OLUFSEN or LINEAR)");
            m.density            = number(3);
            m.viscosity          = number(4);
            m.reference_pressure = number(5);
            m.profile_exponent   = number(6);
            if (m.density <= 0. || m.viscosity <= 0.)
              fail("density (g/cm^3) and viscosity (g/(cm s)) must be "
                   "positive");
            model.materials[m.name] = m;
          }
        else if (card == "OUTPUT")
          {
            expect(2, 3, "OUTPUT TEXT|VTK|BOTH [0|1]");
            model.output_format = upper(t[1]);
            if (model.output_format != "TEXT" && model.output_format != "VTK" &&
                model.output_format != "BOTH")
              fail("OUTPUT must be TEXT, VTK or BOTH");
          }
        else
          fail("unknown card '" + t[0] + "'");
      }
    t.clear();
    if (!open_table.empty())
      fail("the data table '" + open_table + "' has no ENDDATATABLE");
    if (!have_options)
      fail("SOLVEROPTIONS is missing");
    if (model.segments.empty())
      fail("the model has no SEGMENT");
    // References between cards, checked here so that the message names
    // the file.
    const auto has_table = [&](const std::string &name) {
      return model.tables.count(name) > 0;
    };
    if (!has_table(model.options.inlet_table))
      fail("the inlet data table '" + model.options.inlet_table +
           "' of SOLVEROPTIONS is not defined by a DATATABLE");
    for (const auto &s : model.segments)
      {
        if (!model.materials.count(s.material))
          fail("segment '" + s.name + "': the material '" + s.material +
               "' is not defined by a MATERIAL card");
        if (!model.nodes.empty())
          for (const unsigned int node : {s.inlet_node, s.outlet_node})
            if (!model.nodes.count(node))
              fail("segment '" + s.name + "': node " + std::to_string(node) +
                   " is not defined by a NODE card");
        if (s.outlet_condition != "NOBOUND" && s.outlet_condition != "NONE" &&
            !s.outlet_table.empty() && s.outlet_table != "NONE" &&
            !has_table(s.outlet_table))
          fail("segment '" + s.name + "': the data table '" + s.outlet_table +
               "' of its " + s.outlet_condition +
               " outlet is not defined by a DATATABLE");
      }
    for (const auto &s : model.segments)
      if (s.loss == "STENOSIS" && s.upstream_segment >= model.segments.size())
        fail("segment '" + s.name + "': upstreamSeg " +
             std::to_string(s.upstream_segment) + " is not a segment index");
    for (auto &[j, lists] : joints)
      {
        for (const auto &[name, target] :
             {std::make_pair(lists.first, &j.inlet_segments),
              std::make_pair(lists.second, &j.outlet_segments)})
          {
            const auto it = joint_lists.find(name);
            if (it == joint_lists.end())
              fail("joint '" + j.name + "' names the segment list '" + name +
                   "', which no JOINTINLET/JOINTOUTLET defines");
            for (const unsigned int s : it->second)
              if (s >= model.segments.size())
                fail("joint '" + j.name + "' names segment " +
                     std::to_string(s) + ", but there are only " +
                     std::to_string(model.segments.size()));
            *target = it->second;
          }
        model.joints.push_back(j);
      }
    return model;
  }



  Model
  read_svoned(const std::string &filename)
  {
    return parse_svoned(base::read_text_file(filename, "1D input file"),
                        filename);
  }
} // namespace kessel::oned
