// Parallel: the core's one way of running work in parallel: a pool of std::threads, one per core
// beside the caller's, that shares one loop at a time (Parallel.cxx). It is the core's own so
// that ThreadSanitizer sees all of its synchronisation (TBB's, in an uninstrumented library, it
// cannot), and so that the filters' big loops (sampling a design, the contract arrays, the
// first-order zeros) run on every core in ParaView too, whose VTK has no threaded SMP backend;
// the other VTK filters keep using vtkSMPTools.
//
// Every parallel loop in Filters/Core goes through these two functions; nothing else in the core
// starts threads. Bodies must only write what their own range owns. A loop started while the
// pool runs another (from inside a body, or from a second thread) runs on its caller's thread.
#ifndef tfd_Parallel_h
#define tfd_Parallel_h

#include <cstdint>
#include <functional>

namespace tfd
{

/// Calls body(first, last) on disjoint half-open ranges that together cover [begin, end), on
/// the pool's threads and the calling one; returns when all are done. Ranges hold at least
/// `grain` indices (the last one may hold fewer). An exception thrown by a body cancels the
/// ranges not yet started and the first one is rethrown here once every running one has ended.
/// An empty range calls nothing.
void ParallelFor(std::int64_t begin, std::int64_t end,
  const std::function<void(std::int64_t first, std::int64_t last)>& body, std::int64_t grain = 1);

/// ParallelFor with body(i) for each index: for loops whose iterations are each a row, a
/// stripe or a band of real work.
template <typename F>
void ParallelForEach(std::int64_t begin, std::int64_t end, F&& body)
{
  ParallelFor(begin, end, [&body](std::int64_t first, std::int64_t last) {
    for (std::int64_t i = first; i < last; ++i)
    {
      body(i);
    }
  });
}

/// How many threads ParallelFor may use at most (the pool's concurrency, at least 1).
int ParallelConcurrency();

/// The pool's concurrency on a machine of `cores` cores, given the environment variables
/// TFD_NUM_THREADS (`threads`) and the number of MPI ranks started on this machine
/// (`localRanks`: Open MPI's OMPI_COMM_WORLD_LOCAL_SIZE or MPICH's MPI_LOCALNRANKS); null when
/// unset. A positive TFD_NUM_THREADS wins; else the ranks share the cores (2 ranks on 2 cores run
/// a thread each instead of 4 threads fighting for 2 cores). Always in [1, 64].
int PoolConcurrency(unsigned cores, const char* threads, const char* localRanks);

} // namespace tfd

#endif
