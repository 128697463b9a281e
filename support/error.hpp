#pragma once
// Errors of footlab. Bad input names its file or flag (CLI exit code 2); a broken internal
// invariant is an InternalError (exit code 3).
#include <concepts>
#include <stdexcept>
#include <string>
#include <utility>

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

// Throws InternalError with `what` unless `condition` holds. The message is made only when it
// is thrown: a literal stays a pointer until then, and a message put together from values is
// given as a function that returns it, `ensure(ok, [&] { return "row of " + std::to_string(n); })`.
inline void ensure(bool condition, const char* what) {
  if (!condition) [[unlikely]]
    throw InternalError(what);
}
inline void ensure(bool condition, const std::string& what) {
  if (!condition) [[unlikely]]
    throw InternalError(what);
}
template <std::invocable MakeMessage>
inline void ensure(bool condition, MakeMessage&& what) {
  if (!condition) [[unlikely]]
    throw InternalError(std::string(std::forward<MakeMessage>(what)()));
}

}  // namespace footlab
