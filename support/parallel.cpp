#include "support/parallel.hpp"

#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace footlab::support {

int hardware_jobs() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

void parallel_for(std::size_t count, int jobs, const std::function<void(std::size_t)>& body) {
  if (jobs <= 1 || count <= 1) {
    for (std::size_t i = 0; i < count; ++i) body(i);
    return;
  }
  // After a failure at index f, indices above f are skipped but those below still run, so the
  // error rethrown is that of the lowest failing index, whatever the scheduling.
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> first_failure{count};
  std::mutex mutex;
  std::exception_ptr first_error;
  auto worker = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= count || i > first_failure.load()) return;
      try {
        body(i);
      } catch (...) {
        std::lock_guard lock(mutex);
        if (i < first_failure.load()) {
          first_failure = i;
          first_error = std::current_exception();
        }
      }
    }
  };
  const std::size_t threads = std::min<std::size_t>(static_cast<std::size_t>(jobs), count);
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (first_error) std::rethrow_exception(first_error);
}

ItemDistributor thread_distributor(int jobs) {
  return [jobs](const std::vector<std::size_t>& todo, const ItemCompute& compute, const ItemAccept& accept) {
    std::mutex mutex;
    parallel_for(todo.size(), jobs, [&](std::size_t k) {
      std::string bytes = compute(todo[k]);
      const std::lock_guard lock(mutex);
      accept(todo[k], bytes);
    });
    return true;
  };
}

Replicas local_replicas(int jobs) {
  Replicas r;
  r.share = [distribute = thread_distributor(jobs)](const std::string&, const std::vector<std::size_t>& todo,
                                                     const ItemCompute& compute, const ItemAccept& accept) {
    distribute(todo, compute, accept);
  };
  r.from_root = [](const std::string& bytes) { return bytes; };
  return r;
}

}  // namespace footlab::support
