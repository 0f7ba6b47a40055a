#pragma once
// Load-time errors: one line naming the file, line and what is wrong. Thrown only
// from configure/load paths, never from a control cycle.

#include <stdexcept>
#include <string>

namespace handjog {

// Bad input from a file, a frame or the command line (exit code 2).
class InputError : public std::runtime_error {
 public:
  // file may be empty (command line); line <= 0 means "no line".
  InputError(const std::string& file, int line, const std::string& what)
      : std::runtime_error(Format(file, line, what)) {}
  explicit InputError(const std::string& what) : std::runtime_error(what) {}

 private:
  static std::string Format(const std::string& file, int line, const std::string& what) {
    std::string s = file;
    if (line > 0) s += ":" + std::to_string(line);
    if (!s.empty()) s += ": ";
    return s + what;
  }
};

// The environment failed us: a directory that cannot be written, a port that cannot be
// bound, no OpenGL (exit code 3). Not the user's input, and not a verdict.
class EnvironmentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace handjog
