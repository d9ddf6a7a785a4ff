#pragma once
// A fresh temporary folder for one test, removed when the test ends.

#include <filesystem>
#include <string>

namespace soarsim::test {

class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  /// Writes text to name in the folder; returns its path.
  std::string write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

/// Output of a shell command: exit status, stdout and stderr.
struct CommandResult {
  int status = -1;
  std::string out;
  std::string err;
};

/// Runs a shell command line in folder dir.
CommandResult run_command(const std::string& command_line, const std::filesystem::path& dir);

/// A whole file's text ("" if it cannot be read).
std::string read_text(const std::filesystem::path& path);

/// Number of lines in text (a last line without newline counts).
int line_count(const std::string& text);

}  // namespace soarsim::test
