#include <deal.II/base/exceptions.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_generator.h>

#include <kessel/coupling/linear_outlet.h>
#include <kessel/coupling/lumped_outlet.h>
#include <kessel/lumped/coronary.h>
#include <kessel/lumped/linear_network.h>
#include <kessel/lumped/svzerod_reader.h>
#include <kessel/oned/system.h>

#include <Sacado.hpp>

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace kessel::oned
{
  namespace
  {
    /// Pressure rows are divided by this (1 mmHg in dyn/cm^2) so that all
    /// rows have comparable magnitude.
    constexpr double pressure_scale = 1333.22;

    using Fad = Sacado::Fad::SFad<double, 8>;

    /// Shape data of a segment's elements (all of one length h).
    struct ElementData
    {
      double                     h = 0.;
      const std::vector<double> &phi0, &phi1, &weight; // per quadrature point
    };

    /**
     * The residual of one element for the local unknowns
     * y = (S_0, Q_0, S_1, Q_1), ydot likewise, rows ordered as y (mass and
     * momentum test functions of vertex 0, then vertex 1). S0 varies
     * linearly over the element from @p S0_left to @p S0_right.
     */
    template <typename Number>
    void
    element_residual(const Material    &m,
                     const ElementData &e,
                     const Segment     &segment,
                     const double       z_left,
                     const bool         stabilization,
                     const double       N,
                     const Number      *y,
                     const Number      *ydot,
                     Number            *r)
    {
      using std::abs;
      using std::sqrt;
      const double alpha = m.momentum_coefficient();
      const double nu    = m.viscosity / m.density;
      const double dphi0 = -1. / e.h, dphi1 = 1. / e.h;
      const Number S_z = (y[2] - y[0]) / e.h;
      const Number Q_z = (y[3] - y[1]) / e.h;
      for (unsigned int i = 0; i < 4; ++i)
        r[i] = 0.;
      for (unsigned int q = 0; q < e.weight.size(); ++q)
        {
          const double p0 = e.phi0[q], p1 = e.phi1[q], w = e.weight[q];
          const Number S    = p0 * y[0] + p1 * y[2];
          const Number Q    = p0 * y[1] + p1 * y[3];
          const Number Sdot = p0 * ydot[0] + p1 * ydot[2];
          const Number Qdot = p0 * ydot[1] + p1 * ydot[3];
          const double z    = z_left + p1 * e.h;
          const double S0   = segment.reference_area(z);
          const double S0_z = segment.reference_area_derivative(z);
          const Number P_S  = m.dpressure_dS(S, S0);
          const Number P_S0 = m.dpressure_dS0(S, S0);
          const Number u    = Q / S;
          const Number c2   = S / m.density * P_S;

          const Number r_S = Sdot + Q_z;
          const Number r_Q = Qdot + 2. * alpha * u * Q_z - alpha * u * u * S_z +
                             S / m.density * (P_S * S_z + P_S0 * S0_z) + N * u;
          Number tau = 0.;
          if (stabilization)
            {
              const Number lambda =
                abs(alpha * u) + sqrt(c2 + alpha * (alpha - 1.) * u * u);
              tau = e.h / (2. * lambda);
            }
          const Number supg_S = tau * r_Q;
          const Number supg_Q =
            tau * ((c2 - alpha * u * u) * r_S + 2. * alpha * u * r_Q);
          r[0] += w * (p0 * r_S + dphi0 * supg_S);
          r[1] += w * (p0 * r_Q + nu * dphi0 * Q_z + dphi0 * supg_Q);
          r[2] += w * (p1 * r_S + dphi1 * supg_S);
          r[3] += w * (p1 * r_Q + nu * dphi1 * Q_z + dphi1 * supg_Q);
        }
    }
  } // namespace



  unsigned int
  Model::segment_index(const unsigned int id) const
  {
    for (unsigned int s = 0; s < segments.size(); ++s)
      if (segments[s].id == id)
        return s;
    AssertThrow(false,
                dealii::ExcMessage("No segment has the id " +
                                   std::to_string(id) + "."));
    return 0;
  }



  namespace
  {
    /// The distal pressure from row @p first of an outlet table on: 0
    /// without a row, a constant with one (svOneDSolver), Pd(t) from the
    /// rows (t, Pd) with more (Kessel's reduced models of rcrt.dat tables).
    base::TimeSeries
    distal_pressure(const std::vector<std::pair<double, double>> &rows,
                    const std::size_t                             first,
                    const std::string                            &where)
    {
      if (rows.size() <= first)
        return base::TimeSeries(0.);
      if (rows.size() == first + 1)
        return base::TimeSeries(rows[first].second);
      std::vector<double> t, v;
      for (std::size_t i = first; i < rows.size(); ++i)
        {
          t.push_back(rows[i].first);
          v.push_back(rows[i].second);
        }
      return base::TimeSeries(t, v, where + " (Pd table)");
    }

    /// The outlet model of a segment's outlet condition and table.
    std::unique_ptr<coupling::OutletModel>
    make_outlet(const Segment                           &segment,
                const Model                             &model,
                std::optional<periodicity::OutletModel> &periodic)
    {
      const std::string &type = segment.outlet_condition;
      if (type == "LPN")
        {
          // A linear network, stepped exactly; its tables periodic with the
          // inlet table; at rest at the start.
          const auto  &inlet = model.tables.at(model.options.inlet_table);
          const double period =
            inlet.size() > 1 ? inlet.back().first - inlet.front().first : 0.;
          std::shared_ptr<lumped::Model> network =
            lumped::read_svzerod_json(segment.outlet_network);
          const std::string name =
            lumped::outlet_network_inlet(*network,
                                         segment.outlet_network_inlet,
                                         segment.outlet_network);
          if (!lumped::network_nonlinearity(network, name, period).empty())
            {
              // Valves, stenosis terms: the network's own 0D blocks; its
              // cycle by shooting.
              if (period > 0.)
                periodic = periodicity::OutletModel::make_nonlinear_network(
                  segment.outlet_network, name);
              return std::make_unique<coupling::LumpedOutlet>(
                lumped::read_svzerod_json(segment.outlet_network), name);
            }
          const auto system =
            lumped::read_linear_outlet_network(segment.outlet_network,
                                               segment.outlet_network_inlet,
                                               period);
          if (period > 0.)
            periodic = periodicity::OutletModel::make_network(system, period);
          return std::make_unique<coupling::LinearNetworkOutlet>(system);
        }
      const std::string where = "segment '" + segment.name + "' (" + type +
                                "; table '" + segment.outlet_table + "')";
      const auto it = model.tables.find(segment.outlet_table);
      AssertThrow(it != model.tables.end(),
                  dealii::ExcMessage(where + ": the data table is not "
                                             "defined."));
      const auto &rows  = it->second;
      auto        value = [&](const std::size_t i, const std::string &what) {
        AssertThrow(i < rows.size(),
                    dealii::ExcMessage(where + ": row " +
                                       std::to_string(i + 1) + " (" + what +
                                       ") is missing."));
        return rows[i].second;
      };
      auto series = [&]() {
        std::vector<double> t, v;
        for (const auto &[ti, vi] : rows)
          {
            t.push_back(ti);
            v.push_back(vi);
          }
        return t.size() == 1 ? base::TimeSeries(v[0]) :
                               base::TimeSeries(t, v, where);
      };
      if (type == "RESISTANCE")
        {
          const double R = value(0, "R in dyn s/cm^5");
          AssertThrow(R > 0., dealii::ExcMessage(where + ": R must be > 0."));
          return std::make_unique<coupling::ResistanceOutlet>(
            base::TimeSeries(R), distal_pressure(rows, 1, where));
        }
      if (type == "RCR")
        {
          lumped::RCRParameters p;
          p.proximal_resistance   = value(0, "Rp in dyn s/cm^5");
          p.capacitance           = value(1, "C in cm^5/dyn");
          p.distal_resistance     = value(2, "Rd in dyn s/cm^5");
          p.distal_pressure_table = distal_pressure(rows, 3, where);
          p.distal_pressure       = p.distal_pressure_table.value(0.);
          try
            {
              p.check(segment.name);
            }
          catch (const dealii::ExceptionBase &)
            {
              AssertThrow(false,
                          dealii::ExcMessage(where + ": Rp >= 0, C > 0 and "
                                                     "Rd > 0 are required."));
            }
          periodic = periodicity::OutletModel(p);
          // The capacitor starts discharged to the reference pressure of
          // the wall law (as in svOneDSolver).
          return std::make_unique<coupling::RCROutlet>(
            p, model.materials.at(segment.material).reference_pressure);
        }
      if (type == "PRESSURE")
        return std::make_unique<coupling::PressureOutlet>(series());
      if (type == "CORONARY")
        {
          // svOneDSolver's table: Ra1, Ra2, Ca, Cc, Rv1, P_v (times < 0),
          // then the periodic intramyocardial pressure (t, P_im).
          lumped::CoronaryBC::Parameters p;
          p.Ra  = value(0, "Ra1 in dyn s/cm^5");
          p.Ram = value(1, "Ra2 in dyn s/cm^5");
          p.Ca  = value(2, "Ca in cm^5/dyn");
          p.Cim = value(3, "Cc in cm^5/dyn");
          p.Rv  = value(4, "Rv1 in dyn s/cm^5");
          p.Pv  = value(5, "P_v in dyn/cm^2");
          std::vector<double> t, v;
          for (std::size_t i = 6; i < rows.size(); ++i)
            {
              t.push_back(rows[i].first);
              v.push_back(rows[i].second);
            }
          AssertThrow(!t.empty(),
                      dealii::ExcMessage(where + ": the intramyocardial "
                                                 "pressure rows are missing."));
          AssertThrow(p.Ra >= 0. && p.Ram >= 0. && p.Rv > 0. && p.Ca > 0. &&
                        p.Cim > 0.,
                      dealii::ExcMessage(where + ": Ra1, Ra2 >= 0, Rv1 > 0 and "
                                                 "Ca, Cc > 0 are required."));
          p.Pim = t.size() == 1 ? base::TimeSeries(v[0]) :
                                  base::TimeSeries(t, v, where);
          // Stepped exactly for a flow linear over the step, as in 3D; both
          // capacitors start at rest (at P_v).
          periodic          = periodicity::OutletModel::make_coronary(p);
          const auto system = periodic->linear_system();
          return std::make_unique<coupling::LinearNetworkOutlet>(system);
        }
      AssertThrow(false,
                  dealii::ExcMessage(where + ": the outlet condition '" + type +
                                     "' is not supported (Kessel's 1D solver "
                                     "knows RESISTANCE, RCR, PRESSURE, "
                                     "CORONARY, LPN)."));
      return nullptr;
    }
  } // namespace



  System::System(const Model &model)
    : network(model)
    , fe(1)
    , quadrature(std::max(2u, model.options.quadrature_points))
  {
    const auto &segments = model.segments;
    AssertThrow(!segments.empty(),
                dealii::ExcMessage("The 1D model has no segment."));
    // Meshes: n_elements equal cells along the line from the inlet node, of
    // the segment's length (the length card wins over node distances).
    for (const auto &s : segments)
      {
        auto       mesh = std::make_unique<SegmentMesh>();
        const auto m    = model.materials.find(s.material);
        AssertThrow(m != model.materials.end(),
                    dealii::ExcMessage("segment '" + s.name +
                                       "': the material '" + s.material +
                                       "' is not defined."));
        mesh->material = &m->second;
        AssertThrow(s.length > 0. && s.n_elements > 0 && s.area_in > 0. &&
                      s.area_out > 0.,
                    dealii::ExcMessage("segment '" + s.name +
                                       "': length, number of elements and "
                                       "areas must be positive."));
        dealii::Point<3> start, direction(0., 0., 1.);
        if (model.nodes.count(s.inlet_node) && model.nodes.count(s.outlet_node))
          {
            start               = model.nodes.at(s.inlet_node);
            const auto distance = model.nodes.at(s.outlet_node) - start;
            if (distance.norm() > 0.)
              direction = dealii::Point<3>(distance / distance.norm());
          }
        std::vector<dealii::Point<3>>    vertices;
        std::vector<dealii::CellData<1>> cells(s.n_elements);
        for (unsigned int k = 0; k <= s.n_elements; ++k)
          vertices.push_back(start + (s.length * k / s.n_elements) * direction);
        for (unsigned int k = 0; k < s.n_elements; ++k)
          cells[k].vertices = {k, k + 1};
        mesh->triangulation.create_triangulation(vertices,
                                                 cells,
                                                 dealii::SubCellData());
        {
          // Shape data from deal.II on the first element.
          dealii::FEValues<1, 3> fe_values(
            fe, quadrature, dealii::update_values | dealii::update_JxW_values);
          fe_values.reinit(mesh->triangulation.begin_active());
          mesh->h = s.length / s.n_elements;
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              mesh->phi0.push_back(fe_values.shape_value(0, q));
              mesh->phi1.push_back(fe_values.shape_value(1, q));
              mesh->weight.push_back(fe_values.JxW(q));
            }
        }
        mesh->offset = n_dofs;
        n_dofs += 2 * (s.n_elements + 1);
        meshes.push_back(std::move(mesh));
      }

    // The inlet is the first segment (svOneDSolver's convention; nodes only
    // place the segments in space, joints give the topology). The checks
    // below make sure that it is joined to nothing upstream.
    inlet               = 0;
    const auto &options = model.options;
    const auto  table   = model.tables.find(options.inlet_table);
    AssertThrow(table != model.tables.end(),
                dealii::ExcMessage("SOLVEROPTIONS: the inlet data table '" +
                                   options.inlet_table + "' is not defined."));
    {
      std::vector<double> t, v;
      for (const auto &[ti, vi] : table->second)
        {
          t.push_back(ti);
          v.push_back(vi);
        }
      inlet_table = t.size() == 1 ? base::TimeSeries(v[0]) :
                                    base::TimeSeries(t, v, "inlet table");
    }
    pressure_inlet = options.inlet_condition != "FLOW";

    // Which segment ends are joined; outlets.
    std::vector<int> in_joint(segments.size(), 0),
      out_joint(segments.size(), 0);
    for (const auto &j : model.joints)
      {
        AssertThrow(!j.inlet_segments.empty() && !j.outlet_segments.empty(),
                    dealii::ExcMessage("joint '" + j.name +
                                       "' needs inlet and outlet segments."));
        for (const unsigned int s : j.inlet_segments)
          ++out_joint[s];
        for (const unsigned int s : j.outlet_segments)
          ++in_joint[s];
      }
    for (unsigned int s = 0; s < segments.size(); ++s)
      {
        const auto &seg      = segments[s];
        const bool  has_bc   = seg.outlet_condition != "NOBOUND";
        const int   in_ends  = in_joint[s] + (s == inlet ? 1 : 0);
        const int   out_ends = out_joint[s] + (has_bc ? 1 : 0);
        AssertThrow(in_ends == 1,
                    dealii::ExcMessage(
                      "segment '" + seg.name +
                      "': its inlet must be the model "
                      "inlet or the outlet side of exactly one joint."));
        AssertThrow(out_ends == 1,
                    dealii::ExcMessage(
                      "segment '" + seg.name +
                      "': its outlet needs exactly "
                      "one of a boundary condition or a joint (it has " +
                      std::to_string(out_ends) + ")."));
        if (has_bc)
          {
            std::optional<periodicity::OutletModel> periodic;
            auto outlet_model = make_outlet(seg, model, periodic);
            outlet_list.push_back(
              {seg.name, s, std::move(outlet_model), periodic});
          }
      }

    // Rows replaced by conditions, and the exact matrix structure.
    replaced.assign(n_dofs, false);
    replaced[index(inlet, 0, 1)] = true;
    for (const auto &o : outlet_list)
      replaced[index(o.segment, n_nodes(o.segment) - 1, 1)] = true;
    for (const auto &j : model.joints)
      {
        for (const unsigned int s : j.inlet_segments)
          {
            const unsigned int i                  = s;
            replaced[index(i, n_nodes(i) - 1, 1)] = true;
          }
        for (const unsigned int s : j.outlet_segments)
          replaced[index(s, 0, 1)] = true;
      }

    matrix_structure.reinit(n_dofs, n_dofs);
    for (unsigned int s = 0; s < segments.size(); ++s)
      for (unsigned int k = 0; k + 1 < n_nodes(s); ++k)
        for (unsigned int a = 0; a < 4; ++a)
          {
            const unsigned int row = index(s, k + a / 2, a % 2);
            if (!replaced[row])
              for (unsigned int b = 0; b < 4; ++b)
                matrix_structure.add(row, index(s, k + b / 2, b % 2));
          }
    matrix_structure.add(index(inlet, 0, 1),
                         index(inlet, 0, pressure_inlet ? 0 : 1));
    for (const auto &o : outlet_list)
      {
        const unsigned int N = n_nodes(o.segment) - 1;
        matrix_structure.add(index(o.segment, N, 1), index(o.segment, N, 0));
        // A prescribed pressure does not depend on the flow.
        if (dynamic_cast<coupling::PressureOutlet *>(o.model.get()) == nullptr)
          matrix_structure.add(index(o.segment, N, 1), index(o.segment, N, 1));
      }
    for (const auto &j : model.joints)
      {
        // Ends at the joint: (row, S column, Q column); the first end's row
        // holds mass conservation, the others equal pressure.
        std::vector<std::pair<unsigned int, unsigned int>> ends;
        for (const unsigned int s : j.inlet_segments)
          {
            const unsigned int i = s;
            ends.emplace_back(index(i, n_nodes(i) - 1, 0),
                              index(i, n_nodes(i) - 1, 1));
          }
        for (const unsigned int s : j.outlet_segments)
          {
            const unsigned int i = s;
            ends.emplace_back(index(i, 0, 0), index(i, 0, 1));
          }
        for (const auto &e : ends)
          matrix_structure.add(ends[0].second, e.second);
        for (std::size_t e = 1; e < ends.size(); ++e)
          {
            matrix_structure.add(ends[e].second, ends[e].first);
            matrix_structure.add(ends[e].second, ends[0].first);
            if (model.total_pressure_junctions)
              {
                matrix_structure.add(ends[e].second, ends[e].second);
                matrix_structure.add(ends[e].second, ends[0].second);
              }
          }
      }
    finalize_structure();
  }



  unsigned int
  System::n_unknowns() const
  {
    return n_dofs;
  }



  unsigned int
  System::index(const unsigned int s,
                const unsigned int k,
                const unsigned int c) const
  {
    return meshes[s]->offset + 2 * k + c;
  }



  unsigned int
  System::n_nodes(const unsigned int segment) const
  {
    return network.segments[segment].n_elements + 1;
  }



  double
  System::reference_area(const unsigned int s, const unsigned int k) const
  {
    return network.segments[s].reference_area(network.segments[s].length * k /
                                              network.segments[s].n_elements);
  }



  double
  System::pressure(const dealii::Vector<double> &y,
                   const unsigned int            s,
                   const unsigned int            k) const
  {
    return meshes[s]->material->pressure(y[index(s, k, 0)],
                                         reference_area(s, k));
  }



  const std::vector<System::Outlet> &
  System::outlets() const
  {
    return outlet_list;
  }



  const Model &
  System::model() const
  {
    return network;
  }



  const dealii::Triangulation<1, 3> &
  System::triangulation(const unsigned int s) const
  {
    return meshes[s]->triangulation;
  }



  unsigned int
  System::inlet_segment() const
  {
    return inlet;
  }



  lumped::State
  System::initial_state() const
  {
    lumped::State state;
    state.y.reinit(n_dofs);
    state.ydot.reinit(n_dofs);
    for (unsigned int s = 0; s < network.segments.size(); ++s)
      for (unsigned int k = 0; k < n_nodes(s); ++k)
        {
          state.y[index(s, k, 0)] = reference_area(s, k);
          // svOneDSolver: no flow at first; the inlet condition drives it.
          state.y[index(s, k, 1)] = 0.;
        }
    return state;
  }



  void
  System::begin_step(const lumped::StepInfo &info)
  {
    step = info;
    for (auto &o : outlet_list)
      o.model->begin_step(
        info.time,
        info.dt,
        step.old_state->y[index(o.segment, n_nodes(o.segment) - 1, 1)]);
  }



  void
  System::end_step(const lumped::State &new_state, const double)
  {
    for (auto &o : outlet_list)
      {
        const unsigned int N = n_nodes(o.segment) - 1;
        o.model->commit(new_state.y[index(o.segment, N, 1)]);
      }
    for (unsigned int s = 0; s < network.segments.size(); ++s)
      for (unsigned int k = 0; k < n_nodes(s); ++k)
        {
          const double S = new_state.y[index(s, k, 0)];
          AssertThrow(S > 0. && std::isfinite(S) &&
                        std::isfinite(new_state.y[index(s, k, 1)]),
                      dealii::ExcMessage(
                        "The 1D solution broke down in segment '" +
                        network.segments[s].name + "' at node " +
                        std::to_string(k) +
                        ", t = " + std::to_string(step.time + step.dt) +
                        " s: area " + std::to_string(S) +
                        " cm^2 (negative area or not a number). Reduce the "
                        "time step or check the wall stiffness and boundary "
                        "conditions."));
        }
  }



  double
  System::end_value(const dealii::Vector<double> &y_af,
                    const unsigned int            i) const
  {
    const double y_n = step.old_state->y[i];
    return y_n + (y_af[i] - y_n) / step.alpha_f;
  }



  void
  System::assemble(const double                  time,
                   const dealii::Vector<double> &y,
                   const dealii::Vector<double> &ydot,
                   dealii::Vector<double>       &residual,
                   dealii::SparseMatrix<double> *jacobian,
                   const double                  coefficient_y,
                   const double                  coefficient_ydot) const
  {
    (void)time;
    residual = 0.;
    if (jacobian != nullptr)
      *jacobian = 0.;
    const bool stabilization = network.options.stabilization;

    // Segment interiors (Galerkin + SUPG), residual in double, Jacobian by
    // automatic differentiation only when asked for.
    for (unsigned int s = 0; s < network.segments.size(); ++s)
      {
        const auto  &mesh = *meshes[s];
        ElementData  element{mesh.h, mesh.phi0, mesh.phi1, mesh.weight};
        const auto  &segment  = network.segments[s];
        const auto  &material = *mesh.material;
        const double N        = viscous_loss(s, y);
        for (unsigned int k = 0; k + 1 < n_nodes(s); ++k)
          {
            unsigned int dofs[4];
            for (unsigned int a = 0; a < 4; ++a)
              dofs[a] = index(s, k + a / 2, a % 2);
            const double z_left = k * mesh.h;
            // The residual alone in double (simplified Newton's cheap
            // iterations); with the Jacobian, forward AD with 8 directions:
            // the local y (0-3) and ydot (4-7).
            auto evaluate = [&](auto number) {
              using Number = decltype(number);
              Number yl[4], ydl[4], r[4];
              for (unsigned int a = 0; a < 4; ++a)
                {
                  yl[a]  = y[dofs[a]];
                  ydl[a] = ydot[dofs[a]];
                  if constexpr (std::is_same_v<Number, Fad>)
                    {
                      yl[a].diff(a, 8);
                      ydl[a].diff(4 + a, 8);
                    }
                }
              element_residual(material,
                               element,
                               segment,
                               z_left,
                               stabilization,
                               N,
                               yl,
                               ydl,
                               r);
              for (unsigned int a = 0; a < 4; ++a)
                {
                  if (replaced[dofs[a]])
                    continue;
                  if constexpr (std::is_same_v<Number, Fad>)
                    {
                      residual[dofs[a]] += r[a].val();
                      for (unsigned int b = 0; b < 4; ++b)
                        jacobian->add(dofs[a],
                                      dofs[b],
                                      coefficient_y * r[a].dx(b) +
                                        coefficient_ydot * r[a].dx(4 + b));
                    }
                  else
                    residual[dofs[a]] += r[a];
                }
            };
            if (jacobian == nullptr)
              evaluate(0.);
            else
              evaluate(Fad(0.));
          }
      }

    // Conditions at t_{n+1}: y_{n+1} = y_n + (y_af - y_n)/alpha_f, so their
    // derivative with respect to the Newton unknown is c_y / alpha_f.
    const double c_end = coefficient_y / step.alpha_f;
    const double t_end = step.time + step.dt;
    auto         add_jacobian =
      [&](const unsigned int row, const unsigned int col, const double value) {
        if (jacobian != nullptr)
          jacobian->add(row, col, c_end * value);
      };
    auto pressure_end =
      [&](const unsigned int s, const unsigned int k, double &dP_dS) {
        const double S  = end_value(y, index(s, k, 0));
        const double S0 = reference_area(s, k);
        dP_dS           = meshes[s]->material->dpressure_dS(S, S0);
        return meshes[s]->material->pressure(S, S0);
      };

    {
      const unsigned int row = index(inlet, 0, 1);
      if (pressure_inlet)
        {
          double       dP_dS;
          const double P = pressure_end(inlet, 0, dP_dS);
          residual[row]  = (P - inlet_table.value(t_end)) / pressure_scale;
          add_jacobian(row, index(inlet, 0, 0), dP_dS / pressure_scale);
        }
      else
        {
          residual[row] = end_value(y, row) - inlet_table.value(t_end);
          add_jacobian(row, row, 1.);
        }
    }

    for (const auto &o : outlet_list)
      {
        const unsigned int N   = n_nodes(o.segment) - 1;
        const unsigned int row = index(o.segment, N, 1);
        double             dP_dS;
        const double       P = pressure_end(o.segment, N, dP_dS);
        const double       Q = end_value(y, row);
        residual[row]        = (P - o.model->pressure(Q)) / pressure_scale;
        add_jacobian(row, index(o.segment, N, 0), dP_dS / pressure_scale);
        if (matrix_structure.exists(row, row))
          add_jacobian(row, row, -o.model->dpressure_dflow(Q) / pressure_scale);
      }

    for (const auto &j : network.joints)
      {
        // Ends: (segment, node, sign of its flow into the joint).
        std::vector<std::tuple<unsigned int, unsigned int, double>> ends;
        for (const unsigned int id : j.inlet_segments)
          {
            const unsigned int s = id;
            ends.emplace_back(s, n_nodes(s) - 1, 1.);
          }
        for (const unsigned int id : j.outlet_segments)
          ends.emplace_back(id, 0, -1.);
        const auto [s0, k0, sign0]  = ends[0];
        const unsigned int mass_row = index(s0, k0, 1);
        residual[mass_row]          = 0.;
        for (const auto &[s, k, sign] : ends)
          {
            residual[mass_row] += sign * end_value(y, index(s, k, 1));
            add_jacobian(mass_row, index(s, k, 1), sign);
          }
        // Static pressure, or with total_pressure_junctions the total
        // pressure P + rho Q^2 / (2 S^2), with its derivatives.
        auto junction_pressure = [&](const unsigned int s,
                                     const unsigned int k,
                                     double            &dS,
                                     double            &dQ) {
          double P = pressure_end(s, k, dS);
          dQ       = 0.;
          if (network.total_pressure_junctions)
            {
              const double rho = meshes[s]->material->density;
              const double S   = end_value(y, index(s, k, 0));
              const double Q   = end_value(y, index(s, k, 1));
              P += 0.5 * rho * Q * Q / (S * S);
              dS -= rho * Q * Q / (S * S * S);
              dQ = rho * Q / (S * S);
            }
          return P;
        };
        double       dS0, dQ0;
        const double P0 = junction_pressure(s0, k0, dS0, dQ0);
        for (std::size_t e = 1; e < ends.size(); ++e)
          {
            const auto [s, k, sign] = ends[e];
            (void)sign;
            const unsigned int row = index(s, k, 1);
            double             dS, dQ;
            const double       P = junction_pressure(s, k, dS, dQ);
            residual[row]        = (P - P0) / pressure_scale;
            add_jacobian(row, index(s, k, 0), dS / pressure_scale);
            add_jacobian(row, index(s0, k0, 0), -dS0 / pressure_scale);
            if (network.total_pressure_junctions)
              {
                add_jacobian(row, index(s, k, 1), dQ / pressure_scale);
                add_jacobian(row, index(s0, k0, 1), -dQ0 / pressure_scale);
              }
          }
      }
  }
} // namespace kessel::oned



