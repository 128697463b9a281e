#pragma once
// `footlab 2cm reach --engine fourvec` (Thm 2.3.2, App. B), called from the reach command of
// experiments/cli_automata.cpp.
#include <string>

namespace footlab::experiments {

void run_reach_fourvec(const std::string& machine, const std::string& from, const std::string& to, bool json);

}  // namespace footlab::experiments
