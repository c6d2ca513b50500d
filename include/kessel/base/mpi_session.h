#ifndef KESSEL_BASE_MPI_SESSION_H
#define KESSEL_BASE_MPI_SESSION_H

#include <deal.II/base/mpi.h>

#include <kessel/base/error_context.h>

#include <exception>
#include <memory>
#include <stdexcept>
#include <string>

namespace kessel::base
{
  /// MPI for the caller's lifetime unless the launcher (or an outer caller)
  /// already started it: the 3D solver needs MPI (Trilinos, p4est) even on
  /// one rank. Returns null when MPI runs already.
  std::unique_ptr<dealii::Utilities::MPI::MPI_InitFinalize>
  initialise_mpi();

  /**
   * Runs @p work on rank 0 of @p comm only; if it throws, every rank throws
   * std::runtime_error with rank 0's message, so that no rank waits forever
   * for a result a failed rank 0 will never send. Collective.
   */
  template <typename F>
  void
  on_root(const MPI_Comm comm, const F &work)
  {
    std::string error;
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
      try
        {
          work();
        }
      catch (const std::exception &e)
        {
          error = error_message(e);
          if (error.empty())
            error = "unknown error";
        }
    if (dealii::Utilities::MPI::n_mpi_processes(comm) > 1)
      error = dealii::Utilities::MPI::broadcast(comm, error, 0);
    if (!error.empty())
      throw std::runtime_error(error);
  }
} // namespace kessel::base

#endif
