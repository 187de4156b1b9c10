// Status: the result of an operation that can fail on data (a malformed file, a bad frame).
// Programmer errors assert; data errors return a Status with a message for the user.
#pragma once

#include <string>
#include <utility>

namespace asu {

class Status {
 public:
  static Status Ok() { return Status(); }
  static Status Error(std::string message) { return Status(std::move(message)); }

  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const std::string& message() const { return message_; }

 private:
  Status() = default;
  explicit Status(std::string message) : ok_(false), message_(std::move(message)) {}
  bool ok_ = true;
  std::string message_;
};

}  // namespace asu
