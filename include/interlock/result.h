// result.h — expected failures travel as values (draco's StatusOr, std::expected's interface).
//
// A stage returns Result<T>: either its value or an Error. Exceptions never cross a stage
// boundary; the adapters in src/io and src/cgal catch what their libraries throw.
#pragma once

#include <cstdlib>
#include <string>
#include <utility>
#include <variant>

namespace interlock {

/// Classes of expected failure. Each maps to one process exit code (exit_code()).
enum class ErrorCode {
  InvalidArgument,  ///< a bad option value (exit 1)
  InvalidInput,     ///< the input file is unreadable or not a valid solid (exit 2)
  NoSolution,       ///< no interlocking layout found within the budget (exit 3)
  GeometryFailure,  ///< CSG or another geometric step failed (exit 3)
  OutputFailure,    ///< cannot write the output (exit 4)
  Internal,         ///< a bug: an invariant was broken (exit 5)
};

struct Error {
  ErrorCode code = ErrorCode::Internal;
  std::string message;  ///< one line; for input errors it starts with the file name
};

/// Process exit code of an error class; documented in --help and the README.
inline int exit_code(ErrorCode code) {
  switch (code) {
    case ErrorCode::InvalidArgument: return 1;
    case ErrorCode::InvalidInput: return 2;
    case ErrorCode::NoSolution: return 3;
    case ErrorCode::GeometryFailure: return 3;
    case ErrorCode::OutputFailure: return 4;
    case ErrorCode::Internal: return 5;
  }
  return 5;
}

/// Holds a T or an Error.
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : data_(std::move(value)) {}          // NOLINT: implicit by design
  Result(Error error) : data_(std::move(error)) {}      // NOLINT: implicit by design
  bool has_value() const { return data_.index() == 0; }
  explicit operator bool() const { return has_value(); }
  T& value() & { return std::get<0>(data_); }
  const T& value() const& { return std::get<0>(data_); }
  T&& value() && { return std::get<0>(std::move(data_)); }
  const Error& error() const { return std::get<1>(data_); }

 private:
  std::variant<T, Error> data_;
};

/// Result<void>: success or an Error.
struct Ok {};
using Status = Result<Ok>;

inline Error make_error(ErrorCode code, std::string message) {
  return Error{code, std::move(message)};
}

}  // namespace interlock

#define INTERLOCK_CONCAT_INNER(a, b) a##b
#define INTERLOCK_CONCAT(a, b) INTERLOCK_CONCAT_INNER(a, b)

/// INTERLOCK_TRY(auto x, expr): evaluates expr (a Result); returns its error, or binds its value.
#define INTERLOCK_TRY(lhs, expr) INTERLOCK_TRY_IMPL(INTERLOCK_CONCAT(try_result_, __LINE__), lhs, expr)
#define INTERLOCK_TRY_IMPL(tmp, lhs, expr) \
  auto tmp = (expr);                       \
  if (!tmp.has_value()) return tmp.error(); \
  lhs = std::move(tmp).value()

/// INTERLOCK_ASSERT(cond, msg): a broken invariant is a bug; print file:line and abort.
#define INTERLOCK_ASSERT(cond, msg)                                                        \
  do {                                                                                     \
    if (!(cond)) ::interlock::detail_assert_fail(__FILE__, __LINE__, #cond, (msg));        \
  } while (0)

namespace interlock {
[[noreturn]] void detail_assert_fail(const char* file, int line, const char* cond, const char* msg);
}
