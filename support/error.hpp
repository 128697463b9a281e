#pragma once
// Errors of footlab. Bad input names its file or flag (CLI exit code 2); a broken internal
// invariant is an InternalError (exit code 3).
#include <stdexcept>
#include <string>

namespace footlab {

// Input that cannot be accepted: `where` is a file and field ("machine.json: transitions[3][1]")
// or a flag ("--dL"); `what` says what is wrong with it.
class InputError : public std::runtime_error {
 public:
  InputError(std::string where, std::string what)
      : std::runtime_error(where + ": " + what), where_(std::move(where)) {}
  const std::string& where() const { return where_; }

 private:
  std::string where_;
};

// A result that failed its own check, or code reached where it must not be.
class InternalError : public std::runtime_error {
 public:
  explicit InternalError(const std::string& what) : std::runtime_error(what) {}
};

// Throws InternalError with `what` unless `condition` holds.
inline void ensure(bool condition, const std::string& what) {
  if (!condition) throw InternalError(what);
}

}  // namespace footlab
