#pragma once
// A parallel loop whose result does not depend on the number of threads: each index is one
// task, tasks write only their own slot, and the first exception (lowest index) is rethrown.
#include <cstddef>
#include <functional>

namespace footlab::support {

// Runs body(i) for i in [0, count) on `jobs` threads (jobs <= 1: on the calling thread).
void parallel_for(std::size_t count, int jobs, const std::function<void(std::size_t)>& body);

// The default thread count: the hardware's, at least 1.
int hardware_jobs();

}  // namespace footlab::support
