#include "support/output_paths.hpp"

#include <system_error>

#include "support/error.hpp"

namespace footlab::support {

namespace fs = std::filesystem;

fs::path beside(const fs::path& path, std::string_view extension) {
  if (path.empty()) return {};
  fs::path side = path;
  side.replace_extension(extension);
  return side;
}

namespace {

// The path a file lands on: absolute, normal, with the symbolic links of its existing part followed.
fs::path landing_path(const fs::path& path) {
  std::error_code ec;
  fs::path absolute = fs::absolute(path, ec);
  if (ec) absolute = path;
  fs::path resolved = fs::weakly_canonical(absolute, ec);
  return ec ? absolute.lexically_normal() : resolved;
}

bool same_file(const fs::path& a, const fs::path& b) {
  if (landing_path(a) == landing_path(b)) return true;
  std::error_code ec;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);  // hard links
}

}  // namespace

void ensure_outputs_writable(const std::vector<Output>& outputs) {
  for (const Output& o : outputs) {
    if (o.path.empty()) continue;
    const fs::path folder = o.path.has_parent_path() ? o.path.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
      throw InputError(o.name, "writes " + o.path.string() + ", but its folder " + folder.string() +
                                   " does not exist: nothing written");
  }
  for (std::size_t j = 0; j < outputs.size(); ++j) {
    if (outputs[j].path.empty()) continue;
    for (std::size_t i = 0; i < j; ++i) {
      if (outputs[i].path.empty() || !same_file(outputs[i].path, outputs[j].path)) continue;
      throw InputError(outputs[j].name, "writes " + outputs[j].path.string() + ", the file of " + outputs[i].name +
                                            ": two outputs on one path, nothing written");
    }
  }
}

}  // namespace footlab::support
