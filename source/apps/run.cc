#include <deal.II/base/exceptions.h>

#include <kessel/apps/commands.h>
#include <kessel/apps/convert.h>
#include <kessel/apps/lumped_run.h>
#include <kessel/apps/oned_run.h>
#include <kessel/apps/pipeline.h>
#include <kessel/apps/run.h>
#include <kessel/apps/threed_run.h>
#include <kessel/base/atomic_file.h>
#include <kessel/base/error_context.h>
#include <kessel/base/run_info.h>
#include <kessel/base/text_file.h>
#include <kessel/network/builtin_models.h>
#include <kessel/network/mesher.h>
#include <kessel/network/vessel_network.h>

#include <filesystem>

namespace kessel::apps
{
  void
  declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.declare_entry("Model",
                      "lumped",
                      dealii::Patterns::Selection("lumped|navier-stokes"),
                      "Which fidelity to run: lumped (0D network) or "
                      "navier-stokes (3D, subsection Navier-Stokes).");
    prm.declare_entry("Output directory",
                      "results",
                      dealii::Patterns::FileName(
                        dealii::Patterns::FileName::output),
                      "Where results are written, relative to the parameter "
                      "file's directory (`kessel run` with a .prm); created if "
                      "missing.");
    LumpedRun::declare_parameters(prm);
    ThreeDRun::declare_parameters(prm);
    declare_pipeline_parameters(prm);
    // Geometry and reduced models (read by `kessel mesh` and `kessel
    // network --parameters`).
    network::BuiltinGeometry::declare_parameters(prm);
    network::MeshingOptions::declare_parameters(prm);
    network::NetworkParameters::declare_parameters(prm);
  }



  void
  read_parameter_file(const std::string        &filename,
                      dealii::ParameterHandler &prm)
  {
    AssertThrow(std::filesystem::exists(filename),
                dealii::ExcMessage("The parameter file '" + filename +
                                   "' does not exist."));
    declare_parameters(prm);
    prm.parse_input(filename);
  }



  int
  run_parameter_file(const std::string &filename,
                     std::ostream      &log,
                     const bool         resume)
  {
    return base::in_context_of(filename, [&]() {
      dealii::ParameterHandler prm;
      read_parameter_file(filename, prm);

      const std::string directory = base::directory_of(filename);
      if (prm.get("Model") == "navier-stokes")
        {
          ThreeDRun run;
          run.parse_parameters(prm, directory);
          run.parameter_file  = filename;
          run.used_parameters = base::parameter_text(prm);
          run.resume          = run.resume || resume;
          return run.run(log);
        }
      LumpedRun run;
      run.parse_parameters(prm, directory);
      run.parameter_file  = filename;
      run.used_parameters = base::parameter_text(prm);
      run.resume          = resume;
      return run.run(log);
    });
  }



  using base::ends_with;



  int
  run_command(const std::vector<std::string> &arguments, std::ostream &log)
  {
    const Arguments a    = parse_arguments(arguments, "run");
    const auto      fail = [](const std::string &message) {
      AssertThrow(false,
                  dealii::ExcMessage(message + " (kessel run --help lists "
                                                    "the forms)."));
    };
    const auto &files = a.positional;
    if (files.empty() || files.size() > 2)
      fail("kessel run: expected IN.json [OUT.csv], MODEL.in, FILE.prm or "
           "solver.xml");
    const double tolerance =
      a.has("--until-periodic") ? a.number("--until-periodic", 0.01) : 0.;
    const unsigned int max_cycles =
      static_cast<unsigned int>(a.number("--max-cycles", 500));
    const std::string  output_directory = a.get("--output");
    const bool         resume           = a.has("--resume");
    const std::string &input            = files[0];
    const bool         parameter_file   = ends_with(input, ".prm");
    const bool         xml              = ends_with(input, ".xml");
    const double checkpoint_minutes     = a.number("--checkpoint-minutes", 30.);
    if (resume && !parameter_file && !xml && output_directory.empty())
      fail("kessel run: --resume continues a run of a parameter file "
           "(FILE.prm, solver.xml) or a 0D or 1D run into a directory "
           "(IN.json|MODEL.in --output DIR)");
    if (ends_with(input, ".in"))
      {
        if (files.size() != 1)
          fail("kessel run MODEL.in: results go to --output DIR");
        return run_svoned(input,
                          output_directory,
                          tolerance,
                          max_cycles,
                          a.has("--vtu"),
                          log,
                          resume,
                          checkpoint_minutes);
      }
    if (parameter_file || xml)
      {
        if (files.size() != 1 || tolerance > 0. || !output_directory.empty())
          fail("kessel run " + input +
               " takes no further arguments but --resume (set them in the "
               "file)");
        return xml ? run_svmultiphysics(input, log, resume) :
                     run_parameter_file(input, log, resume);
      }
    return run_svzerod(input,
                       files.size() == 2 ? files[1] : "",
                       log,
                       tolerance,
                       max_cycles,
                       output_directory,
                       resume,
                       checkpoint_minutes);
  }
} // namespace kessel::apps
