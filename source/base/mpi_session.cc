#include <kessel/base/mpi_session.h>

namespace kessel::base
{
  std::unique_ptr<dealii::Utilities::MPI::MPI_InitFinalize>
  initialise_mpi()
  {
    if (dealii::Utilities::MPI::job_supports_mpi())
      return nullptr;
    static int    argc   = 1;
    static char   name[] = "kessel";
    static char  *args[] = {name, nullptr};
    static char **argv   = args;
    return std::make_unique<dealii::Utilities::MPI::MPI_InitFinalize>(argc,
                                                                      argv,
                                                                      1);
  }
} // namespace kessel::base
