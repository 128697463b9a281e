#pragma once
// `footlab 2cm reach --engine fourvec` (Thm 2.3.2, App. B), called from the reach command of
// experiments/cli_automata.cpp, and the --explicit option shared by the 2cm commands that
// print witnesses.
#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

#include "automata/witness.hpp"

namespace footlab::experiments {

// Witnesses are printed compressed; --explicit also prints the expanded walk, refused (an
// InputError naming --explicit-limit) beyond --explicit-limit transitions.
struct ExplicitOption {
  bool on = false;
  std::uint64_t limit = 1'000'000;
  void add_to(CLI::App& command);
  // The expanded walk as JSON tuples [from, dx, dy, to].
  support::Json walk(const automata::Machine& machine, const automata::Witness& witness) const;
};

void run_reach_fourvec(const std::string& machine, const std::string& from, const std::string& to, bool json);

}  // namespace footlab::experiments
