// Sweep configs, YAML (docs/formats.md#sweep-configs), checked against every experiment.
#include "experiments/catalog.hpp"
#include "experiments/sweep.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto experiments = footlab::experiments::all_experiments();
  return footlab::fuzz::read_as_file(data, size, "input.yaml", [](const std::filesystem::path& path) {
    footlab::experiments::plan_sweep(path, experiments);
  });
}
