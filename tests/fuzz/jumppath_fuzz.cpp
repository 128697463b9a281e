// Jump-grid paths, as `jumpgrid solve --path` writes them.
#include "reductions/jumpgrid_instance.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return footlab::fuzz::read_as_file(data, size, "input.json",
                                     [](const std::filesystem::path& path) { footlab::reductions::read_jump_path(path); });
}
