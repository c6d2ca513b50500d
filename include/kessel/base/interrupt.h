#ifndef KESSEL_BASE_INTERRUPT_H
#define KESSEL_BASE_INTERRUPT_H

#include <mpi.h>

#include <csignal>

namespace kessel::base
{
  /**
   * While it lives, SIGTERM and SIGINT (a cluster job at its wall-time
   * limit, Ctrl-C) do not kill the process but set a flag that the time
   * loop polls between steps, so that it can write a checkpoint and exit
   * cleanly. The previous handlers come back on destruction.
   */
  class InterruptGuard
  {
  public:
    InterruptGuard();
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard &) = delete;
    InterruptGuard &
    operator=(const InterruptGuard &) = delete;

    /// Whether any rank of @p comm got a signal. Collective.
    bool
    requested(const MPI_Comm comm) const;

  private:
    void (*previous_term)(int);
    void (*previous_int)(int);
  };
} // namespace kessel::base

#endif
