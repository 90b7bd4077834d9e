#pragma once
// Expected failures in the AR module (unreadable session, missing video frame, bad calibration)
// come back as values carrying a message a person can act on; no exception leaves the module.

#include <optional>
#include <string>
#include <utility>

namespace posable::ar {

/// Success, or a failure with a message that names the file and the problem.
class Status {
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
  [[nodiscard]] const std::string& message() const { return message_; }

 private:
  bool ok_ = true;
  std::string message_;
};

/// A value, or a failure message.
template <class T>
class Result {
 public:
  Result(T value) : value_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
  static Result failure(std::string message) { return Result(std::move(message), 0); }
  [[nodiscard]] bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  [[nodiscard]] const std::string& message() const { return message_; }
  [[nodiscard]] T& value() { return *value_; }
  [[nodiscard]] const T& value() const { return *value_; }
  [[nodiscard]] Status status() const { return ok() ? Status() : Status::failure(message_); }

 private:
  Result(std::string message, int /*tag*/) : message_(std::move(message)) {}
  std::optional<T> value_;
  std::string message_;
};

}  // namespace posable::ar
