// MODEL.json, the transition model of `wpg transitions` read by `plan --model` and `swept build
// --model` (docs/formats-swept.md).
#include "planners/discrete/swept_volume.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return footlab::fuzz::read_as_file(data, size, "input.json", [](const std::filesystem::path& path) {
    footlab::planners::discrete::read_transition_model(path);
  });
}
