#pragma once
// CPU time of the calling thread, for benchmarks on a shared machine: other processes' load does
// not count, unlike wall time.

#include <ctime>

namespace hamilton {

inline double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace hamilton
