// SWEPT.bin.journal, the journal of `swept build` (planners/discrete/swept_format.hpp): opened as
// a restarted build with the same inputs opens it (the digest of the seed corpus), then every
// intact record read as a volume, as SweptVolumes::build does.
#include "planners/discrete/swept_format.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace footlab::planners::discrete;
  return footlab::fuzz::read_as_file(data, size, "input.journal", [](const std::filesystem::path& path) {
    const BuildJournal journal(path, 0x5EED'F00D'0000'0001ULL);
    for (const auto& [index, bytes] : journal.finished()) deserialise_volume(bytes, path.string());
  });
}
