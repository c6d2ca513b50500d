#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <kessel/apps/commands.h>
#include <kessel/apps/convert.h>
#include <kessel/apps/geometry.h>
#include <kessel/apps/periodicity.h>
#include <kessel/apps/pipeline.h>
#include <kessel/apps/run.h>

#include <cctype>
#include <iomanip>
#include <sstream>

namespace kessel::apps
{
  const std::vector<Command> &
  commands()
  {
    static const std::vector<Command> table = {
      {"run",
       "run a model: svZeroDSolver JSON (0D), svOneDSolver .in (1D), a "
       "Kessel parameter file, or an svMultiPhysics solver.xml (3D)",
       {"kessel run IN.json [OUT.csv] [--until-periodic [TOL]] "
        "[--max-cycles N]",
        "kessel run IN.json --output DIR [--until-periodic [TOL]] [--resume] "
        "[--checkpoint-minutes M]",
        "kessel run MODEL.in [--until-periodic [TOL]] [--max-cycles N] "
        "--output DIR [--vtu] [--resume] [--checkpoint-minutes M]",
        "kessel run FILE.prm [--resume]",
        "kessel run solver.xml [--resume]",
        "kessel FILE.prm | FILE.json | solver.xml   (the same as kessel run "
        "FILE)"},
       "An svZeroDSolver input writes its CSV (to standard output without "
       "OUT.csv, or zerod.csv, outlets.csv and periodicity.csv in DIR). An "
       "svOneDSolver input writes svOneDSolver's .dat files and outlets.csv "
       "(and VTU/PVD) in DIR. A parameter file runs its Model (0D or 3D, "
       "under mpirun -np N for N ranks). An svMultiPhysics fluid case runs "
       "as the parameter file `kessel convert` makes of it, with results in "
       "<solver.xml's directory>/<its name>-results. Until periodic, every "
       "RCR outlet is run to within TOL (default 0.01) of its periodic "
       "state, with a checkpoint after every cycle; runs into a directory "
       "also write one every 30 minutes of wall time (--checkpoint-minutes); "
       "--resume continues from the newest checkpoint.",
       {{"--until-periodic",
         "[TOL]",
         "run cycle by cycle until every RCR outlet is within TOL (a "
         "fraction, default 0.01) of its periodic state (0D, 1D)"},
        {"--max-cycles", "N", "cycle limit of a run until periodic (500)"},
        {"--output", "DIR", "the results directory (0D, 1D)"},
        {"--vtu", "", "1D: also VTU/PVD fields for ParaView"},
        {"--resume", "", "continue from the newest checkpoint"},
        {"--checkpoint-minutes",
         "M",
         "0D/1D into --output DIR: a checkpoint whenever M minutes of wall "
         "time have passed (default 30; 0: only at cycle ends)"}},
       &run_command},
      {"periodicity",
       "periodicity of outlet histories from any code",
       {"kessel periodicity RESULTS.csv BC.json [--tolerance TOL] "
        "[--output DIR] [--plot] [--start T0] [--flow-sign out|in|auto]",
        "kessel periodicity --cohort DIR [--tolerance TOL] [--output DIR] "
        "[--plot]"},
       "Cycle means, cyclic and asymptotic errors of every outlet (RCR, "
       "resistance, coronary) against its periodic state driven by the "
       "outlet's flow (exact cycle means), time constants and the cycles "
       "still needed; periodicity.csv in DIR (and plots with --plot). "
       "RESULTS.csv has time, Q_<cap>, p_<cap>; BC.json is Kessel's "
       "outlet_bcs.json layout (blocks rcr, resistance, coronary) or an "
       "svZeroDSolver input. With --cohort, every <model>_bc.json and "
       "<model>_caps.csv of DIR (the layout of data/vmr-cohort): cohort.csv "
       "(one row per model) and cohort_outlets.csv.",
       {{"--tolerance", "TOL", "periodicity tolerance (fraction, 0.01)"},
        {"--cohort", "DIR", "analyse every model of a cohort directory"},
        {"--output", "DIR", "where periodicity.csv goes (.)"},
        {"--plot", "", "PNG plots (python3-matplotlib)"},
        {"--start", "T0", "time of the first cycle start (s)"},
        {"--flow-sign",
         "out|in|auto",
         "outlet flows positive out of or into the model; auto (default): "
         "out unless the outlets' net mean flow is negative"}},
       &periodicity_command},
      {"mesh",
       "tetrahedral mesh (gmsh) of a faced surface or a built-in model",
       {"kessel mesh SURFACE.vtp|cylinder|bifurcation|aorta|tree --output "
        "DIR [--face-names FILE.mdl] [--length-unit cm|mm|m] [--edge-size "
        "H] [--cap-size-factor F] [--remesh] [--parameters FILE.prm] "
        "[--format kessel|mesh-complete]"},
       "Writes DIR/mesh.vtu, DIR/mesh-surfaces/<face>.vtp and "
       "mesh_summary.json (built-in models also centerline.vtp); with "
       "--format mesh-complete, SimVascular's mesh-complete folder "
       "(mesh-complete.mesh.vtu, mesh-surfaces/, walls_combined.vtp) that "
       "svMultiPhysics runs.",
       {{"--output", "DIR", "the mesh directory (required)"},
        {"--face-names", "FILE", "face names (.mdl or `id name [type]`)"},
        {"--length-unit",
         "UNIT",
         "unit of the surface file: cm, mm or m (converted to cm)"},
        {"--edge-size", "H", "target edge length in cm"},
        {"--cap-size-factor", "F", "edge length near the caps / H"},
        {"--remesh",
         "",
         "remesh the surface at H instead of keeping its triangles (no "
         "slivers from short edges)"},
        {"--parameters",
         "FILE.prm",
         "Built-in model and Meshing parameters from a file"},
        {"--format", "FORMAT", "kessel (default) or mesh-complete"}},
       &mesh_command},
      {"centerline",
       "the vessel centreline of a faced surface or volume mesh (no VMTK)",
       {"kessel centerline SURFACE.vtp|MESH|cylinder|bifurcation|aorta|tree "
        "--output CL.vtp [--face-names FILE.mdl] [--surface MESH.vtp] "
        "[--inlet FACE] [--length-unit cm|mm|m] [--edge-size H] [--spacing "
        "S]"},
       "Computes the centreline on the volume mesh (a surface is meshed by "
       "gmsh first): shortest paths from the inlet cap to every outlet cap "
       "through the lumen, weighted to the medial axis by the wall "
       "distance, centred on the largest inscribed spheres of their normal "
       "planes and split into branches "
       "at the bifurcations. Writes VMTK's layout (BranchId, BifurcationId, "
       "CenterlineId, Path, CenterlineSectionArea, CenterlineSectionNormal, "
       "MaximumInscribedSphereRadius) in the input's length unit, for "
       "kessel network and Initial condition / Centerline file.",
       {{"--output", "CL.vtp", "the centreline file (required)"},
        {"--face-names", "FILE", "face names (.mdl or `id name [type]`)"},
        {"--surface",
         "FILE.vtp",
         "the surface (ModelFaceID) of a .vtu volume mesh"},
        {"--inlet",
         "FACE",
         "the inlet cap (default: a cap named inlet*/inflow*, else the "
         "largest cap)"},
        {"--length-unit", "UNIT", "unit of the input files: cm, mm or m"},
        {"--edge-size", "H", "edge length (cm) when meshing a surface"},
        {"--spacing",
         "S",
         "distance between centreline points in cm (default: a tenth of "
         "the median radius of each path)"}},
       &centerline_command},
      {"network",
       "1D (svOneDSolver) and 0D (svZeroDSolver) models of a centreline",
       {"kessel network CENTERLINE.vtp|cylinder|bifurcation|aorta|tree "
        "--output DIR [--caps SURFACE.vtp|mesh_summary.json] [--face-names "
        "F] [--length-unit cm|mm|m] [--parameters FILE.prm]"},
       "Writes DIR/model.in, model_0d.json and segments.csv; outlets are "
       "named after the nearest caps. Reads both VMTK layouts (BranchId, or "
       "GroupIds/CenterlineIds/TractIds/Blanking).",
       {{"--output", "DIR", "the model directory (required)"},
        {"--caps",
         "FILE",
         "the faced surface or mesh_summary.json naming the caps"},
        {"--face-names", "FILE", "face names of the caps' surface"},
        {"--length-unit",
         "UNIT",
         "unit of the centreline and surface files (cm, mm, m)"},
        {"--parameters", "FILE.prm", "Reduced models parameters"}},
       &network_command},
      {"map",
       "the 1D initial condition alone, mapped onto the 3D mesh",
       {"kessel map FILE.prm"},
       "The periodic 1D solution of the centreline's model mapped onto the "
       "mesh, written to <Output directory>/initial/ (map.vtu with "
       "CenterlineId, BranchId, RadialCoordinate, SectionArea, Tangent, "
       "velocity, pressure).",
       {},
       &map_command},
      {"pipeline",
       "geometry -> 1D -> mapped initial condition -> 3D until periodic -> "
       "report",
       {"kessel pipeline FILE.prm [--initial-condition "
        "zero|steady|1d[+stokes][+calibrated][+newton]|zero+newton|"
        "steady+newton|compare] [--resume]"},
       "Meshes the geometry, builds the centreline's 1D model and runs it "
       "to its periodic state, maps it onto the mesh (+stokes: and makes "
       "the mapped velocity divergence free; +calibrated, the default: "
       "with the outlets started on the periodic state of the 3D model's "
       "expected flow, its steady split and the rigid network's waveform) "
       "and runs 3D until "
       "periodic, for one start or eight (compare); report/ with "
       "convergence.csv, cycles.csv, stages.csv, summary.md and plots. "
       "Each start's <start>/stage.json records its state for --resume.",
       {{"--initial-condition",
         "START",
         "the 3D run's start (default: Pipeline/Initial condition)"},
        {"--resume",
         "",
         "continue an interrupted pipeline: finished starts whose outputs "
         "are intact are not recomputed, a 3D run continues from its newest "
         "checkpoint, a finished or checkpointed 1D stage is reused"}},
       &pipeline_command},
      {"convert",
       "an svMultiPhysics fluid case as a Kessel parameter file",
       {"kessel convert solver.xml --output case.prm"},
       "Translates an svMultiPhysics (svFSI) solver.xml with one fluid "
       "equation into the equivalent Kessel parameter file, and lists what "
       "it ignores.",
       {{"--output", "FILE.prm", "the parameter file to write (required)"}},
       &convert_command},
    };
    return table;
  }



