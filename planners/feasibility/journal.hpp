#pragma once
// A log of the values of C in the order Algorithm 1 asks for them, so that a build killed after
// days resumes where it stopped: restarted with the same parameters, the approximation asks for
// the same points in the same order (it is deterministic given its seed and the values), the
// logged values are replayed and only the rest is computed.
//
// File: the line "footlab-feasibility-journal 1", one line of JSON (the build's parameters, which
// a resume must match), then records of m + V little-endian doubles (the point, its V values:
// V = 1, the value of C, or the components of C for BuildTarget::terms, which the parameters
// name), each flushed as soon as it is computed; a torn record at the end (a kill mid-write)
// is dropped.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace footlab::planners::feasibility {

class EvaluationJournal {
 public:
  // Opens or creates the journal; InputError if it exists with other parameters or is not one.
  EvaluationJournal(const std::filesystem::path& path, std::size_t dimension, const std::string& parameters,
                    std::size_t values_per_record = 1);
  ~EvaluationJournal();
  EvaluationJournal(const EvaluationJournal&) = delete;
  EvaluationJournal& operator=(const EvaluationJournal&) = delete;

  std::size_t logged() const { return values_.size() / v_; }  // records in the file
  std::size_t replayed() const { return cursor_; }            // records handed back so far
  // The next logged values (V of them) if a record is left (InputError naming the record if
  // its point differs from x: the file was edited or the code changed), else false.
  bool replay(const double* x, double* values);
  bool replay(const double* x, double& value) { return replay(x, &value); }  // V = 1
  void append(const double* x, const double* values);
  void append(const double* x, double value) { append(x, &value); }  // V = 1

 private:
  std::filesystem::path path_;
  std::size_t m_, v_;
  std::vector<double> points_, values_;
  std::size_t cursor_ = 0;
  std::FILE* file_ = nullptr;
};

}  // namespace footlab::planners::feasibility
