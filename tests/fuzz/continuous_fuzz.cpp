// The "continuous" block of a robot file, read by `plan continuous --robot` and
// `plan continuous-model` (docs/continuous.md).
#include "planners/continuous/model.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return footlab::fuzz::read_as_file(data, size, "input.yaml", [](const std::filesystem::path& path) {
    footlab::planners::continuous::load_continuous_model(path);
  });
}
