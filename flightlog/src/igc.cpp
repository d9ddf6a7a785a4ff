#include "soarsim/flightlog/igc.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include "soarsim/common/bounded_lines.hpp"

namespace soarsim::flightlog {
namespace {

constexpr double kHalfDay_s = 43200.0;
constexpr double kDay_s = 86400.0;
constexpr std::size_t kBRecordLength = 35;  ///< B, time, position, validity, two altitudes
/// IGC lines are at most 76 characters (a B record with its extensions a little
/// more): a longer one is not IGC. A day's flight at 1 s is a few MiB.
constexpr std::size_t kMaxIgcLineBytes = 4096;
constexpr std::size_t kMaxIgcFileBytes = std::size_t{256} << 20;

class LineReader {
 public:
  LineReader(const std::string& name, std::size_t line) : name_(name), line_(line) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw IgcError(name_ + ":" + std::to_string(line_) + ": " + what);
  }

  /// The digits text[pos, pos + n) as a number; fails naming `what` otherwise.
  long digits(std::string_view text, std::size_t pos, std::size_t n, const char* what) const {
    if (pos + n > text.size()) fail(std::string("line too short for ") + what);
    long v = 0;
    for (std::size_t i = pos; i < pos + n; ++i) {
      if (!std::isdigit(static_cast<unsigned char>(text[i]))) {
        fail(std::string(what) + " is not a number: '" + std::string(text.substr(pos, n)) + "'");
      }
      v = v * 10 + (text[i] - '0');
    }
    return v;
  }

  /// A signed altitude field (the specification allows a leading minus).
  long altitude(std::string_view text, std::size_t pos, std::size_t n, const char* what) const {
    if (pos < text.size() && text[pos] == '-') return -digits(text, pos + 1, n - 1, what);
    return digits(text, pos, n, what);
  }

  std::size_t line() const { return line_; }

