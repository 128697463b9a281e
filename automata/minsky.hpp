#pragma once
// Two-counter Minsky machines (counters x, y in N; [Hopcroft et al., 2006] Thm 7.9) and the
// conversion of §2.3.1 (proof of Thm 2.3.1) into a 2-counter machine with zero-test guards on
// its configurations. Instructions (docs/formats-automata-ii.md):
//   inc c, next     c := c + 1
//   dec c, next     c := c - 1, blocked (the run stops) when c = 0
//   jz  c, zero, nonzero
//   halt
// Conversion: every transition t = (q, phi, (a, b), q') of the Minsky machine becomes a new
// state q_t with guard phi_{q_t} = phi and the transitions (q, 0, 0, q_t), (q_t, a, b, q'):
//   inc -> phi = true, dec -> phi = !(c=0), jz -> phi = c=0 (to zero) and !(c=0) (to nonzero).
// One Minsky step is two guarded steps; the main states carry no guard.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "automata/guarded.hpp"
#include "support/rng.hpp"

namespace footlab::automata {

struct MinskyInstruction {
  enum class Op { inc, dec, jz, halt };
  std::string label;
  Op op = Op::halt;
  int counter = 0;        // 0 = x, 1 = y
  std::size_t next = 0;   // inc, dec; jz: the target when the counter is 0
  std::size_t other = 0;  // jz: the target when the counter is not 0
};

struct MinskyProgram {
  std::vector<MinskyInstruction> instructions;
  std::size_t start = 0;
};

MinskyProgram minsky_from_json(const support::JsonField& root);
MinskyProgram read_minsky(const std::filesystem::path& path);
support::Json minsky_to_json(const MinskyProgram& program);
bool looks_like_minsky(const support::Json& document);  // has "instructions"

struct MinskyConfiguration {
  std::size_t label = 0;
  BigInt x, y;
};
struct MinskyRun {
  std::vector<MinskyConfiguration> trace;
  enum class Stop { steps, halted, blocked } stop = Stop::steps;
};
std::string to_string(MinskyRun::Stop stop);
// x, y >= 0 (InputError on "--from" otherwise).
MinskyRun run_minsky(const MinskyProgram& program, const MinskyConfiguration& from, std::uint64_t steps);

struct GuardedMachine {
  Machine machine;  // machine.guards holds the formulas, as written to the file
  Guards guards;
  std::vector<StateId> state_of_label;
};
GuardedMachine minsky_to_guarded(const MinskyProgram& program);

// Step-for-step agreement of the two interpreters for `steps` Minsky steps: Minsky
// configuration i equals guarded configuration 2i, and both stop alike. Empty when they agree.
std::string compare_runs(const MinskyProgram& program, const GuardedMachine& guarded, const MinskyConfiguration& from,
                         std::uint64_t steps);

// Programs of the thm-2.3.1 claim.
MinskyProgram minsky_addition();       // x := x + y, y := 0
MinskyProgram minsky_doubling();       // x := 2x
MinskyProgram minsky_multiply(int k);  // x := k x (a constant factor: two counters hold one operand)
MinskyProgram minsky_forever();        // never halts: x grows forever
MinskyProgram minsky_random(std::size_t instructions, support::Rng& rng);

}  // namespace footlab::automata
