// ENV.json, the environment of every planner (docs/formats-scene.md): the parser and the checks
// of the scene (simple holes, positive sizes, a start free of the boxes, a goal inside the bounds).
#include "planners/scene/scene.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return footlab::fuzz::read_as_file(data, size, "input.json",
                                     [](const std::filesystem::path& path) { footlab::planners::scene::read_scene(path); });
}
