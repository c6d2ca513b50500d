#include <deal.II/base/timer.h>

#include <kessel/initial/oned_start.h>
#include <kessel/oned/simulation.h>

#include <filesystem>
#include <iomanip>

namespace kessel::initial
{
  std::vector<std::pair<std::string, dealii::Point<3>>>
  cap_centroids(const network::VolumeMesh &mesh)
  {
    std::vector<std::pair<std::string, dealii::Point<3>>> caps;
    for (const auto &[id, g] : network::compute_statistics(mesh).faces)
      if (mesh.faces.at(id).type == network::FaceType::cap)
        caps.emplace_back(mesh.faces.at(id).name, g.centroid);
    return caps;
  }



  OneDStart
  compute_oned_start(const network::VolumeMesh &mesh,
                     const network::Centerline &centerline,
                     const OneDStartOptions    &options,
                     std::ostream              &log)
  {
    OneDStart start;
    start.network = network::build_vessel_network(centerline,
                                                  cap_centroids(mesh),
                                                  options.network);
    const oned::Model model =
      start.network.oned_model(options.network, "oned_");
    std::filesystem::create_directories(options.output_directory);

    dealii::Timer    timer;
    oned::RunOptions run;
    run.until_periodic_tolerance = options.tolerance;
    run.maximum_cycles           = options.maximum_cycles;
    run.output_directory         = options.output_directory;
    run.checkpoints              = true;
    run.checkpoint_minutes       = options.checkpoint_minutes;
    run.resume                   = options.resume;
    log << "1D model: " << model.segments.size() << " segments from the "
        << "centreline, run until periodic (tolerance "
        << options.tolerance * 100. << " %)\n";
    const oned::RunSummary summary = oned::run(model, run, log);
    start.oned_seconds             = timer.wall_time();
    start.oned_cycles              = summary.n_cycles;
    start.oned_periodic =
      summary.periodicity != nullptr && summary.periodicity->converged;
    start.capacitor_pressures = summary.final_capacitor_pressures;
    start.outlet_states       = summary.final_outlet_states;
    if (summary.periodicity != nullptr)
      for (const auto &o : summary.periodicity->outlets)
        if (!o.cycles.empty())
          start.mean_outlet_flows[o.name] = o.cycles.back().mean_flow;

    timer.restart();
    start.map   = map_centerline(mesh, centerline);
    start.state = sample_oned_solution(centerline,
                                       start.network,
                                       summary.final_solution,
                                       start.map);
    if (options.segment_states)
      replace_segment_states(centerline,
                             start.network,
                             start.map,
                             options.segment_states(start.network),
                             start.state);
    start.fields      = mapped_fields(mesh, centerline, start.map, start.state);
    start.map_seconds = timer.wall_time();
    write_map(options.output_directory + "/map.vtu",
              mesh,
              centerline,
              start.map,
              start.fields);
    log << "1D-to-3D map: " << mesh.points.size() << " nodes, "
        << start.map.n_seeds << " seeds, " << start.map.n_layers << " layers, "
        << std::fixed << std::setprecision(3) << start.map_seconds
        << " s; written to " << options.output_directory << "/map.vtu\n"
        << std::defaultfloat;
    return start;
  }
} // namespace kessel::initial
