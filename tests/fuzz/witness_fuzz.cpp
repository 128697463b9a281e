// Witness JSON of `2cm check --witness` (docs/formats-automata.md), bare or inside the output of
// `2cm reach --json`, read against examples/machine.json and replayed by the independent checker
// from q0,0,0 to q2,15,5, as the command does.
#include "automata/witness.hpp"
#include "automata/witness_check.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace footlab::automata;
  static const Machine machine = read_machine(footlab::fuzz::source_file("examples/machine.json"));
  static const Configuration source = parse_configuration(machine, "q0,0,0", "source");
  static const Configuration target = parse_configuration(machine, "q2,15,5", "target");
  return footlab::fuzz::read_as_file(data, size, "input.json", [](const std::filesystem::path& path) {
    check_witness(machine, source, target, read_witness(machine, path));
  });
}
