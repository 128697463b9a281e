// Robot files, YAML (planners/robot/hrp2.yaml, docs/wpg.md).
#include "planners/robot/robot_model.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return footlab::fuzz::read_as_file(data, size, "input.yaml",
                                     [](const std::filesystem::path& path) { footlab::planners::robot::load_robot(path); });
}
