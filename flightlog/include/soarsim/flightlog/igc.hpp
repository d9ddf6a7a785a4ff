#pragma once
/// @file
/// Reading IGC flight-recorder files (the FAI's "Technical Specification for
/// IGC-approved GNSS Flight Recorders", Appendix A): the records a thermal
/// study needs, checked.
///
///  - H records: every header by its three-letter code (HFPLT, HFGTY, ...); the
///    date from HFDTE in both forms (`HFDTEddmmyy` and `HFDTEDATE:ddmmyy[,nn]`).
///  - I records: the B-record extensions by byte range (TAS, VAT, ENL, GSP, ...).
///  - B records: UTC time, latitude, longitude, fix validity, pressure and GNSS
///    altitude, and every declared extension.
///  - A, C, D, E, F, G, J, K and L records are allowed and skipped, as are empty lines.
///
/// Times are seconds after the file's first B record; a time of day earlier than
/// the previous one by more than 12 h is taken as a midnight roll-over. Fixes are
/// kept in strictly increasing time: a repeated or backward timestamp is dropped
/// (and counted), as is a fix flagged V (no 3-D fix: its position is not trusted).
/// Anything else that breaks the format is an IgcError naming the file and line.

#include <cstddef>
#include <cstdint>
#include <istream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace soarsim::flightlog {

/// Malformed input: the message is "FILE:LINE: what is wrong".
class IgcError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct IgcDate {
  int year = 0;  ///< four digits (two-digit years are 1980 to 2079)
  int month = 0;
  int day = 0;
};

/// One B-record extension declared by the I record: bytes first..last of the
/// line, 1-based and inclusive, as the specification counts them.
struct IgcExtension {
  std::string code;  ///< three letters: TAS, VAT, ENL, GSP, FXA, ...
  int first_byte = 0;
  int last_byte = 0;
  int digits() const { return last_byte - first_byte + 1; }
};

/// One B record, as logged.
struct IgcFix {
  double t_s = 0.0;  ///< after the file's first B record
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double pressure_altitude_m = 0.0;  ///< 0 throughout when the logger has no barometer
  double gnss_altitude_m = 0.0;
  /// The extensions' values in IgcFile::extensions' order; none where the field
  /// is blank or not a number.
  std::vector<std::optional<std::int64_t>> extensions;
  std::size_t line = 0;  ///< in the file, 1-based
};

/// What the reader dropped or noticed.
struct IgcReadStats {
  std::size_t b_records = 0;             ///< every B record read
  std::size_t repeated_timestamps = 0;   ///< dropped: same time as the fix before
  std::size_t backward_timestamps = 0;   ///< dropped: earlier than the fix before
  std::size_t invalid_fixes = 0;         ///< dropped: validity V
  std::size_t midnight_rollovers = 0;
  std::size_t skipped_records = 0;       ///< A, C, D, E, F, G, J, K, L lines
  double longest_gap_s = 0.0;            ///< between kept fixes
};

struct IgcFile {
  std::string path;
  std::optional<IgcDate> date;
  std::map<std::string, std::string> headers;  ///< "PLT" -> "some_pilot" (text after the colon, if any)
  std::vector<IgcExtension> extensions;
  double first_fix_utc_s = 0.0;  ///< time of day of the first B record (s after midnight UTC)
  std::vector<IgcFix> fixes;     ///< kept fixes, strictly increasing in t_s
  IgcReadStats stats;

  /// Index into extensions (and each fix's values) of a code, if declared.
  std::optional<std::size_t> extension(std::string_view code) const;
  /// Whether any kept fix has a non-zero pressure altitude.
  bool has_pressure_altitude() const;
};

/// Reads an IGC file. @throws IgcError on malformed input or an unreadable file.
IgcFile read_igc(const std::string& path);

/// Reads IGC text from a stream; name is used in messages. @throws IgcError
IgcFile parse_igc(std::istream& in, const std::string& name);

}  // namespace soarsim::flightlog
