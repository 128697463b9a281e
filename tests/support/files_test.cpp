#include <gtest/gtest.h>

#include <filesystem>

#include "support/csv.hpp"
#include "support/error.hpp"
#include "support/files.hpp"
#include "support/yaml.hpp"
#include "tests/cli_runner.hpp"

namespace fs = std::filesystem;
using namespace footlab::support;

using footlab::testing::fresh_dir;

TEST(Files, AtomicWriteLeavesOnlyTheFinalFile) {
  const fs::path dir = fresh_dir("atomic");
  write_file_atomic(dir / "a.txt", "hello");
  write_file_atomic(dir / "a.txt", "world");
  EXPECT_EQ(read_file(dir / "a.txt"), "world");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
  EXPECT_THROW(write_file_atomic(dir / "missing-folder" / "b.txt", "x"), footlab::InputError);
  EXPECT_FALSE(fs::exists(dir / "missing-folder"));
  fs::remove_all(dir);
}

TEST(Files, ReadingAMissingFileNamesIt) {
  try {
    read_file("/nonexistent/footlab.json");
    FAIL();
  } catch (const footlab::InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/footlab.json: no such file");
  }
}

TEST(Csv, QuotesAndRoundTripsNumbers) {
  CsvTable t({"name", "value", "count"});
  t.add_row({std::string("a,b"), 0.1, 3LL});
  t.add_row({std::string("say \"hi\""), 1e-300, -2LL});
  EXPECT_EQ(t.str(), "name,value,count\n\"a,b\",0.1,3\n\"say \"\"hi\"\"\",1e-300,-2\n");
  EXPECT_THROW(t.add_row({1.0}), footlab::InternalError);
  EXPECT_EQ(std::stod(format_number(2.0 / 3.0)), 2.0 / 3.0);
}

TEST(Yaml, ConvertsScalarsAndNamesTheLineOfAnError) {
  const fs::path dir = fresh_dir("yaml");
  write_file_atomic(dir / "ok.yaml", "experiment: e\nseeds: 3\ngrid:\n  a: [1, 2.5, x, true]\n");
  const Json j = read_yaml_file(dir / "ok.yaml");
  EXPECT_EQ(j["seeds"], 3);
  EXPECT_EQ(j["grid"]["a"][1], 2.5);
  EXPECT_EQ(j["grid"]["a"][2], "x");
  EXPECT_EQ(j["grid"]["a"][3], true);
  write_file_atomic(dir / "bad.yaml", "grid:\n  a: [1, 2\n");
  try {
    read_yaml_file(dir / "bad.yaml");
    FAIL();
  } catch (const footlab::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("malformed YAML at line"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}
