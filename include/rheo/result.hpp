#pragma once
/// \file
/// Fallible creation (parsing, I/O, validation) returns a Result; the step
/// itself never fails. Messages are one line and name the file, line or key.

#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace rheo {

/// A one-line, user-facing error message ("file.toml:12: key 'k1': must be > 0").
struct Error {
  std::string message;
};

/// Either a value or an Error.
template <class T>
class Result {
 public:
  Result(T value) : v_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
  Result(Error error) : v_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() & { return std::get<0>(v_); }
  const T& value() const& { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  const Error& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

/// Result of an operation with no value.
using Status = Result<std::monostate>;
inline Status okStatus() { return std::monostate{}; }

}  // namespace rheo
