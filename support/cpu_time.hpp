#pragma once
// CPU time of the calling thread: what timings on a shared machine compare, since other
// processes do not add to it (wall time does).
#include <ctime>

namespace footlab::support {

inline double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

inline double thread_cpu_ns() { return 1e9 * thread_cpu_seconds(); }

// CPU time of the whole process: for work that a library runs in threads of its own (OMPL's
// benchmark solves in a thread it starts), while this process does nothing else.
inline double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Mean thread CPU time of one call of f, in ns, over enough calls (a growing number, times 4
// each round) to last about `seconds`.
template <class F>
double mean_thread_cpu_ns(F&& f, double seconds = 0.2) {
  for (long calls = 1;; calls *= 4) {
    const double t0 = thread_cpu_ns();
    for (long i = 0; i < calls; ++i) f();
    const double ns = thread_cpu_ns() - t0;
    if (ns > 1e9 * seconds || calls > (1L << 24)) return ns / static_cast<double>(calls);
  }
}

}  // namespace footlab::support
