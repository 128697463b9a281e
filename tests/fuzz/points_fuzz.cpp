// Points files of `approx eval --points`, `swept query --points` and `feasibility check --points`,
// read with 2 coordinates a point, as `approx eval disc.bin --points examples/points.txt` does.
#include "experiments/cli_common.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return footlab::fuzz::read_as_file(data, size, "points.txt",
                                     [](const std::filesystem::path& path) { footlab::experiments::read_points(path, 2); });
}
