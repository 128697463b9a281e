// SWEPT.bin, the checksummed swept volumes of `footlab swept build` (docs/formats-swept.md): a
// truncated or altered file must be refused, never read.
#include "planners/discrete/swept_volume.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return footlab::fuzz::read_as_file(data, size, "input.bin", [](const std::filesystem::path& path) {
    footlab::planners::discrete::SweptVolumes::load(path);
  });
}
