#include "Parallel.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>

namespace tfd
{

void ParallelFor(std::int64_t begin, std::int64_t end,
  const std::function<void(std::int64_t, std::int64_t)>& body, std::int64_t grain)
{
  if (end <= begin)
  {
    return;
  }
  grain = std::max<std::int64_t>(1, grain);
  if (end - begin <= grain)
  {
    body(begin, end); // one range: no task to schedule
    return;
  }
  tbb::parallel_for(tbb::blocked_range<std::int64_t>(begin, end, static_cast<std::size_t>(grain)),
    [&body](const tbb::blocked_range<std::int64_t>& r) { body(r.begin(), r.end()); });
}

int ParallelConcurrency()
{
  return std::max(1, tbb::this_task_arena::max_concurrency());
}

} // namespace tfd
