// REGION.json, the convex region of feasible swing-foot placements (docs/feasibility.md).
#include "planners/feasibility/region.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return footlab::fuzz::read_as_file(data, size, "input.json",
                                     [](const std::filesystem::path& path) { footlab::planners::feasibility::read_region(path); });
}