  const Command *
  find_command(const std::string &name)
  {
    for (const auto &c : commands())
      if (c.name == name)
        return &c;
    return nullptr;
  }



  namespace
  {
    std::string
    wrap(const std::string &text, const unsigned int indent);

    /// A usage line wrapped at 78 columns, continued 8 columns in.
    std::string
    usage_line(const std::string &line)
    {
      std::string wrapped = wrap(line, 8);
      return "  " + wrapped.substr(8);
    }
  } // namespace



  void
  print_usage(std::ostream &out)
  {
    out << "Kessel: cardiovascular blood flow to its periodic state (CGS "
           "units).\n\nUsage:\n";
    for (const auto &c : commands())
      {
        for (const auto &u : c.usage)
          out << usage_line(u);
        out << wrap(c.purpose, 6) << '\n';
      }
    out << "  kessel --print-parameters [prm|markdown|json|units]\n"
           "      every parameter with its default, allowed values and "
           "meaning\n\n"
           "  kessel COMMAND --help   that command's usage and options\n"
           "  kessel --help           this text\n"
           "  kessel --version        version and git revision\n";
  }



  namespace
  {
    /// @p text wrapped at 78 columns with @p indent spaces before each line.
    std::string
    wrap(const std::string &text, const unsigned int indent)
    {
      std::istringstream in(text);
      std::string        word, line, result;
      while (in >> word)
        {
          if (!line.empty() && line.size() + 1 + word.size() + indent > 78)
            {
              result += std::string(indent, ' ') + line + '\n';
              line.clear();
            }
          line += (line.empty() ? "" : " ") + word;
        }
      if (!line.empty())
        result += std::string(indent, ' ') + line + '\n';
      return result;
    }
  } // namespace



