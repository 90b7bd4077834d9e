#pragma once
// The one way expected failures (an unreadable or hostile file, a full disk, a failed solve, lost
// tracking) travel across a module's API: a value, or a message a person can act on. Programmer
// errors are assertions, and no exception crosses a module's API or a thread.
//
// Both types are [[nodiscard]]: a failure can't be dropped without the compiler saying so.
// Thread-safe: plain values.

#include <cassert>
#include <optional>
#include <string>
#include <utility>

namespace posable {

/// Success, or a failure with a message that names the file (or thing) and the problem.
class [[nodiscard]] Status {
 public:
  Status() = default;
  static Status failure(std::string message) {
    Status s;
    s.message_ = std::move(message);
    s.ok_ = false;
    return s;
  }
  [[nodiscard]] bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  /// Empty on success.
  [[nodiscard]] const std::string& message() const { return message_; }

 private:
  bool ok_ = true;
  std::string message_;
};

/// A value, or a failure message.
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
  static Result failure(std::string message) { return Result(std::move(message), 0); }
  /// The failure of `status`, which must not be ok.
  static Result failure(const Status& status) {
    assert(!status.ok());
    return failure(status.message());
  }
  [[nodiscard]] bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  /// Empty on success.
  [[nodiscard]] const std::string& message() const { return message_; }
  /// The value; only on success.
  [[nodiscard]] T& value() & {
    assert(ok());
    return *value_;
  }
  [[nodiscard]] const T& value() const& {
    assert(ok());
    return *value_;
  }
  [[nodiscard]] T&& value() && {
    assert(ok());
    return std::move(*value_);
  }
  [[nodiscard]] Status status() const { return ok() ? Status() : Status::failure(message_); }

 private:
  Result(std::string message, int /*tag*/) : message_(std::move(message)) {}
  std::optional<T> value_;
  std::string message_;
};

}  // namespace posable
