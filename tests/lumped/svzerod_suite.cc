// svZeroDSolver's whole test suite (tests/lumped/svzerod_cases, its 41
// inputs unchanged): each case with a reference result is run and compared
// entry by entry at svZeroDSolver's own test tolerance,
// |Kessel - svZeroDSolver| <= 1e-7 (1 + |svZeroDSolver|) in CGS units
// (0.2 for coupledBlock_closedLoopHeart_withCoronaries, as in its
// test_solver.py); the inputs svZeroDSolver rejects are rejected with the
// reason. Among them the closed loops (ClosedLoopHeartAndPulmonary,
// ClosedLoopRCR, ClosedLoopCoronaryLeft/Right), the chambers
// (ChamberElastanceInductor[Exponential], LinearElastanceChamber with the
// two-Hill and piecewise-cosine activations, ChamberSphere), PiecewiseValve,
// BloodVesselRC, CORONARY_VAR_RES and external coupling blocks.
#include <kessel/base/table.h>
#include <kessel/lumped/output.h>
#include <kessel/lumped/simulator.h>
#include <kessel/lumped/svzerod_reader.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <sstream>

int
main()
{
  using namespace kessel;
  const std::string dir = KESSEL_SOURCE_DIR "/tests/lumped/svzerod_cases/";
  struct Case
  {
    std::string name;
    double      tolerance; // 0: svZeroDSolver rejects the input
  };
  const std::vector<Case> cases = {
    {"chamber_elastance_inductor", 1e-7},
    {"chamber_sphere", 1e-7},
    {"closedLoopHeart_singleVessel", 1e-7},
    {"closedLoopHeart_singleVessel_decomposed", 1e-7},
    {"closedLoopHeart_singleVessel_mistmatchPeriod", 0.},
    {"closedLoopHeart_withCoronaries", 1e-7},
    {"closed_loop_two_hill", 1e-7},
    {"coupledBlock_closedLoopHeart_singleVessel", 1e-7},
    {"coupledBlock_closedLoopHeart_withCoronaries", 0.2},
    {"piecewise_Chamber_and_Valve", 1e-7},
    {"pulsatileFlow_CRL", 1e-7},
    {"pulsatileFlow_CStenosis_steadyPressure", 1e-7},
    {"pulsatileFlow_CStenosis_steadyPressure_definedPeriod", 1e-7},
    {"pulsatileFlow_R_RCR", 1e-7},
    {"pulsatileFlow_R_RCR_derivative", 1e-7},
    {"pulsatileFlow_R_RCR_derivative_variable", 1e-7},
    {"pulsatileFlow_R_RCR_mean", 1e-7},
    {"pulsatileFlow_R_RCR_mean_derivative", 1e-7},
    {"pulsatileFlow_R_RCR_mean_derivative_variable", 1e-7},
    {"pulsatileFlow_R_RCR_mean_variable", 1e-7},
    {"pulsatileFlow_R_RCR_mismatchPeriod", 0.},
    {"pulsatileFlow_R_RCR_variable", 1e-7},
    {"pulsatileFlow_R_coronary", 1e-7},
    {"pulsatileFlow_R_coronary_cycle_error", 1e-7},
    {"pulsatileFlow_R_coronary_varres", 1e-7},
    {"pulsatileFlow_bifurcationR_RCR_cycle_error", 1e-7},
    {"steadyFlow_RC_R", 1e-7},
    {"steadyFlow_RLC_R", 1e-7},
    {"steadyFlow_RL_R", 1e-7},
    {"steadyFlow_R_R", 1e-7},
    {"steadyFlow_R_RCR", 1e-7},
    {"steadyFlow_R_coronary", 1e-7},
    {"steadyFlow_R_steadyPressure", 1e-7},
    {"steadyFlow_bifurcationR_R1", 1e-7},
    {"steadyFlow_bifurcationR_R1_blockNames", 1e-7},
    {"steadyFlow_bifurcationR_R2", 1e-7},
    {"steadyFlow_blood_vessel_junction", 1e-7},
    {"steadyFlow_calibration", 0.},
    {"steadyFlow_confluenceR_R", 1e-7},
    {"steadyFlow_stenosis_R", 1e-7},
    {"valve_tanh", 1e-7}};

  // Every input of the directory is in the list.
  unsigned int n_inputs = 0;
  for (const auto &entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".json")
      {
        ++n_inputs;
        const std::string stem = entry.path().stem().string();
        if (std::none_of(cases.begin(), cases.end(), [&](const Case &c) {
              return c.name == stem;
            }))
          std::cout << "not in the list: " << stem << '\n';
      }
  std::cout << n_inputs << " inputs, " << cases.size() << " listed\n";

  unsigned int n_passed = 0, n_rejected = 0;
  for (const auto &c : cases)
    {
      std::cout << c.name << ": ";
      std::unique_ptr<lumped::Model> model;
      try
        {
          model = lumped::read_svzerod_json(dir + c.name + ".json");
        }
      catch (const std::exception &e)
        {
          // The reason, without deal.II's frame and the file's path.
          std::string message = e.what();
          const auto  at      = message.find(".json:");
          message = at == std::string::npos ? message : message.substr(at + 6);
          message = message.substr(0, message.find("\n\n"));
          std::istringstream words(message);
          std::string        word, line;
          while (words >> word)
            line += (line.empty() ? "" : " ") + word;
          message = line;
          std::cout << (c.tolerance == 0. ? "rejected as by svZeroDSolver: " :
                                            "UNEXPECTED ERROR: ")
                    << message << '\n';
          n_rejected += c.tolerance == 0.;
          continue;
        }
      if (c.tolerance == 0.)
        {
          std::cout << "ACCEPTED, but svZeroDSolver rejects it\n";
          continue;
        }
      const auto         results = lumped::simulate(*model);
      std::ostringstream csv;
      lumped::write_svzerod_csv(*model, results, csv);
      std::istringstream in(csv.str());
      const auto         result    = base::Table::parse_csv(in, "result");
      const auto         reference = base::Table::read(dir + c.name + ".csv");
      const std::vector<std::string> columns =
        model->parameters.output_variable_based ?
          std::vector<std::string>{"y"} :
          std::vector<std::string>{"flow_in",
                                   "flow_out",
                                   "pressure_in",
                                   "pressure_out"};
      const auto comparisons = base::compare_tables(result,
                                                    reference,
                                                    columns,
                                                    1e-6 * results.time_step);
      double     worst       = 0.;
      for (const auto &comparison : comparisons)
        worst = std::max(worst, comparison.pointwise_error);
      const bool pass = worst <= c.tolerance;
      n_passed += pass;
      std::cout << model->network.n_unknowns() << " unknowns, "
                << results.n_cycles << " cycles, " << reference.n_rows()
                << " reference rows: "
                << (pass ? "PASS" : "FAIL, error " + std::to_string(worst))
                << " (<= " << c.tolerance << ")\n";
    }
  std::cout << n_passed << " passed, " << n_rejected << " rejected as by "
            << "svZeroDSolver, of " << cases.size() << '\n';
}
