#include "planners/feasibility/journal.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>

#include "support/error.hpp"

namespace footlab::planners::feasibility {

namespace {
constexpr const char* kMagic = "footlab-feasibility-journal 1";
}

EvaluationJournal::EvaluationJournal(const std::filesystem::path& path, std::size_t dimension,
                                     const std::string& parameters, std::size_t values_per_record)
    : path_(path), m_(dimension), v_(values_per_record) {
  ensure(v_ >= 1, "EvaluationJournal: at least one value per record");
  ensure(parameters.find('\n') == std::string::npos, "EvaluationJournal: parameters must be one line");
  const std::string head = std::string(kMagic) + "\n" + parameters + "\n";
  if (std::filesystem::exists(path)) {
    std::ifstream in(path, std::ios::binary);
    std::string magic, line;
    std::getline(in, magic);
    std::getline(in, line);
    if (!in || magic != kMagic) throw InputError(path.string(), "not a footlab feasibility journal");
    if (line != parameters)
      throw InputError(path.string(), "journal of a build with other parameters (" + line + "); remove it or use --journal");
    const std::size_t record = (m_ + v_) * sizeof(double);
    std::vector<double> buffer(m_ + v_);
    while (in.read(reinterpret_cast<char*>(buffer.data()), static_cast<std::streamsize>(record))) {
      points_.insert(points_.end(), buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(m_));
      values_.insert(values_.end(), buffer.begin() + static_cast<std::ptrdiff_t>(m_), buffer.end());
    }
    // Drop a torn record, then append after the last whole one.
    std::filesystem::resize_file(path, head.size() + logged() * record);
    file_ = std::fopen(path.c_str(), "ab");
  } else {
    file_ = std::fopen(path.c_str(), "wb");
    if (file_ && std::fwrite(head.data(), 1, head.size(), file_) != head.size()) throw InputError(path.string(), "cannot write");
  }
  if (!file_) throw InputError(path.string(), "cannot open for writing");
  std::fflush(file_);
}

EvaluationJournal::~EvaluationJournal() {
  if (file_) std::fclose(file_);
}

bool EvaluationJournal::replay(const double* x, double* values) {
  if (cursor_ >= logged()) return false;
  // The parameters line matched, so a record for another point is a file edited or damaged by
  // hand (or written by another version of footlab): bad input, named, not a broken invariant.
  if (std::memcmp(&points_[cursor_ * m_], x, m_ * sizeof(double)) != 0)
    throw InputError(path_.string() + ": record " + std::to_string(cursor_),
                     "not the point this build asks for (edited file, or another version of footlab); remove the journal");
  std::copy_n(&values_[cursor_ * v_], v_, values);
  ++cursor_;
  return true;
}

void EvaluationJournal::append(const double* x, const double* values) {
  std::vector<double> record(x, x + m_);
  record.insert(record.end(), values, values + v_);
  if (std::fwrite(record.data(), sizeof(double), record.size(), file_) != record.size() || std::fflush(file_) != 0)
    throw InputError(path_.string(), "cannot append to the journal");
}

}  // namespace footlab::planners::feasibility
