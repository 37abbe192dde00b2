#include "Parallel.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace tfd
{

namespace
{
// A fixed set of threads that share one loop at a time with the thread that asked for it.
// Made on first use, with PoolConcurrency() threads less the caller's; ended at exit. Everything
// is plain std::thread, mutex and atomics, so ThreadSanitizer sees every synchronisation (the
// core's tests run under it in CI).
class Pool
{
public:
  static Pool& Instance()
  {
    static Pool pool;
    return pool;
  }

  int Concurrency() const { return static_cast<int>(this->Workers.size()) + 1; }

  // Runs the loop on the pool; false, having run nothing, when the pool is busy with another
  // loop (a loop started from inside a body, or by another thread at the same time).
  bool TryRun(std::int64_t begin, std::int64_t end, std::int64_t chunk,
    const std::function<void(std::int64_t, std::int64_t)>& body)
  {
    std::unique_lock<std::mutex> busy(this->Busy, std::try_to_lock);
    if (!busy.owns_lock() || this->Workers.empty())
    {
      return false;
    }
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Body = &body;
      this->End = end;
      this->Chunk = chunk;
      this->Next.store(begin, std::memory_order_relaxed);
      this->Failed.store(false, std::memory_order_relaxed);
      this->Error = nullptr;
      ++this->Generation;
    }
    this->Wake.notify_all();
    this->Work(body, end, chunk);
    std::unique_lock<std::mutex> lock(this->Mutex);
    // Only the workers that joined before the chunks ran out are waited for: one that wakes
    // late (its core busy with another job) finds the loop closed and does not hold it up.
    this->Done.wait(lock, [this] { return this->Running == 0; });
    this->Body = nullptr; // closed: no worker joins it any more
    if (this->Error)
    {
      std::rethrow_exception(this->Error);
    }
    return true;
  }

private:
  Pool()
  {
    const char* localRanks = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
    const int threads = PoolConcurrency(std::thread::hardware_concurrency(),
      std::getenv("TFD_NUM_THREADS"), localRanks ? localRanks : std::getenv("MPI_LOCALNRANKS"));
    for (int t = 1; t < threads; ++t)
    {
      this->Workers.emplace_back([this] { this->Serve(); });
    }
  }

  ~Pool()
  {
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Stop = true;
    }
    this->Wake.notify_all();
    for (std::thread& w : this->Workers)
    {
      w.join();
    }
  }

  // Whether a worker may join the current loop: one is open and has chunks left (under Mutex).
  bool Open() const
  {
    return this->Body != nullptr && this->Next.load(std::memory_order_relaxed) < this->End &&
      !this->Failed.load(std::memory_order_relaxed);
  }

  void Serve()
  {
    unsigned long long seen = 0;
    std::unique_lock<std::mutex> lock(this->Mutex);
    for (;;)
    {
      this->Wake.wait(lock, [&] { return this->Stop || (this->Generation != seen && this->Open()); });
      if (this->Stop)
      {
        return;
      }
      seen = this->Generation;
      ++this->Running;
      const std::function<void(std::int64_t, std::int64_t)>& body = *this->Body;
      const std::int64_t end = this->End, chunk = this->Chunk;
      lock.unlock();
      this->Work(body, end, chunk);
      lock.lock();
      if (--this->Running == 0)
      {
        this->Done.notify_all();
      }
    }
  }

  // Takes chunks until none is left or a body has thrown; keeps the first exception.
  void Work(const std::function<void(std::int64_t, std::int64_t)>& body, std::int64_t end,
    std::int64_t chunk)
  {
    for (;;)
    {
      const std::int64_t first = this->Next.fetch_add(chunk, std::memory_order_relaxed);
      if (first >= end || this->Failed.load(std::memory_order_relaxed))
      {
        return;
      }
      try
      {
        body(first, std::min(first + chunk, end));
      }
      catch (...)
      {
        std::lock_guard<std::mutex> lock(this->Mutex);
        if (!this->Error)
        {
          this->Error = std::current_exception();
        }
        this->Failed.store(true, std::memory_order_relaxed);
      }
    }
  }

  std::vector<std::thread> Workers;
  std::mutex Busy; // held by the thread whose loop the pool runs
  std::mutex Mutex;
  std::condition_variable Wake, Done;
  bool Stop = false;
  unsigned long long Generation = 0;
  int Running = 0; // workers inside the current loop
  // The loop being run (set under Mutex before the workers are woken; Body null when none).
  const std::function<void(std::int64_t, std::int64_t)>* Body = nullptr;
  std::int64_t End = 0, Chunk = 1;
  std::atomic<std::int64_t> Next{ 0 };
  std::atomic<bool> Failed{ false };
  std::exception_ptr Error;
};
} // namespace

void ParallelFor(std::int64_t begin, std::int64_t end,
  const std::function<void(std::int64_t, std::int64_t)>& body, std::int64_t grain)
{
  if (end <= begin)
  {
    return;
  }
  grain = std::max<std::int64_t>(1, grain);
  const std::int64_t n = end - begin;
  if (n <= grain)
  {
    body(begin, end); // one range: nothing to share
    return;
  }
  Pool& pool = Pool::Instance();
  // A few chunks per thread, so that uneven ones still balance.
  const std::int64_t parts = 4 * static_cast<std::int64_t>(pool.Concurrency());
  const std::int64_t chunk = std::max(grain, (n + parts - 1) / parts);
  if (!pool.TryRun(begin, end, chunk, body))
  {
    body(begin, end); // nested in another loop's body: on this thread
  }
}

namespace
{
// A positive count in `text`, or 0.
long PositiveCount(const char* text)
{
  if (!text || !*text)
  {
    return 0;
  }
  char* end = nullptr;
  const long n = std::strtol(text, &end, 10);
  return *end == '\0' && n > 0 ? n : 0;
}
} // namespace

int PoolConcurrency(unsigned cores, const char* threads, const char* localRanks)
{
  long n = PositiveCount(threads);
  if (n == 0)
  {
    const long ranks = std::max(1L, PositiveCount(localRanks));
    n = std::max(1L, static_cast<long>(std::max(1u, cores)) / ranks);
  }
  return static_cast<int>(std::min(n, 64L));
}

int ParallelConcurrency()
{
  return Pool::Instance().Concurrency();
}

} // namespace tfd
