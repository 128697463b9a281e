#pragma once
// One fuzz target per input format: LLVMFuzzerTestOneInput hands the bytes to the format's
// reader as a file, since every reader takes a path (to name it in its errors). The contract
// under test is the CLI's: bad input raises footlab::InputError (one line, exit 2); anything else
// that escapes — another exception, a crash, a sanitizer report, a hang — is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/error.hpp"

namespace footlab::fuzz {

template <class Reader>
int read_as_file(const std::uint8_t* data, std::size_t size, const char* extension, Reader&& reader) {
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("footlab-fuzz-" + std::to_string(::getpid()) + extension);
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    reader(file);
  } catch (const InputError&) {
    // The documented answer to bad input.
  }
  return 0;
}

}  // namespace footlab::fuzz
