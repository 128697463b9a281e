// SCENARIO.json of `footlab replan` (docs/formats.md#scenariojson): the scene with the scene's
// checks, the planner settings and the timed events, for the default robot.
#include "planners/replanning/scenario.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return footlab::fuzz::read_as_file(data, size, "input.json", [](const std::filesystem::path& path) {
    footlab::planners::replanning::read_scenario(path);
  });
}
