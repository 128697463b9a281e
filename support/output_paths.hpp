#pragma once
// The files a command is about to write, gathered before it writes any of them, so that two
// outputs that would land on the same path (a flag's file, or a side file such as TRAJ.json
// beside TRAJ.csv) are refused instead of one silently replacing the other, and so is an output
// whose folder does not exist (instead of failing after the others are written).
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace footlab::support {

// The side file of `path` with another extension: beside("run.csv", ".json") is "run.json";
// empty when `path` is (no file, no side file).
std::filesystem::path beside(const std::filesystem::path& path, std::string_view extension);

// One file a command writes: `name` says which flag asks for it ("--traj", "--traj's TRAJ.json").
struct Output {
  std::string name;
  std::filesystem::path path;  // empty: the flag was not given, nothing is written
};

// InputError naming the first output whose folder is not an existing folder, or the later of two
// outputs that land on the same file (the same path once made absolute, "." and ".." and
// symbolic links resolved, or the same existing file).
void ensure_outputs_writable(const std::vector<Output>& outputs);

}  // namespace footlab::support
