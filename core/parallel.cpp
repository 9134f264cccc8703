#include "core/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace hamilton {

int ThreadCount(int requested, long jobs) {
  const long threads =
      requested > 0 ? requested : static_cast<long>(std::thread::hardware_concurrency());
  return static_cast<int>(std::clamp(threads, 1L, std::max(1L, jobs)));
}

void ParallelFor(long jobs, int num_threads,
                 const std::function<void(long index, int thread)>& job) {
  std::atomic<long> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;
  std::exception_ptr error;
  long error_index = jobs;
  auto worker = [&](int thread) {
    for (long i = next++; i < jobs && !failed; i = next++) {
      try {
        job(i, thread);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (i < error_index) {
          error = std::current_exception();
          error_index = i;
        }
        failed = true;
      }
    }
  };
  const int threads = ThreadCount(num_threads, jobs);
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace hamilton