 private:
  const std::string& name_;
  std::size_t line_;
};

int full_year(long yy) { return static_cast<int>(yy < 80 ? 2000 + yy : 1900 + yy); }

IgcDate read_date(const LineReader& r, std::string_view rest) {
  // "ddmmyy" (the older form) or "DATE:ddmmyy[,nn]" (the newer).
  if (rest.substr(0, 5) == "DATE:") rest.remove_prefix(5);
  while (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
  const long d = r.digits(rest, 0, 2, "HFDTE day"), m = r.digits(rest, 2, 2, "HFDTE month");
  const long y = r.digits(rest, 4, 2, "HFDTE year");
  if (d < 1 || d > 31 || m < 1 || m > 12) r.fail("HFDTE date out of range: '" + std::string(rest) + "'");
  return IgcDate{full_year(y), static_cast<int>(m), static_cast<int>(d)};
}

void read_h(const LineReader& r, std::string_view line, IgcFile& file) {
  if (line.size() < 5) r.fail("H record too short");
  const std::string code(line.substr(2, 3));
  const std::string_view rest = line.substr(5);
  if (code == "DTE") file.date = read_date(r, rest);
  const std::size_t colon = rest.find(':');
  std::string value(colon == std::string_view::npos ? rest : rest.substr(colon + 1));
  value.erase(0, value.find_first_not_of(' '));
  value.erase(value.find_last_not_of(' ') + 1);
  file.headers.emplace(code, value);
}

void read_i(const LineReader& r, std::string_view line, IgcFile& file) {
  const long n = r.digits(line, 1, 2, "I record count");
  if (line.size() != 3 + 7 * static_cast<std::size_t>(n)) {
    r.fail("I record declares " + std::to_string(n) + " extensions but is " + std::to_string(line.size()) +
           " characters long (expected " + std::to_string(3 + 7 * n) + ")");
  }
  file.extensions.clear();
  for (long k = 0; k < n; ++k) {
    const std::size_t at = 3 + 7 * static_cast<std::size_t>(k);
    IgcExtension e{std::string(line.substr(at + 4, 3)), static_cast<int>(r.digits(line, at, 2, "I record start byte")),
                   static_cast<int>(r.digits(line, at + 2, 2, "I record end byte"))};
    if (e.first_byte <= static_cast<int>(kBRecordLength) || e.last_byte < e.first_byte) {
      r.fail("I record extension " + e.code + " has bytes " + std::to_string(e.first_byte) + " to " +
             std::to_string(e.last_byte) + " (must follow byte 35, first <= last)");
    }
    file.extensions.push_back(std::move(e));
  }
}

std::optional<std::int64_t> extension_value(std::string_view line, const IgcExtension& e) {
  const auto first = static_cast<std::size_t>(e.first_byte - 1), n = static_cast<std::size_t>(e.digits());
  if (first + n > line.size()) return std::nullopt;
  std::int64_t v = 0;
  std::size_t i = first;
  const bool negative = line[i] == '-';
  if (negative) ++i;
  if (i == first + n) return std::nullopt;
  for (; i < first + n; ++i) {
    if (!std::isdigit(static_cast<unsigned char>(line[i]))) return std::nullopt;
    v = v * 10 + (line[i] - '0');
  }
  return negative ? -v : v;
}

double angle_deg(const LineReader& r, std::string_view line, std::size_t at, std::size_t degree_digits,
                 char positive, char negative, const char* what, long max_deg) {
  const long deg = r.digits(line, at, degree_digits, what);
  const long milli_minutes = r.digits(line, at + degree_digits, 5, what);
  const char hemisphere = line[at + degree_digits + 5];
  if (hemisphere != positive && hemisphere != negative) {
    r.fail(std::string(what) + " hemisphere is '" + std::string(1, hemisphere) + "', not " + positive + " or " +
           negative);
  }
  if (milli_minutes >= 60000 || deg > max_deg || (deg == max_deg && milli_minutes > 0)) {
    r.fail(std::string(what) + " out of range: '" + std::string(line.substr(at, degree_digits + 6)) + "'");
  }
  const double v = static_cast<double>(deg) + static_cast<double>(milli_minutes) / 60000.0;
  return hemisphere == negative ? -v : v;
}

/// Reads a B record; the time of day (s) and validity come back through the fix.
struct RawFix {
  IgcFix fix;
  double time_of_day_s = 0.0;
  bool valid = true;
};

RawFix read_b(const LineReader& r, std::string_view line, const IgcFile& file) {
  if (line.size() < kBRecordLength) {
    r.fail("B record is " + std::to_string(line.size()) + " characters long (at least 35 expected)");
  }
  RawFix raw;
  const long h = r.digits(line, 1, 2, "B record hour"), m = r.digits(line, 3, 2, "B record minute");
  const long s = r.digits(line, 5, 2, "B record second");
  if (h > 23 || m > 59 || s > 59) r.fail("B record time out of range: '" + std::string(line.substr(1, 6)) + "'");
  raw.time_of_day_s = static_cast<double>(h * 3600 + m * 60 + s);
  raw.fix.latitude_deg = angle_deg(r, line, 7, 2, 'N', 'S', "latitude", 90);
  raw.fix.longitude_deg = angle_deg(r, line, 15, 3, 'E', 'W', "longitude", 180);
  if (line[24] != 'A' && line[24] != 'V') {
    r.fail("B record fix validity is '" + std::string(1, line[24]) + "', not A or V");
  }
  raw.valid = line[24] == 'A';
  raw.fix.pressure_altitude_m = static_cast<double>(r.altitude(line, 25, 5, "pressure altitude"));
  raw.fix.gnss_altitude_m = static_cast<double>(r.altitude(line, 30, 5, "GNSS altitude"));
  for (const IgcExtension& e : file.extensions) raw.fix.extensions.push_back(extension_value(line, e));
  raw.fix.line = r.line();
  return raw;
}

/// Keeps fixes in strictly increasing time, with midnight roll-overs.
class FixSequence {
 public:
  void add(RawFix raw, IgcFile& file) {
    ++file.stats.b_records;
    if (!started_) {
      started_ = true;
      file.first_fix_utc_s = raw.time_of_day_s;
    } else if (raw.time_of_day_s + day_offset_s_ < previous_s_ - kHalfDay_s) {
      day_offset_s_ += kDay_s;
      ++file.stats.midnight_rollovers;
    }
    previous_s_ = raw.time_of_day_s + day_offset_s_;
    if (!raw.valid) {
      ++file.stats.invalid_fixes;
      return;
    }
    raw.fix.t_s = previous_s_ - file.first_fix_utc_s;
    if (!file.fixes.empty()) {
      const double last = file.fixes.back().t_s;
      if (raw.fix.t_s == last) {
        ++file.stats.repeated_timestamps;
        return;
      }
      if (raw.fix.t_s < last) {
        ++file.stats.backward_timestamps;
        return;
      }
      file.stats.longest_gap_s = std::max(file.stats.longest_gap_s, raw.fix.t_s - last);
    }
    file.fixes.push_back(std::move(raw.fix));
  }

 private:
  bool started_ = false;
  double day_offset_s_ = 0.0;
  double previous_s_ = 0.0;
};

}  // namespace

std::optional<std::size_t> IgcFile::extension(std::string_view code) const {
  for (std::size_t i = 0; i < extensions.size(); ++i) {
    if (extensions[i].code == code) return i;
  }
  return std::nullopt;
}

bool IgcFile::has_pressure_altitude() const {
  return std::any_of(fixes.begin(), fixes.end(), [](const IgcFix& f) { return f.pressure_altitude_m != 0.0; });
}

IgcFile parse_igc(std::istream& in, const std::string& name) {
  IgcFile file;
  file.path = name;
  FixSequence sequence;
  std::string text;
  std::size_t number = 0;
  BoundedLines lines(in, kMaxIgcLineBytes, kMaxIgcFileBytes);
  for (;;) {
    try {
      if (!lines.next(text)) break;
    } catch (const LineBoundError& e) {
      LineReader(name, number + 1).fail(std::string(e.what()) + ": not an IGC file");
    }
    ++number;
    while (!text.empty() && (text.back() == '\r' || text.back() == '\x1a' || text.back() == ' ')) text.pop_back();
    if (text.empty()) continue;
    const LineReader r(name, number);
    switch (text.front()) {
      case 'B': sequence.add(read_b(r, text, file), file); break;
      case 'H': read_h(r, text, file); break;
      case 'I': read_i(r, text, file); break;
      case 'A': case 'C': case 'D': case 'E': case 'F': case 'G': case 'J': case 'K': case 'L':
        ++file.stats.skipped_records;
        break;
      default:
        r.fail("not an IGC record: a line must start with one of A B C D E F G H I J K L, not '" +
               std::string(1, text.front()) + "'");
    }
  }
  return file;
}

IgcFile read_igc(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IgcError(path + ": cannot be read");
  return parse_igc(in, path);
}

}  // namespace soarsim::flightlog