  void
  print_command_help(const Command &command, std::ostream &out)
  {
    out << "kessel " << command.name << ": " << command.purpose
        << "\n\nUsage:\n";
    for (const auto &u : command.usage)
      out << usage_line(u);
    out << '\n' << wrap(command.description, 0);
    if (!command.options.empty())
      {
        out << "\nOptions:\n";
        for (const auto &o : command.options)
          {
            const std::string head =
              o.name + (o.value.empty() ? "" : " " + o.value);
            out << "  " << std::left << std::setw(22) << head << std::right;
            if (head.size() > 21)
              out << '\n' << std::string(24, ' ');
            std::string meaning = wrap(o.meaning, 24);
            out << meaning.substr(24);
          }
      }
  }



  bool
  Arguments::has(const std::string &option) const
  {
    return options.count(option) != 0;
  }



  std::string
  Arguments::get(const std::string &option, const std::string &fallback) const
  {
    const auto it = options.find(option);
    return it == options.end() ? fallback : it->second;
  }



  double
  Arguments::number(const std::string &option, const double fallback) const
  {
    const auto it = options.find(option);
    if (it == options.end() || it->second.empty())
      return fallback;
    std::istringstream in(it->second);
    double             x = 0.;
    in >> x;
    AssertThrow(!in.fail() && (in >> std::ws).eof(),
                dealii::ExcMessage(option + " needs a number, not '" +
                                   it->second + "'."));
    return x;
  }



