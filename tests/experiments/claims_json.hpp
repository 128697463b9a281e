#pragma once
// claims.json compared across runs that must agree except in their timings (thread counts,
// MPI ranks).
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/files.hpp"
#include "support/json.hpp"

namespace footlab::testing {

inline bool is_timing(const std::string& key) {
  static const std::regex timing(R"((^|_)(seconds|ns|time|wall|cpu)(_|$)|seconds|^ns_|_ns$)");
  return std::regex_search(key, timing);
}

// `j` without the keys that hold timings, at every depth.
inline support::Json without_timings(const support::Json& j) {
  if (j.is_object()) {
    support::Json out = support::Json::object();
    for (auto it = j.begin(); it != j.end(); ++it)
      if (!is_timing(it.key())) out[it.key()] = without_timings(it.value());
    return out;
  }
  if (j.is_array()) {
    support::Json out = support::Json::array();
    for (const auto& x : j) out.push_back(without_timings(x));
    return out;
  }
  return j;
}

// The fields of one CSV line ("a,\"b,c\",d"): commas inside quotes do not split.
inline std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted)
      fields.emplace_back();
    else
      fields.back() += c;
  }
  return fields;
}

// A CSV table without its timing columns (by header name).
inline std::string csv_without_timings(const std::string& text) {
  std::istringstream in(text);
  std::string line, out;
  std::vector<bool> keep;
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = csv_fields(line);
    if (keep.empty())
      for (const auto& name : fields) keep.push_back(!is_timing(name));
    for (std::size_t k = 0; k < fields.size(); ++k)
      if (k >= keep.size() || keep[k]) out += fields[k] + ",";
    out += "\n";
  }
  return out;
}

// Two report folders of the same claims agree: the same ids in the same order, the same
// verdicts, and the same measured values and CSV artifacts once the timings are removed.
inline void expect_same_claims(const std::filesystem::path& one, const std::filesystem::path& two,
                               std::size_t claims) {
  const support::Json a = support::Json::parse(support::read_file(one / "claims.json"));
  const support::Json b = support::Json::parse(support::read_file(two / "claims.json"));
  ASSERT_EQ(a["claims"].size(), claims);
  ASSERT_EQ(b["claims"].size(), claims);
  for (std::size_t i = 0; i < claims; ++i) {
    const support::Json& x = a["claims"][i];
    const support::Json& y = b["claims"][i];
    const std::string id = x["id"];
    ASSERT_EQ(id, y["id"].get<std::string>());
    EXPECT_EQ(x["verdict"], y["verdict"]) << id;
    EXPECT_EQ(without_timings(x["measured"]), without_timings(y["measured"])) << id;
    std::size_t csvs = 0;
    for (const auto& artifact : x["artifacts"]) {
      const std::string name = artifact;
      if (std::filesystem::path(name).extension() != ".csv") continue;
      ++csvs;
      EXPECT_EQ(csv_without_timings(support::read_file(one / id / name)),
                csv_without_timings(support::read_file(two / id / name)))
          << id << "/" << name;
    }
    EXPECT_GT(csvs + without_timings(x["measured"]).size(), 0u) << id << ": nothing to compare";
  }
}

}  // namespace footlab::testing
