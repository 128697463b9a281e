#include "support/yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>

#include "support/error.hpp"
#include "support/files.hpp"

namespace footlab::support {

namespace {
// yaml-cpp passes any bytes through, nlohmann::json stores them but refuses to write a string
// that is not UTF-8 (type_error 316: a sweep's run key, any output): refused here, where the
// line is known, as malformed YAML.
std::string utf8_text(const YAML::Node& node, std::string text) {
  try {
    (void)Json(text).dump();
  } catch (const Json::type_error&) {
    throw YAML::ParserException(node.Mark(), "not UTF-8 text");
  }
  return text;
}

Json scalar_to_json(const YAML::Node& node) {
  const std::string s = utf8_text(node, node.Scalar());
  if (node.Tag() == "!") return s;  // quoted in the source: keep it a string
  if (s == "true" || s == "True") return true;
  if (s == "false" || s == "False") return false;
  if (s == "null" || s == "~") return nullptr;
  long long i = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), i);
  if (ec == std::errc() && p == s.data() + s.size()) return i;
  double d = 0;
  auto [p2, ec2] = std::from_chars(s.data(), s.data() + s.size(), d);
  if (ec2 == std::errc() && p2 == s.data() + s.size()) return d;
  return s;
}

Json to_json(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null: return nullptr;
    case YAML::NodeType::Scalar: return scalar_to_json(node);
    case YAML::NodeType::Sequence: {
      Json array = Json::array();
      for (const auto& item : node) array.push_back(to_json(item));
      return array;
    }
    case YAML::NodeType::Map: {
      Json object = Json::object();
      for (const auto& kv : node) object[utf8_text(kv.first, kv.first.as<std::string>())] = to_json(kv.second);
      return object;
    }
    default: return nullptr;
  }
}
}  // namespace

Json read_yaml_file(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  try {
    return to_json(YAML::Load(text));
  } catch (const YAML::Exception& e) {
    throw InputError(path.string(), "malformed YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

}  // namespace footlab::support