  Arguments
  parse_arguments(const std::vector<std::string> &arguments,
                  const Command                  &command)
  {
    std::string usage;
    for (const auto &u : command.usage)
      usage += "  " + u + '\n';
    Arguments a;
    for (std::size_t i = 0; i < arguments.size(); ++i)
      {
        const std::string &arg = arguments[i];
        if (arg.size() < 3 || arg.compare(0, 2, "--") != 0)
          {
            a.positional.push_back(arg);
            continue;
          }
        const Command::Option *option = nullptr;
        for (const auto &o : command.options)
          if (o.name == arg)
            option = &o;
        AssertThrow(option != nullptr,
                    dealii::ExcMessage(
                      "kessel " + command.name + ": unknown option '" + arg +
                      "'. Usage:\n" + usage + "(kessel " + command.name +
                      " --help lists the options)"));
        std::string value;
        if (!option->value.empty() && option->value.front() == '[')
          {
            // An optional value: taken only if it looks like a number.
            if (i + 1 < arguments.size() && !arguments[i + 1].empty() &&
                (std::isdigit(arguments[i + 1][0]) ||
                 arguments[i + 1][0] == '.'))
              value = arguments[++i];
          }
        else if (!option->value.empty())
          {
            AssertThrow(i + 1 < arguments.size(),
                        dealii::ExcMessage("kessel " + command.name + ": " +
                                           arg + " needs a value (" +
                                           option->value + ")."));
            value = arguments[++i];
          }
        a.options[arg] = value;
      }
    return a;
  }



  Arguments
  parse_arguments(const std::vector<std::string> &arguments,
                  const std::string              &name)
  {
    const Command *command = find_command(name);
    AssertThrow(command != nullptr,
                dealii::ExcMessage("Unknown command '" + name + "'."));
    return parse_arguments(arguments, *command);
  }
} // namespace kessel::apps
