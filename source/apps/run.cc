#include <deal.II/base/exceptions.h>

#include <kessel/apps/lumped_run.h>
#include <kessel/apps/pipeline.h>
#include <kessel/apps/run.h>
#include <kessel/apps/threed_run.h>
#include <kessel/base/atomic_file.h>
#include <kessel/base/error_context.h>
#include <kessel/base/run_info.h>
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
} // namespace kessel::apps
