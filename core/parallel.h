#pragma once
// The project's one thread pool: a loop over job indices on a few threads, the calling thread
// among them, with the first exception carried back to the caller. The stages use it for
// cameras, frames and rendered images alike.

#include <functional>

namespace hamilton {

// The threads a stage uses when asked for 0: the environment's HAMILTON_THREADS when it is a
// positive integer (`hamilton batch` gives each of its sessions a fair share this way), else all
// hardware threads.
int DefaultThreadCount();

// Threads for `requested` (0: DefaultThreadCount()), at least 1 and at most max(1, jobs).
int ThreadCount(int requested, long jobs);

// Runs job(index, thread) for every index in [0, jobs) on ThreadCount(num_threads, jobs)
// threads; thread 0 is the calling thread (so a job may report progress from there alone), and
// indices are handed out in increasing order. Jobs run concurrently: they must synchronise what
// they share. An exception stops the other threads before their next index; once all have
// stopped, the exception of the lowest failing index is rethrown: the one a plain loop would
// have thrown (every lower index had been handed out and ran to its end), whatever the timing.
void ParallelFor(long jobs, int num_threads,
                 const std::function<void(long index, int thread)>& job);

}  // namespace hamilton
