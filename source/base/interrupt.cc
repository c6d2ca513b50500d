#include <deal.II/base/mpi.h>

#include <kessel/base/interrupt.h>

namespace kessel::base
{
  namespace
  {
    volatile std::sig_atomic_t signalled = 0;

    extern "C" void
    handle(int)
    {
      signalled = 1;
    }
  } // namespace



  InterruptGuard::InterruptGuard()
    : previous_term(std::signal(SIGTERM, handle))
    , previous_int(std::signal(SIGINT, handle))
  {
    signalled = 0;
  }



  InterruptGuard::~InterruptGuard()
  {
    std::signal(SIGTERM, previous_term);
    std::signal(SIGINT, previous_int);
  }



  bool
  InterruptGuard::requested(const MPI_Comm comm) const
  {
    const int local = signalled;
    return dealii::Utilities::MPI::max(local, comm) > 0;
  }
} // namespace kessel::base
