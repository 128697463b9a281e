// DIMACS CNF, 3 literals per clause (docs/formats-jumpgrid.md).
#include "reductions/sat3_cnf.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return footlab::fuzz::read_as_file(data, size, "input.cnf",
                                     [](const std::filesystem::path& path) { footlab::reductions::read_dimacs_3cnf(path); });
}
