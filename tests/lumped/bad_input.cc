// Bad svZeroDSolver input: every case must stop with one clear message that
// names the item (and never crash or run). Also checks that keys Kessel does
// not use produce a warning.

#include <deal.II/base/exceptions.h>

#include <kessel/lumped/svzerod_reader.h>

#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace
{
  const std::string parameters =
    R"("simulation_parameters": {"number_of_cardiac_cycles": 2,
       "number_of_time_pts_per_cardiac_cycle": 11})";
  const std::string inflow =
    R"({"bc_name": "IN", "bc_type": "FLOW",
        "bc_values": {"Q": [1.0, 2.0, 1.0], "t": [0.0, 0.5, 1.0]}})";
  const std::string outflow =
    R"({"bc_name": "OUT", "bc_type": "RESISTANCE",
        "bc_values": {"R": 100.0, "Pd": 0.0}})";

  std::string
  vessel(const std::string &values, const std::string &bcs)
  {
    return R"({"vessel_id": 0, "vessel_name": "v0",
               "zero_d_element_type": "BloodVessel",
               "zero_d_element_values": )" +
           values + R"(, "boundary_conditions": )" + bcs + "}";
  }

  std::string
  model(const std::string &bcs, const std::string &vessels)
  {
    return "{" + parameters + R"(, "boundary_conditions": [)" + bcs +
           R"(], "vessels": [)" + vessels + "]}";
  }

  const std::string good_vessel =
    vessel(R"({"R_poiseuille": 10.0})", R"({"inlet": "IN", "outlet": "OUT"})");
} // namespace

int
main()
{
  const std::vector<std::pair<std::string, std::string>> cases = {
    {"malformed JSON", "{\"simulation_parameters\": {"},
    {"unknown block type",
     model(inflow + "," + outflow,
           R"({"vessel_id": 0, "vessel_name": "v0",
               "zero_d_element_type": "BloodVesselXYZ",
               "zero_d_element_values": {"R_poiseuille": 1.0},
               "boundary_conditions": {"inlet": "IN", "outlet": "OUT"}})")},
    {"unknown boundary condition type",
     model(inflow + R"(, {"bc_name": "OUT", "bc_type": "WINDKESSEL7",
                         "bc_values": {}})",
           good_vessel)},
    {"missing R",
     model(inflow + "," + outflow,
           vessel(R"({"C": 1e-4})", R"({"inlet": "IN", "outlet": "OUT"})"))},
    {"negative C",
     model(inflow + "," + outflow,
           vessel(R"({"R_poiseuille": 1.0, "C": -1e-4})",
                  R"({"inlet": "IN", "outlet": "OUT"})"))},
    {"non-positive RCR capacitance",
     model(inflow + R"(, {"bc_name": "OUT", "bc_type": "RCR",
             "bc_values": {"Rp": 10.0, "C": 0.0, "Rd": 100.0}})",
           good_vessel)},
    {"non-positive resistance",
     model(inflow + R"(, {"bc_name": "OUT", "bc_type": "RESISTANCE",
             "bc_values": {"R": -5.0, "Pd": 0.0}})",
           good_vessel)},
    {"vessel connected to nothing",
     model(inflow, vessel(R"({"R_poiseuille": 1.0})", R"({"inlet": "IN"})"))},
    {"unused boundary condition",
     model(inflow + "," + outflow +
             R"(, {"bc_name": "SPARE", "bc_type": "RESISTANCE",
                  "bc_values": {"R": 5.0, "Pd": 0.0}})",
           good_vessel)},
    {"undefined boundary condition",
     model(inflow,
           vessel(R"({"R_poiseuille": 1.0})",
                  R"({"inlet": "IN", "outlet": "NOWHERE"})"))},
    {"inconsistent period",
     model(inflow + R"(, {"bc_name": "OUT", "bc_type": "PRESSURE",
             "bc_values": {"P": [0.0, 10.0, 0.0], "t": [0.0, 0.4, 0.8]}})",
           good_vessel)},
    {"times not increasing",
     model(R"({"bc_name": "IN", "bc_type": "FLOW",
              "bc_values": {"Q": [1.0, 2.0, 1.0], "t": [0.0, 0.7, 0.5]}})" +
             std::string(",") + outflow,
           good_vessel)},
    {"text where a number belongs",
     model(inflow + "," + outflow,
           vessel(R"({"R_poiseuille": "ten"})",
                  R"({"inlet": "IN", "outlet": "OUT"})"))},
    {"missing time points",
     "{\"simulation_parameters\": {\"number_of_cardiac_cycles\": 2}, "
     "\"boundary_conditions\": []}"},
    {"unknown closed-loop block",
     "{\"closed_loop_blocks\": [{\"closed_loop_type\": \"Heart2\"}], " +
       parameters + ", \"boundary_conditions\": []}"},
    {"closed-loop coronary without a heart",
     model(inflow + R"(, {"bc_name": "OUT", "bc_type": "ClosedLoopCoronaryLeft",
             "bc_values": {"Ra": 1.0, "Ram": 1.0, "Rv": 1.0, "Ca": 1e-5,
                           "Cim": 1e-5}})",
           good_vessel)},
    {"closed-loop RCR without a heart",
     model(inflow + R"(, {"bc_name": "OUT", "bc_type": "ClosedLoopRCR",
             "bc_values": {"Rp": 1.0, "C": 1e-4, "Rd": 10.0,
                           "closed_loop_outlet": true}})",
           good_vessel)},
    {"chamber without activation",
     "{\"chambers\": [{\"name\": \"LV\", \"type\": "
     "\"LinearElastanceChamber\", \"values\": {\"Emax\": 1.0, "
     "\"Epass\": 1.0, \"Vrest\": 1.0}}], " +
       parameters + ", \"boundary_conditions\": []}"},
  };

  for (const auto &[title, text] : cases)
    {
      std::cout << title << ":\n  ";
      try
        {
          kessel::lumped::parse_svzerod_json(text, "input.json");
          std::cout << "ACCEPTED (wrong)\n";
        }
      catch (const dealii::ExceptionBase &e)
        {
          e.print_info(std::cout);
        }
    }

  // A key Kessel does not know is reported, once.
  const auto warned = kessel::lumped::parse_svzerod_json(
    "{" + parameters.substr(0, parameters.size() - 1) +
      R"(, "output_colour": "red"}, "boundary_conditions": [)" + inflow + "," +
      outflow + R"(], "vessels": [)" + good_vessel + "]}",
    "input.json");
  std::cout << "unknown key:\n";
  for (const auto &w : warned->warnings)
    std::cout << "  " << w << '\n';
}
