// STREAM.json, the gamepad requests of `footlab feasibility steer` (docs/feasibility.md).
#include "planners/feasibility/steer.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return footlab::fuzz::read_as_file(data, size, "input.json",
                                     [](const std::filesystem::path& path) { footlab::planners::feasibility::read_stream(path); });
}
