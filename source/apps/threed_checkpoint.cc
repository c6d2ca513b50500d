#include <deal.II/base/exceptions.h>

#include <kessel/apps/threed_checkpoint.h>
#include <kessel/apps/threed_run.h>
#include <kessel/base/checkpoint_file.h>
#include <kessel/base/mpi_session.h>
#include <kessel/coupling/lumped_network.h>

#include <cctype>
#include <fstream>
#include <sstream>

namespace kessel::apps
{
  std::string
  write_checkpoint(const std::string      &directory,
                   const ThreeDCheckpoint &checkpoint,
                   const unsigned int      keep)
  {
    return base::write_checkpoint_file(directory,
                                       checkpoint.solver.step,
                                       base::serialise(checkpoint),
                                       keep);
  }



  ThreeDCheckpoint
  read_latest_checkpoint(const std::string &directory,
                         std::string       &file,
                         std::string       &data,
                         std::ostream      &log)
  {
    ThreeDCheckpoint checkpoint;
    file = base::read_latest_checkpoint_file(
      directory,
      [&](const std::string &serialised) {
        base::deserialise(serialised, checkpoint);
        data = serialised;
      },
      log);
    return checkpoint;
  }
  std::ofstream
  open_step_log(const std::string &filename, const unsigned int last_step)
  {
    // The interrupted run's rows up to the checkpoint; its later rows are
    // written again.
    std::vector<std::string> kept;
    {
      std::ifstream in(filename);
      std::string   line;
      while (in && std::getline(in, line))
        if (!line.empty() && std::isdigit(line[0]) &&
            std::stoul(line.substr(0, line.find(','))) <= last_step)
          kept.push_back(line);
    }
    std::ofstream out(filename);
    AssertThrow(out, dealii::ExcMessage("Cannot write " + filename));
    out << "step,time,dt,substeps,newton_iterations,linear_iterations,"
           "retries,wall_s,mass_balance,wall_flow,wall_volume\n";
    for (const auto &line : kept)
      out << line << '\n';
    return out;
  }
} // namespace kessel::apps



namespace kessel::apps
{
  void
  ThreeDRun::declare_checkpoint_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Checkpoint");
    prm.declare_entry("Steps between checkpoints",
                      "0",
                      dealii::Patterns::Integer(0),
                      "Write checkpoint-<step>.bin into the output directory "
                      "every this many time steps (0: never); a run until "
                      "periodic also writes one at the end of every cardiac "
                      "cycle, and every run when it gets SIGTERM or SIGINT.");
    prm.declare_entry("Wall time between checkpoints",
                      "30",
                      dealii::Patterns::Double(0.),
                      "Also write a checkpoint whenever this much wall time "
                      "[min] has passed since the run started or wrote "
                      "its last one, so that a killed run loses at most "
                      "this much (0: never by time). Runs shorter than the "
                      "interval write none.");
    prm.declare_entry("Checkpoints kept",
                      "2",
                      dealii::Patterns::Integer(1),
                      "How many of the newest checkpoints stay on disk.");
    prm.declare_entry("Resume",
                      "false",
                      dealii::Patterns::Bool(),
                      "Continue from the newest readable checkpoint in the "
                      "output directory (the same as `kessel run FILE.prm "
                      "--resume`); any number of MPI ranks.");
    prm.leave_subsection();
  }



  void
  ThreeDRun::parse_checkpoint_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Checkpoint");
    checkpoint_every   = prm.get_integer("Steps between checkpoints");
    checkpoint_minutes = prm.get_double("Wall time between checkpoints");
    checkpoints_kept   = prm.get_integer("Checkpoints kept");
    resume             = resume || prm.get_bool("Resume");
    prm.leave_subsection();
  }



  ThreeDCheckpoint
  ThreeDRun::load_checkpoint(Simulation &simulation, std::ostream &log) const
  {
    const MPI_Comm comm = simulation.mesh.triangulation->get_communicator();
    // Rank 0 reads (and validates) the file; the others get its bytes.
    std::string      data, file;
    ThreeDCheckpoint checkpoint;
    base::on_root(comm, [&]() {
      checkpoint = read_latest_checkpoint(output_directory, file, data, log);
    });
    data = dealii::Utilities::MPI::broadcast(comm, data, 0);
    if (dealii::Utilities::MPI::this_mpi_process(comm) != 0)
      base::deserialise(data, checkpoint);
    simulation.solver->load_state(checkpoint.solver);
    const auto &faces = simulation.mesh.serial.faces;
    for (const auto &[id, model] : simulation.outlets)
      {
        const auto s = checkpoint.outlets.find(faces.at(id).name);
        AssertThrow(s != checkpoint.outlets.end(),
                    dealii::ExcMessage("Resume: the checkpoint has no state "
                                       "for the outlet '" +
                                       faces.at(id).name + "'."));
        std::istringstream in(s->second);
        model->load(in);
      }
    if (simulation.network)
      {
        const auto s = checkpoint.outlets.find(closed_loop_key);
        AssertThrow(s != checkpoint.outlets.end(),
                    dealii::ExcMessage("Resume: the checkpoint has no state "
                                       "of the closed loop's 0D network."));
        std::istringstream in(s->second);
        simulation.network->load(in);
      }
    log << "Resuming from " << file << ": step " << checkpoint.solver.step
        << ", t = " << checkpoint.solver.time << " s (written on "
        << checkpoint.n_ranks << " rank" << (checkpoint.n_ranks == 1 ? "" : "s")
        << ", resumed on " << dealii::Utilities::MPI::n_mpi_processes(comm)
        << ")\n";
    return checkpoint;
  }
} // namespace kessel::apps
