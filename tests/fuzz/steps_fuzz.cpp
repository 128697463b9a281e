// STEPS.json, the input of `wpg sequence` (docs/formats-wpg.md).
#include "planners/wpg/trajectory_io.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return footlab::fuzz::read_as_file(data, size, "input.json",
                                     [](const std::filesystem::path& path) { footlab::planners::wpg::read_steps_file(path); });
}