namespace kessel::oned
{
  double
  System::viscous_loss(const unsigned int            s,
                       const dealii::Vector<double> &y) const
  {
    const auto  &segment  = network.segments[s];
    const auto  &material = *meshes[s]->material;
    const double N        = material.viscous_loss();
    if (segment.loss != "STENOSIS")
      return N;
    // svOneDSolver's stenosis model (after Young & Tsai): one loss for the
    // whole segment from its first node (1) and the last node of the
    // upstream segment (0); it replaces Poiseuille friction where larger.
    const unsigned int up = segment.upstream_segment;
    const double       S0 = y[index(up, n_nodes(up) - 1, 0)];
    const double       Q0 = y[index(up, n_nodes(up) - 1, 1)];
    const double       S1 = y[index(s, 0, 0)];
    const double       Q1 = y[index(s, 0, 1)];
    if (Q0 < 1e-6 || Q1 < 1e-6)
      return N;
    const double a = S1 / S0, q = Q1 / Q0, Kt = 1.52;
    const double D0 = std::sqrt(4. * S0 / M_PI), D1 = std::sqrt(4. * S1 / M_PI);
    const double La          = 0.83 * segment.length + 1.64 * D1;
    const double Kv          = 32. * La / D0 / (a * a);
    const auto  &up_material = *meshes[up]->material;
    const double Re0 =
      D0 * Q0 / (S0 * up_material.viscosity / up_material.density);
    const double K = 2. * (Kv / Re0 + Kt / 2. * (1. / a - 1.) * (1. / a - 1.)) *
                     a * a / (q * q);
    return std::max(N, K * Q1 / (2. * segment.length));
  }
} // namespace kessel::oned
