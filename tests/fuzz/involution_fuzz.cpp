// U-turn involution JSON of `2cm uturn --involution` (docs/formats-automata-ii.md), read against
// examples/uturn-pair.json and checked against Def. 2.2.4 in full, as the command does.
#include "automata/uturn.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace footlab::automata;
  static const Machine machine = read_machine(footlab::fuzz::source_file("examples/uturn-pair.json"));
  return footlab::fuzz::read_as_file(data, size, "input.json", [](const std::filesystem::path& path) {
    check_uturn(machine, read_involution(machine, path));
  });
}
