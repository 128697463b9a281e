// Approximation files, binary and checksummed (docs/formats-approx.md).
#include "planners/approx/format.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return footlab::fuzz::read_as_file(data, size, "input.bin",
                                     [](const std::filesystem::path& path) { footlab::planners::approx::load(path); });
}
