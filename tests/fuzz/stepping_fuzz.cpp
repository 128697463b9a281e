// Stepping capabilities and MODEL.json read as them (docs/formats-automata.md).
#include "automata/stepping_model.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return footlab::fuzz::read_as_file(data, size, "input.json",
                                     [](const std::filesystem::path& path) {
                                       footlab::automata::read_capabilities(path, std::nullopt);
                                     });
}
