// The main of every benchmark binary: Google Benchmark's, after the heap setting footlab itself
// runs with (support/heap.hpp), so that a benchmark measures the code as footlab runs it.
#include <benchmark/benchmark.h>

#include "support/heap.hpp"

int main(int argc, char** argv) {
  footlab::support::keep_freed_memory();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
