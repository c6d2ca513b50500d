#include <deal.II/base/exceptions.h>

#include <kessel/base/atomic_file.h>
#include <kessel/oned/svoned_writer.h>

#include <iomanip>

namespace kessel::oned
{
  void
  write_svoned(const Model &model, const std::string &filename)
  {
    base::AtomicFile file(filename);
    std::ostream    &out = file.stream();
    out << std::setprecision(12);
    out << "# svOneDSolver input written by Kessel (CGS units)\n\n"
        << "MODEL " << model.name << "\n\n";
    for (const auto &[id, x] : model.nodes)
      out << "NODE " << id << ' ' << x[0] << ' ' << x[1] << ' ' << x[2] << '\n';
    out << '\n';
    auto ids = [&](const std::vector<unsigned int> &segments) {
      std::string s = std::to_string(segments.size());
      for (const unsigned int i : segments)
        s += ' ' + std::to_string(model.segments.at(i).id);
      return s;
    };
    for (const auto &j : model.joints)
      out << "JOINT " << j.name << ' ' << j.node << " IN_" << j.name << " OUT_"
          << j.name << '\n'
          << "JOINTINLET IN_" << j.name << ' ' << ids(j.inlet_segments) << '\n'
          << "JOINTOUTLET OUT_" << j.name << ' ' << ids(j.outlet_segments)
          << "\n\n";
    for (const auto &s : model.segments)
      AssertThrow(s.outlet_condition != "LPN",
                  dealii::ExcMessage(
                    "svOneDSolver's input cannot hold the LPN outlet of "
                    "segment '" +
                    s.name + "' (" + s.outlet_network + ")."));
    for (const auto &s : model.segments)
      out << "SEGMENT " << s.name << ' ' << s.id << ' ' << s.length << ' '
          << s.n_elements << ' ' << s.inlet_node << ' ' << s.outlet_node << ' '
          << s.area_in << ' ' << s.area_out << ' ' << s.initial_flow << ' '
          << s.material << ' ' << s.loss << " 0.0 " << s.upstream_segment
          << " 0 " << s.outlet_condition << ' '
          << (s.outlet_table.empty() ? "NONE" : s.outlet_table) << '\n';
    out << '\n';
    for (const auto &[name, rows] : model.tables)
      {
        out << "DATATABLE " << name << " LIST\n";
        for (const auto &[t, v] : rows)
          out << t << ' ' << v << '\n';
        out << "ENDDATATABLE\n\n";
      }
    for (const auto &[name, m] : model.materials)
      {
        AssertThrow(m.law != Material::Law::tube_law &&
                      m.law != Material::Law::membrane,
                    dealii::ExcMessage("svOneDSolver has no tube law (nor "
                                       "the membrane's): material '" +
                                       name + "' cannot be written."));
        out << "MATERIAL " << name << ' '
            << (m.law == Material::Law::olufsen ? "OLUFSEN " : "LINEAR ")
            << m.density << ' ' << m.viscosity << ' ' << m.reference_pressure
            << ' ' << m.profile_exponent << ' ';
        if (m.law == Material::Law::olufsen)
          out << m.k1 << ' ' << m.k2 << ' ' << m.k3 << '\n';
        else
          out << m.stiffness << '\n';
      }
    const SolverOptions &o = model.options;
    out << "\nSOLVEROPTIONS " << o.time_step << ' ' << o.steps_between_saves
        << ' ' << o.max_steps << ' ' << o.quadrature_points << ' '
        << o.inlet_table << ' ' << o.inlet_condition << ' ' << o.tolerance
        << " 1 " << (o.stabilization ? 1 : 0) << '\n'
        << "OUTPUT " << model.output_format << '\n';
    file.commit();
  }
} // namespace kessel::oned
