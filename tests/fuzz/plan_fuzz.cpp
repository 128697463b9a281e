// PLAN.json, the plan of every planner (docs/formats-scene.md).
#include "planners/scene/plan.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return footlab::fuzz::read_as_file(data, size, "input.json",
                                     [](const std::filesystem::path& path) { footlab::planners::scene::read_plan(path); });
}
