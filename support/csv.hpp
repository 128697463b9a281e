#pragma once
// CSV tables: a header and rows of cells, numbers written so that they read back exactly.
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

namespace footlab::support {

// Shortest decimal text that reads back to the same double.
std::string format_number(double value);

class CsvTable {
 public:
  using Cell = std::variant<std::string, double, long long>;
  explicit CsvTable(std::vector<std::string> header);

  void add_row(std::vector<Cell> cells);  // InternalError if the width differs from the header
  std::size_t rows() const { return rows_.size(); }
  std::string str() const;
  void write(const std::filesystem::path& path) const;  // atomic

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<Cell>> rows_;
};

}  // namespace footlab::support
