// The records of `kessel pipeline --resume`.
#include <deal.II/base/exceptions.h>

#include <kessel/apps/pipeline_stages.h>
#include <kessel/base/atomic_file.h>
#include <kessel/base/checkpoint_file.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace kessel::apps
{
  namespace
  {
    nlohmann::json
    to_json(const ThreeDRun::Statistics &s)
    {
      return {{"mesh_seconds", s.mesh_seconds},
              {"initial_seconds", s.initial_seconds},
              {"solve_seconds", s.solve_seconds},
              {"steps", s.steps},
              {"cycles", s.cycles},
              {"periodic", s.periodic},
              {"asymptotic_error", s.asymptotic_error},
              {"flow_error", s.flow_error},
              {"outlets", s.outlets},
              {"mean_pressure", s.mean_pressure},
              {"outlet_error", s.outlet_error}};
    }

    ThreeDRun::Statistics
    statistics_from_json(const nlohmann::json &j)
    {
      ThreeDRun::Statistics s;
      s.mesh_seconds     = j.at("mesh_seconds").get<double>();
      s.initial_seconds  = j.at("initial_seconds").get<double>();
      s.solve_seconds    = j.at("solve_seconds").get<double>();
      s.steps            = j.at("steps").get<unsigned int>();
      s.cycles           = j.at("cycles").get<unsigned int>();
      s.periodic         = j.at("periodic").get<bool>();
      s.asymptotic_error = j.at("asymptotic_error").get<std::vector<double>>();
      s.flow_error       = j.at("flow_error").get<std::vector<double>>();
      s.outlets          = j.at("outlets").get<std::vector<std::string>>();
      s.mean_pressure =
        j.at("mean_pressure").get<std::vector<std::vector<double>>>();
      s.outlet_error =
        j.at("outlet_error").get<std::vector<std::vector<double>>>();
      AssertThrow(s.mean_pressure.size() == s.outlets.size() &&
                    s.outlet_error.size() == s.outlets.size() &&
                    s.flow_error.size() == s.asymptotic_error.size(),
                  dealii::ExcMessage("inconsistent statistics"));
      return s;
    }
  } // namespace



  const std::vector<std::string> &
  stage_output_files()
  {
    static const std::vector<std::string> files = {"outlets.csv",
                                                   "steps.csv",
                                                   "periodicity.csv",
                                                   "periodic_cycle.csv",
                                                   "outlet_bcs.json",
                                                   "solution.pvd"};
    return files;
  }



  void
  write_stage_record(const std::string &directory, StageRecord record)
  {
    nlohmann::json j = {{"condition", record.condition},
                        {"parameters", record.parameters},
                        {"state", record.done ? "done" : "running"}};
    if (record.done)
      {
        j["wall_time_s"] = record.wall;
        j["statistics"]  = to_json(record.statistics);
        for (const auto &name : stage_output_files())
          j["outputs"][name] = base::file_fingerprint(directory + "/" + name);
      }
    std::filesystem::create_directories(directory);
    base::AtomicFile file(directory + "/stage.json");
    file.stream() << j.dump(1) << '\n';
    file.commit();
  }



  std::optional<StageRecord>
  read_stage_record(const std::string &directory, std::string &reason)
  {
    const std::string filename = directory + "/stage.json";
    if (!std::filesystem::exists(filename))
      {
        reason = "no " + filename;
        return std::nullopt;
      }
    try
      {
        std::ifstream  in(filename);
        nlohmann::json j = nlohmann::json::parse(in);
        StageRecord    r;
        r.condition      = j.at("condition").get<std::string>();
        r.parameters     = j.at("parameters").get<std::string>();
        const auto state = j.at("state").get<std::string>();
        AssertThrow(state == "done" || state == "running",
                    dealii::ExcMessage("unknown state '" + state + "'"));
        r.done = state == "done";
        if (r.done)
          {
            r.wall       = j.at("wall_time_s").get<double>();
            r.statistics = statistics_from_json(j.at("statistics"));
            r.outputs =
              j.at("outputs").get<std::map<std::string, std::string>>();
          }
        return r;
      }
    catch (const std::exception &e)
      {
        reason = filename + " cannot be read (" +
                 std::string(e.what()).substr(0, 200) + ")";
        return std::nullopt;
      }
  }



  std::string
  changed_stage_outputs(const std::string &directory, const StageRecord &record)
  {
    std::string changed;
    for (const auto &name : stage_output_files())
      {
        const auto recorded = record.outputs.find(name);
        const auto now      = base::file_fingerprint(directory + "/" + name);
        if (recorded == record.outputs.end() || recorded->second != now)
          changed += (changed.empty() ? "" : ", ") + name +
                     (now == "missing" ? " is missing" : " changed");
      }
    return changed;
  }



  std::string
  mesh_parameter_text(const std::string &parameter_text)
  {
    std::istringstream       in(parameter_text);
    std::vector<std::string> path;
    std::string              line, text;
    const auto               is_mesh = [&]() {
      return (!path.empty() &&
              (path[0] == "Built-in model" || path[0] == "Meshing")) ||
             (path.size() > 1 && path[0] == "Navier-Stokes" &&
              path[1] == "Mesh");
    };
    while (std::getline(in, line))
      {
        const auto first = line.find_first_not_of(' ');
        if (first == std::string::npos)
          continue;
        const std::string word = line.substr(first);
        if (word.rfind("subsection ", 0) == 0)
          path.push_back(word.substr(11));
        else if (word == "end" && !path.empty())
          path.pop_back();
        else if (is_mesh())
          {
            for (const auto &section : path)
              text += section + "/";
            text += word + "\n";
          }
      }
    return text;
  }
} // namespace kessel::apps
