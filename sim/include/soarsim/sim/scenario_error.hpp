#pragma once
/// @file
/// The one error type for bad input files (scenarios, conflict cases).

#include <stdexcept>
#include <string>
#include <string_view>

namespace soarsim::sim {

/// A position in an input file, 1-based.
struct SourceMark {
  int line = 1;
  int column = 1;
};

/// Bad input: what() is "FILE:LINE:COL: KEY: what is wrong", the line the CLI
/// prints after "soarsim: error: " before exiting with status 2. With a mark of
/// line 0 (a value from the command line, not a file) it is "WHERE: KEY: ...".
/// Text as one printable line: control characters (a newline, a NUL) as C
/// escapes (\n, \x00); nothing else changes, so it may be applied twice.
std::string printable_line(std::string_view text);

class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(const std::string& file, SourceMark mark, const std::string& key,
                const std::string& message);

  const std::string& file() const { return file_; }
  SourceMark mark() const { return mark_; }
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  SourceMark mark_;
  std::string key_;
  std::string message_;
};

}  // namespace soarsim::sim
