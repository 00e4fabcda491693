#pragma once
// Error types of the core. Bad input is reported by throwing one of these with
// a message that names the file (or parameter) and the problem; callers at the
// edge (CLI, GUI) catch them and show the message. Non-fatal outcomes of an
// algorithm (no object, no grasp, ...) are *statuses* in result structs, not
// exceptions.
#include <stdexcept>
#include <string>

namespace gw {

/// Base of every error the core throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file is missing, unreadable, malformed or of an unsupported version.
/// The message starts with the file path.
class InputError : public Error {
 public:
  InputError(const std::string& path, const std::string& problem)
      : Error(path + ": " + problem), path_(path) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// A parameter value is unknown, of the wrong type or out of its range.
class ParameterError : public Error {
 public:
  using Error::Error;
};

/// The components of a task are wired inconsistently (missing port, wrong type).
class WiringError : public Error {
 public:
  using Error::Error;
};

}  // namespace gw
