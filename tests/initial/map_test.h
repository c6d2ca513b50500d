// The 1D-to-3D map on a built-in model (Pfaller et al. 2021, Algorithm 1):
// a real 1D solution (the model's centreline network, steady inflow of
// 40 cm^3/s, RCR outlets, run until periodic) mapped onto a gmsh mesh by
// the 3D run's own code path (ThreeDRun with Initial condition = 1d, the
// map computed on rank 0 and distributed), then checked against things
// the map does not use:
// - every node is assigned and the map's layers are few (region growing
//   from seeds near the axis);
// - the distributed 3D solution holds the serially computed fields;
// - the pressure of every node against the 1D pressure at the centreline
//   point nearest to the node (a brute-force search over all branches, not
//   the map's assignment), relative to the 1D pressure drop;
// - the flux of the interpolated 3D velocity through discs normal to the
//   centreline at several stations (polar quadrature of the distributed
//   finite-element field) against the 1D flow there: within 2 %;
// - the capacitor pressures handed to the 3D outlets equal the 1D ones;
// - the Stokes projection of the mapped field (Projection = stokes,
//   NavierStokes::project_velocity): ||div u|| and its weak form (what the
//   discrete continuity equation tests) smaller, the caps' flows balance (sum
//   within 1e-6 of the inflow), the station fluxes still within 2 % of the 1D
//   flows, the outlet states, clock and pressure kept.
// The same output with 1 and 2 MPI ranks.
#ifndef KESSEL_TESTS_MAP_TEST_H
#define KESSEL_TESTS_MAP_TEST_H

#include <deal.II/base/mpi.h>

#include <kessel/apps/run.h>
#include <kessel/apps/threed_run.h>
#include <kessel/initial/oned_start.h>
#include <kessel/threed/section_probe.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

/// A station: a point on branch @p branch at the fraction @p at of its
/// length.
struct Station
{
  unsigned int branch;
  double       at;
};

