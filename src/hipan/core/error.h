// errors with exit codes: a usage error (bad command line or argument) exits 2,
// a runtime error (unreadable or malformed input, failed computation) exits 1.
#pragma once

#include <stdexcept>
#include <string>

namespace hipan {

/// A runtime failure: the message names the file, the field and the expected form.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
  virtual int exit_code() const { return 1; }
};

/// A usage error: something the user asked for cannot be done as asked.
class UsageError : public Error {
 public:
  explicit UsageError(const std::string& message) : Error(message) {}
  int exit_code() const override { return 2; }
};

/// Throws Error(where + ": " + what) unless cond holds.
void require(bool cond, const std::string& where, const std::string& what);

}  // namespace hipan
