// The kessel command: parses the command line and hands over to an app.
#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <kessel/apps/geometry.h>
#include <kessel/apps/lumped_run.h>
#include <kessel/apps/oned_run.h>
#include <kessel/apps/parameter_reference.h>
#include <kessel/apps/periodicity.h>
#include <kessel/apps/pipeline.h>
#include <kessel/apps/run.h>
#include <kessel/base/version.h>

#include <cctype>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace
{
  const char *usage =
    R"(Kessel: cardiovascular blood flow to its periodic state (CGS units).

Usage:
  kessel run IN.json [OUT.csv] [--until-periodic [TOL]] [--max-cycles N]
                                 run an svZeroDSolver input; write its CSV
                                 (to standard output without OUT.csv); with
                                 --until-periodic, cycle by cycle until every
                                 RCR outlet is within TOL (default 0.01) of
                                 its periodic state
  kessel run IN.json --output DIR [--until-periodic [TOL]] [--resume]
                                 the same with zerod.csv, outlets.csv and
                                 periodicity.csv in DIR; until periodic, a
                                 checkpoint after every cycle, and --resume
                                 continues from the newest
  kessel run MODEL.in [--until-periodic [TOL]] [--max-cycles N] [--output DIR]
                 [--vtu] [--resume]
                                 run an svOneDSolver 1D input: svOneDSolver's
                                 .dat files and outlets.csv (and VTU/PVD for
                                 ParaView) in DIR; until periodic, a
                                 checkpoint after every cycle, and --resume
                                 continues from the newest
  kessel run FILE.prm [--resume] run a Kessel parameter file; --resume: a 3D
                                 run (any number of ranks) or a 0D run until
                                 periodic continues from the newest
                                 checkpoint in its output directory
  kessel FILE.prm | FILE.json    the same as `kessel run FILE`
  kessel periodicity RESULTS.csv BC.json [--tolerance 0.01] [--output DIR]
                 [--plot] [--start T0]
                                 periodicity of outlet histories: cycle
                                 means, cyclic and asymptotic errors against
                                 each outlet's RCR limit cycle
  kessel mesh SURFACE.vtp|cylinder|bifurcation|aorta --output DIR
                 [--face-names FILE.mdl] [--edge-size H] [--cap-size-factor F]
                 [--parameters FILE.prm]
                                 tetrahedral mesh (gmsh) of a faced surface
                                 or a built-in model: DIR/mesh.vtu,
                                 mesh-surfaces/, mesh_summary.json
  kessel network CENTERLINE.vtp|cylinder|bifurcation|aorta --output DIR
                 [--caps SURFACE.vtp|mesh_summary.json] [--face-names F]
                 [--parameters FILE.prm]
                                 1D (svOneDSolver .in) and 0D (svZeroDSolver
                                 JSON) models of a centreline, outlets named
                                 after the nearest caps
  kessel pipeline FILE.prm [--initial-condition zero|steady|1d|compare]
                                 geometry -> mesh -> centreline -> 1D model
                                 -> periodic 1D -> 1D-to-3D map -> 3D run
                                 until periodic (for each initial condition
                                 with compare); report/ with convergence.csv,
                                 cycles.csv, stages.csv, summary.md, plots
  kessel map FILE.prm            the 1D initial condition alone: the
                                 periodic 1D solution mapped onto the mesh,
                                 written to <Output directory>/initial/
                                 (map.vtu with CenterlineId, BranchId,
                                 RadialCoordinate, SectionArea, Tangent,
                                 velocity, pressure)
  kessel --print-parameters [prm|markdown|json|units]
                                 every parameter with its default, allowed
                                 values and meaning (PRM, Markdown as in
                                 doc/parameters.md, or deal.II's JSON);
                                 units: list real-valued entries whose
                                 description names no unit
  kessel --help                  this text
  kessel --version               version and git revision
)";

  bool
  ends_with(const std::string &s, const std::string &suffix)
  {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
  }

  int
  dispatch(std::vector<std::string> args)
  {
    if (args.empty() || args[0] == "--help" || args[0] == "-h" ||
        args[0] == "help")
      {
        std::cout << usage;
        return args.empty() ? 1 : 0;
      }
    if (args[0] == "--version")
      {
        std::cout << "kessel " << KESSEL_VERSION << " (git "
                  << KESSEL_GIT_REVISION << ")\n";
        return 0;
      }
    if (args[0] == "--print-parameters")
      {
        dealii::ParameterHandler prm;
        kessel::apps::declare_parameters(prm);
        const std::string format = args.size() > 1 ? args[1] : "prm";
        if (format == "markdown")
          kessel::apps::print_parameters_markdown(prm, std::cout);
        else if (format == "json")
          prm.print_parameters(std::cout,
                               dealii::ParameterHandler::OutputStyle::JSON);
        else if (format == "units")
          {
            // Real-valued entries whose description names no unit.
            const auto missing = kessel::apps::entries_without_units(prm);
            for (const auto &m : missing)
              std::cout << m << '\n';
            return missing.empty() ? 0 : 1;
          }
        else if (format == "prm")
          prm.print_parameters(std::cout,
                               dealii::ParameterHandler::OutputStyle::PRM);
        else
          {
            std::cerr
              << "kessel --print-parameters [prm|markdown|json|units]\n";
            return 2;
          }
        return 0;
      }
    if (args[0] == "mesh")
      return kessel::apps::mesh_command(
        std::vector<std::string>(args.begin() + 1, args.end()), std::cout);
    if (args[0] == "network")
      return kessel::apps::network_command(
        std::vector<std::string>(args.begin() + 1, args.end()), std::cout);
    if (args[0] == "map")
      return kessel::apps::map_command(
        std::vector<std::string>(args.begin() + 1, args.end()), std::cout);
    if (args[0] == "pipeline")
      return kessel::apps::pipeline_command(
        std::vector<std::string>(args.begin() + 1, args.end()), std::cout);
    if (args[0] == "periodicity")
      return kessel::apps::periodicity_command(
        std::vector<std::string>(args.begin() + 1, args.end()), std::cout);
    if (ends_with(args[0], ".prm") || ends_with(args[0], ".json"))
      args.insert(args.begin(), "run");
    if (args[0] == "run")
      {
        // Options of 0D JSON runs.
        double                   tolerance  = 0.;
        unsigned int             max_cycles = 500;
        std::string              output_directory;
        bool                     write_vtu = false, resume = false;
        std::vector<std::string> files;
        for (std::size_t i = 1; i < args.size(); ++i)
          if (args[i] == "--until-periodic")
            {
              tolerance = 0.01;
              if (i + 1 < args.size() && !args[i + 1].empty() &&
                  (std::isdigit(args[i + 1][0]) || args[i + 1][0] == '.'))
                tolerance = std::stod(args[++i]);
            }
          else if (args[i] == "--max-cycles" && i + 1 < args.size())
            max_cycles = std::stoul(args[++i]);
          else if (args[i] == "--output" && i + 1 < args.size())
            output_directory = args[++i];
          else if (args[i] == "--vtu")
            write_vtu = true;
          else if (args[i] == "--resume")
            resume = true;
          else
            files.push_back(args[i]);
        if (files.empty() || files.size() > 2)
          {
            std::cerr << "kessel run: expected IN.json [OUT.csv] or "
                         "FILE.prm\n\n"
                      << usage;
            return 2;
          }
        if (resume && !ends_with(files[0], ".prm") &&
            !(tolerance > 0. && !output_directory.empty()))
          {
            std::cerr << "kessel run: --resume continues a run of a "
                         "parameter file (FILE.prm) or a 0D or 1D run until "
                         "periodic (IN.json|MODEL.in --until-periodic --output "
                         "DIR)\n";
            return 2;
          }
        if (ends_with(files[0], ".in"))
          {
            if (files.size() != 1)
              {
                std::cerr << "kessel run MODEL.in: results go to --output "
                             "DIR\n";
                return 2;
              }
            return kessel::apps::run_svoned(files[0],
                                            output_directory,
                                            tolerance,
                                            max_cycles,
                                            write_vtu,
                                            std::cout,
                                            resume);
          }
        if (ends_with(files[0], ".prm"))
          {
            if (files.size() != 1 || tolerance > 0.)
              {
                std::cerr << "kessel run FILE.prm takes no further "
                             "arguments (set them in the file)\n";
                return 2;
              }
            return kessel::apps::run_parameter_file(files[0],
                                                    std::cout,
                                                    resume);
          }
        return kessel::apps::run_svzerod(files[0],
                                         files.size() == 2 ? files[1] : "",
                                         std::cout,
                                         tolerance,
                                         max_cycles,
                                         output_directory,
                                         resume);
      }
    std::cerr << "kessel: unknown command '" << args[0] << "'\n\n" << usage;
    return 2;
  }
} // namespace

int
main(int argc, char **argv)
{
  try
    {
      // MPI start-up costs most of a second and the 0D solver does not need
      // it: initialise MPI only when started by an MPI launcher.
      std::optional<dealii::Utilities::MPI::MPI_InitFinalize> mpi;
      if (std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr ||
          std::getenv("PMI_SIZE") != nullptr)
        mpi.emplace(argc, argv, 1);
      dealii::deal_II_exceptions::disable_abort_on_exception();
      return dispatch(std::vector<std::string>(argv + 1, argv + argc));
    }
  catch (const dealii::ExceptionBase &e)
    {
      std::ostringstream message;
      e.print_info(message);
      std::string text = message.str();
      text.erase(0, text.find_first_not_of(' '));
      std::cerr << "Error: " << text << std::flush;
      return 1;
    }
  catch (const std::exception &e)
    {
      std::cerr << "Error: " << e.what() << std::endl;
      return 1;
    }
}
