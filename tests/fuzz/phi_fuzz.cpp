// Φ steps files and path files (docs/formats-geometry.md).
#include "geometry/phi_io.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return footlab::fuzz::read_as_file(data, size, "input.json",
                                     [](const std::filesystem::path& path) { footlab::geometry::read_phi_file(path); });
}
