#pragma once
// Runs the footlab binary (FOOTLAB_CLI, a compile definition of every test suite) with a
// command line, capturing its exit code, standard output and standard error.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace footlab::testing {

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `arguments` is appended to the binary's path as a shell command line.
inline CliResult run_cli(const std::string& arguments) {
  static int counter = 0;
  const auto base = std::filesystem::temp_directory_path() /
                    ("footlab-cli-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  const std::string out = base.string() + ".out", err = base.string() + ".err";
  const std::string command = std::string(FOOTLAB_CLI) + " " + arguments + " >" + out + " 2>" + err + " </dev/null";
  const int status = std::system(command.c_str());
  CliResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = slurp(out);
  result.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return result;
}

// An empty folder for one test: <temp>/footlab-test-<name>-<pid>, emptied if it exists.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("footlab-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// The one-line error contract: exit code 2, one line on stderr starting "footlab: error: ".
inline bool is_one_line_input_error(const CliResult& r) {
  return r.exit_code == 2 && r.err.rfind("footlab: error: ", 0) == 0 && r.err.find('\n') == r.err.size() - 1;
}

}  // namespace footlab::testing
