#pragma once
/// @file
/// Reading text line by line with bounds, for files given by users: std::getline
/// would grow one line without end on a stream with no newline (/dev/zero), and
/// read on for ever from an endless one.

#include <cstddef>
#include <istream>
#include <stdexcept>
#include <string>

namespace soarsim {

/// A line or the whole input went past its bound.
class LineBoundError : public std::length_error {
 public:
  using std::length_error::length_error;
};

/// Lines of a stream, each at most max_line_bytes and all together at most
/// max_total_bytes (both counting their newlines).
class BoundedLines {
 public:
  BoundedLines(std::istream& in, std::size_t max_line_bytes, std::size_t max_total_bytes)
      : in_(in), max_line_(max_line_bytes), max_total_(max_total_bytes) {}

  /// The next line without its '\n'; false at the end of the input.
  /// @throws LineBoundError when the line or the input is longer than its bound
  bool next(std::string& line) {
    line.clear();
    std::streambuf* buf = in_.rdbuf();
    bool any = false;
    for (;;) {
      const int c = buf->sbumpc();
      if (c == std::char_traits<char>::eof()) return any;
      any = true;
      if (++total_ > max_total_) {
        throw LineBoundError("longer than " + std::to_string(max_total_) + " bytes in all");
      }
      if (c == '\n') return true;
      if (line.size() == max_line_) {
        throw LineBoundError("a line longer than " + std::to_string(max_line_) + " bytes");
      }
      line.push_back(static_cast<char>(c));
    }
  }

 private:
  std::istream& in_;
  std::size_t max_line_;
  std::size_t max_total_;
  std::size_t total_ = 0;
};

}  // namespace soarsim