inline void
check_map(const std::string          &model_section,
          const std::string          &outlets,
          const std::vector<Station> &stations)
{
  const MPI_Comm comm = MPI_COMM_WORLD;
  const bool     root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
  std::ofstream  sink;
  std::ostream  &out = root ? std::cout : sink;

  const std::string text = model_section + R"(
set Model = navier-stokes
set Output directory = results
subsection Reduced models
  set Time step    = 0.005
  set Element size = 0.1
end
subsection Navier-Stokes
  set Time step         = 0.01
  set Outlet conditions = )" +
                           outlets + R"(
  subsection Inflow
    set Face = inlet
    set File = )" KESSEL_SOURCE_DIR R"(/tests/initial/steady_inflow.flow
  end
  subsection Initial condition
    set Type = 1d
    set 1D periodicity tolerance = 1e-4
    set Projection = none
  end
end
)";
  dealii::ParameterHandler prm;
  kessel::apps::declare_parameters(prm);
  prm.parse_input_from_string(text);
  kessel::apps::ThreeDRun run;
  run.parse_parameters(prm, ".");

  std::ostringstream log;
  auto               simulation = run.make_simulation(comm, log);
  const auto         pc         = run.apply_initial_condition(*simulation, log);
  const auto        &mesh       = simulation->mesh.serial;
  const auto         centerline = run.initial_centerline(log, &mesh);

  // The map and the 1D state once more, serially (rank 0 computed them for
  // the solver; the serial result must be what the solver holds).
  auto options             = run.oned_start_options(mesh);
  options.output_directory = "serial";
  std::ostringstream oned_log;
  const auto         start =
    kessel::initial::compute_oned_start(mesh, centerline, options, oned_log);

  unsigned int unassigned = 0;
  for (const unsigned int g : start.map.point)
    unassigned += g >= start.map.n_points();
  out << "nodes " << mesh.points.size() << ", unassigned " << unassigned
      << ", layers " << start.map.n_layers << '\n';

  // The solver holds the serial map's fields (at every 97th node, a
  // sample: point location at mesh nodes is slow in deal.II 9.4), apart
  // from the velocity on the inlet cap, where the inflow profile rules.
  std::vector<dealii::Point<3>> sample;
  std::vector<std::size_t>      sampled;
  std::vector<bool>             on_inlet(mesh.points.size(), false);
  for (unsigned int f = 0; f < mesh.n_boundary_faces(); ++f)
    if (mesh.boundary_face_id[f] == simulation->inlet_id)
      for (unsigned int a = 0; a < mesh.vertices_per_face; ++a)
        on_inlet[mesh.boundary_faces[mesh.vertices_per_face * f + a]] = true;
  for (std::size_t j = 0; root && j < mesh.points.size(); j += 97)
    {
      sample.push_back(mesh.points[j]);
      sampled.push_back(j);
    }
  const auto values = simulation->solver->evaluate(sample);
  double     held = 0., scale = 0.;
  for (std::size_t k = 0; k < sampled.size(); ++k)
    for (unsigned int c = 0; c < 4; ++c)
      {
        if (c < 3 && on_inlet[sampled[k]])
          continue; // the inflow profile replaces the map there
        held =
          std::max(held, std::abs(values[k][c] - start.fields[sampled[k]][c]));
        scale = std::max(scale, std::abs(start.fields[sampled[k]][c]));
      }
  out << "the distributed solution holds the serial map's fields: "
      << (held <= 1e-10 * scale ? "yes" : "NO") << '\n';

  // Node pressures against the 1D pressure at the nearest centreline point.
  if (root)
    {
      double p_max = -1e300, p_min = 1e300, worst = 0.;
      for (const double p : start.state.pressure)
        {
          p_max = std::max(p_max, p);
          p_min = std::min(p_min, p);
        }
      for (std::size_t j = 0; j < mesh.points.size(); ++j)
        {
          unsigned int nearest = 0;
          double       d       = 1e300;
          for (unsigned int g = 0; g < start.map.n_points(); ++g)
            {
              const auto  &b = centerline.branches[start.map.branch_of[g]];
              const double e =
                mesh.points[j].distance(b.points[start.map.sample_of[g]]);
              if (e < d)
                {
                  d       = e;
                  nearest = g;
                }
            }
          worst = std::max(worst,
                           std::abs(start.fields[j][3] -
                                    start.state.pressure[nearest]));
        }
      out << std::fixed << std::setprecision(2) << "1D pressure drop "
          << p_max - p_min
          << " dyn/cm^2; largest node pressure minus the 1D pressure at the "
             "nearest centreline point: "
          << 100. * worst / (p_max - p_min) << " % of the drop\n";
    }

  // Flux through discs at the stations.
  std::vector<kessel::threed::Disc> discs;
  std::vector<unsigned int>         at;
  for (const auto &s : stations)
    {
      const auto  &b = centerline.branches[s.branch];
      unsigned int i = 0;
      while (i + 1 < b.points.size() && b.arc_length[i] < s.at * b.length())
        ++i;
      discs.push_back({b.points[i], b.tangent[i], 1.05 * b.radius[i]});
      at.push_back(start.map.point_offset[s.branch] + i);
    }
  const auto fluxes =
    kessel::threed::section_fluxes(*simulation->solver, discs);
  double largest = 0.;
  for (unsigned int k = 0; k < stations.size(); ++k)
    {
      const unsigned int g     = at[k];
      const double       q_1d  = start.state.flow[g];
      const double       error = (fluxes[k] - q_1d) / q_1d;
      largest                  = std::max(largest, std::abs(error));
      out << std::fixed << std::setprecision(2) << "branch "
          << centerline.branches[start.map.branch_of[g]].id << " at s = "
          << centerline.branches[start.map.branch_of[g]]
               .arc_length[start.map.sample_of[g]]
          << " cm: 1D flow " << q_1d << " cm^3/s, 3D flux " << fluxes[k]
          << ", difference " << 100. * error << " %\n";
    }
  out << "every station within 2 %: " << (largest <= 0.02 ? "yes" : "NO")
      << '\n';

  double pc_difference = 0.;
  for (const auto &[name, p] : pc)
    pc_difference =
      std::max(pc_difference,
               std::abs(p - start.capacitor_pressures.at(name)) / p);
  out << "capacitor pressures: " << pc.size() << " RCR outlets, largest "
      << "difference from the 1D outlets " << std::scientific
      << std::setprecision(1) << (pc_difference < 1e-12 ? 0. : pc_difference)
      << '\n';

  // The Stokes projection of the mapped field.
  auto      &solver = *simulation->solver;
  const auto states = [&]() {
    std::vector<double> x;
    for (const auto &[id, model] : simulation->outlets)
      for (const auto &[name, value] : model->states())
        x.push_back(value);
    return x;
  };
  const auto states_before = states();
  const auto r             = solver.project_velocity();
  out << "Stokes projection: converged " << (r.converged ? "yes" : "NO") << ", "
      << r.newton_iterations << " Newton iterations\n";
  double inflow = 0., sum_before = 0., sum_after = 0.;
  for (std::size_t k = 0; k < r.flows_after.size(); ++k)
    {
      inflow = std::max(inflow, std::abs(r.flows_before[k]));
      sum_before += r.flows_before[k];
      sum_after += r.flows_after[k];
    }
  out << std::fixed << std::setprecision(2)
      << "sum of the cap flows over the inflow: mapped "
      << 100. * sum_before / inflow << " %, projected within 1e-6: "
      << (std::abs(sum_after) <= 1e-6 * inflow ? "yes" : "NO") << '\n';
  for (std::size_t k = 0; k < r.flows_after.size(); ++k)
    out << "cap " << solver.cap_names()[k] << ": mapped flow "
        << r.flows_before[k] << " cm^3/s, projected " << r.flows_after[k]
        << '\n';
  const auto projected = kessel::threed::section_fluxes(solver, discs);
  largest              = 0.;
  for (unsigned int k = 0; k < stations.size(); ++k)
    {
      const double q_1d = start.state.flow[at[k]];
      largest = std::max(largest, std::abs(projected[k] - q_1d) / q_1d);
    }
  out << "projected: every station within 2 % of the 1D flow: "
      << (largest <= 0.02 ? "yes" : "NO") << ", largest " << 100. * largest
      << " %\n";
  const auto after = solver.evaluate(sample);
  double     kept  = 0.;
  for (std::size_t k = 0; k < sampled.size(); ++k)
    kept = std::max(kept, std::abs(after[k][3] - values[k][3]));
  out << "projected: pressure, outlet states and clock kept: "
      << (kept == 0. && states() == states_before && solver.time() == 0. &&
              solver.step() == 0 ?
            "yes" :
            "NO")
      << '\n';

  const auto ratio = [](const kessel::threed::VelocityNorms &n) {
    return n.divergence / n.gradient;
  };
  const auto weak = [](const kessel::threed::VelocityNorms &n) {
    return n.weak_divergence / n.gradient;
  };
  out << std::scientific << std::setprecision(1)
      << "||div u|| / ||grad u||: mapped " << ratio(r.before) << ", projected "
      << ratio(r.after) << "; weak (continuity's view): " << weak(r.before)
      << ", " << weak(r.after) << '\n'
      << "both smaller after: "
      << (ratio(r.after) < ratio(r.before) && weak(r.after) < weak(r.before) ?
            "yes" :
            "NO")
      << '\n';
}

#endif
