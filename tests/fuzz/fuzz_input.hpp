#pragma once
// One fuzz target per input format: LLVMFuzzerTestOneInput hands the bytes to the format's
// reader as a file, since every reader takes a path (to name it in its errors). The contract
// under test is the CLI's: bad input raises footlab::InputError (one line, exit 2); anything else
// that escapes — another exception, a crash, a sanitizer report, a hang — is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/error.hpp"

namespace footlab::fuzz {

// A folder of this process for the input file and whatever the reader writes next to it
// (`sweep merge` writes a folder, the journals are truncated and appended to).
// Removed when the process exits (CTest runs the replays in every build).
inline const std::filesystem::path& scratch_dir() {
  struct Scratch {
    std::filesystem::path dir = std::filesystem::temp_directory_path() / ("footlab-fuzz-" + std::to_string(::getpid()));
    Scratch() { std::filesystem::create_directories(dir); }
    ~Scratch() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  };
  static const Scratch scratch;
  return scratch.dir;
}

// The bytes as scratch_dir()/file_name (the name the reader expects, e.g. runs.jsonl), then the
// reader on that path; InputError is the documented answer to bad input, anything else escapes.
template <class Reader>
int read_as_file(const std::uint8_t* data, std::size_t size, const char* file_name, Reader&& reader) {
  const std::filesystem::path file = scratch_dir() / file_name;
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    reader(file);
  } catch (const InputError& e) {
    // The documented answer to bad input; FOOTLAB_FUZZ_VERBOSE=1 prints it (to see which seeds
    // of a corpus a reader accepts).
    if (std::getenv("FOOTLAB_FUZZ_VERBOSE")) std::fprintf(stderr, "refused: %s\n", e.what());
  }
  return 0;
}

// A file of the source tree (the fixtures that a format is read against: the machine of a
// witness, of an involution).
inline std::filesystem::path source_file(const char* relative) { return std::filesystem::path(FOOTLAB_SOURCE_DIR) / relative; }

}  // namespace footlab::fuzz
