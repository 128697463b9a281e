// 2-counter machine JSON (docs/formats-automata.md), with its optional zero-test guards.
#include "automata/guarded.hpp"
#include "automata/machine.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return footlab::fuzz::read_as_file(data, size, "input.json", [](const std::filesystem::path& path) {
    const auto machine = footlab::automata::read_machine(path);
    footlab::automata::machine_guards(machine, path.string());
  });
}
