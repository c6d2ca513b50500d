// Shared set-up of the 3D tests: a ThreeDRun from parameter text, MPI.
#ifndef KESSEL_TESTS_THREED_TEST_H
#define KESSEL_TESTS_THREED_TEST_H

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <kessel/apps/run.h>
#include <kessel/apps/threed_run.h>

#include <fstream>
#include <iostream>
#include <string>

/// The 3D run a parameter text describes (in the syntax of a .prm file).
inline kessel::apps::ThreeDRun
parse_run(const std::string &text)
{
  dealii::ParameterHandler prm;
  kessel::apps::declare_parameters(prm);
  prm.parse_input_from_string(text);
  kessel::apps::ThreeDRun run;
  run.parse_parameters(prm, ".");
  return run;
}

/// Rank 0's std::cout, a sink elsewhere.
inline std::ostream &
root_out()
{
  static std::ofstream sink;
  return dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0 ?
           std::cout :
           sink;
}

#endif
