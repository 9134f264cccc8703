#include "core/parallel.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace hamilton {

int DefaultThreadCount() {
  if (const char* text = std::getenv("HAMILTON_THREADS")) {
    char* end = nullptr;
    const long n = std::strtol(text, &end, 10);
    if (end != text && *end == '\0' && n > 0) return static_cast<int>(std::min(n, 4096L));
  }
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

int ThreadCount(int requested, long jobs) {
  const long threads = requested > 0 ? requested : DefaultThreadCount();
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
