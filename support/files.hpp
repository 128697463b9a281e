#pragma once
// Output files are written under a temporary name and renamed into place, so a failure never
// leaves a partial file behind.
#include <filesystem>
#include <string>
#include <string_view>

namespace footlab::support {

// Writes `content` to `path` atomically (temporary file in the same folder, fsync, rename).
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

// Reads a whole file; InputError naming the file when it cannot be read.
std::string read_file(const std::filesystem::path& path);

// Creates `dir` and its parents; InputError naming it when that fails.
void make_directories(const std::filesystem::path& dir);

}  // namespace footlab::support
