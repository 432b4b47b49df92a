#pragma once
/// \file
/// The one error style outside the core: a function that can fail returns `Result<T>`, either
/// the value or an `Error` whose message says what was wrong (naming the file, line, key,
/// option or column where there is one), ready to print after "tmbs <command>: ". The core
/// itself reports failures as `tmbs::Status` values and never builds strings.

#include <string>
#include <utility>
#include <variant>

namespace tmbs {

/// What went wrong, in words for the user.
struct Error {
  std::string message;
};

/// A value of type T or an Error.
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::in_place_index<0>, std::move(value)) {}      // NOLINT: implicit
  Result(Error error) : state_(std::in_place_index<1>, std::move(error)) {}  // NOLINT: implicit

  bool ok() const { return state_.index() == 0; }
  explicit operator bool() const { return ok(); }

  /// The value; only when ok().
  T& value() & { return std::get<0>(state_); }
  const T& value() const& { return std::get<0>(state_); }
  T&& value() && { return std::get<0>(std::move(state_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  /// The error; only when !ok().
  const Error& error() const { return std::get<1>(state_); }
  /// The error's message; only when !ok().
  const std::string& message() const { return error().message; }

 private:
  std::variant<T, Error> state_;
};

/// Success or an Error, for functions with no value to return.
template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(Error error) : error_(std::move(error)), ok_(false) {}  // NOLINT: implicit

  bool ok() const { return ok_; }
  explicit operator bool() const { return ok(); }
  const Error& error() const { return error_; }
  const std::string& message() const { return error_.message; }

 private:
  Error error_;
  bool ok_ = true;
};

/// Success of a Result<void>.
inline Result<void> success() { return {}; }

}  // namespace tmbs
