#include "support/csv.hpp"

#include <charconv>
#include <cmath>

#include "support/error.hpp"
#include "support/files.hpp"

namespace footlab::support {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

namespace {
std::string quote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}
std::string cell_text(const CsvTable::Cell& cell) {
  if (auto s = std::get_if<std::string>(&cell)) return quote(*s);
  if (auto d = std::get_if<double>(&cell)) return format_number(*d);
  return std::to_string(std::get<long long>(cell));
}
}  // namespace

CsvTable::CsvTable(std::vector<std::string> header) : header_(std::move(header)) {}

void CsvTable::add_row(std::vector<Cell> cells) {
  ensure(cells.size() == header_.size(), [&] {
    return "CsvTable: row of " + std::to_string(cells.size()) + " cells for a header of " + std::to_string(header_.size());
  });
  rows_.push_back(std::move(cells));
}

std::string CsvTable::str() const {
  std::string out;
  for (size_t i = 0; i < header_.size(); ++i) {
    if (i) out += ',';
    out += quote(header_[i]);
  }
  out += '\n';
  for (const auto& row : rows_) {
    for (size_t i = 0; i < row.size(); ++i) {
      if (i) out += ',';
      out += cell_text(row[i]);
    }
    out += '\n';
  }
  return out;
}

void CsvTable::write(const std::filesystem::path& path) const { write_file_atomic(path, str()); }

}  // namespace footlab::support
