// runs.jsonl, the log of a sweep (docs/formats.md#sweep-outputs): `sweep merge` of the folder,
// which reads it as `--resume` does (read_runs) and writes runs.jsonl and summary.csv again.
#include "experiments/sweep.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return footlab::fuzz::read_as_file(data, size, "runs.jsonl", [](const std::filesystem::path& path) {
    footlab::experiments::merge_sweeps({path.parent_path()}, path.parent_path() / "merged");
  });
}
