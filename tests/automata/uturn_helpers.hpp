#pragma once
// Small machines written inline for the Automata II tests.
#include <filesystem>
#include <string>
#include <unistd.h>

#include "automata/machine.hpp"
#include "support/files.hpp"
#include "support/json.hpp"

namespace footlab::automata::testing {

inline Machine machine_from_text(const std::string& text) {
  const support::Json doc = support::parse_json(text, "test");
  return machine_from_json(support::JsonField(doc, "test.json"));
}

// Writes `text` to a fresh temporary file and returns its path.
inline std::string temp_file(const std::string& name, const std::string& text) {
  static int counter = 0;
  const auto path = std::filesystem::temp_directory_path() /
                    ("footlab-a2-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + "-" + name);
  support::write_file_atomic(path, text);
  return path.string();
}

// One state, fixed by the involution, with unit steps in the four directions (universal).
inline const char* kFourSteps = R"({"states": ["q"], "transitions": [["q",1,0,"q"],["q",-1,0,"q"],["q",0,1,"q"],["q",0,-1,"q"]], "uturn": {"q": "q"}})";

}  // namespace footlab::automata::testing
