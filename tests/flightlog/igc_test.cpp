// The IGC reader on exact records, the quirks loggers write, and malformed lines.

#include "soarsim/flightlog/igc.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <random>
#include <sstream>

#include "soarsim/flightlog/analysis.hpp"
#include "support/paths.hpp"

namespace soarsim::flightlog {
namespace {

IgcFile parse(const std::string& text) {
  std::istringstream in(text);
  return parse_igc(in, "test.igc");
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const IgcError& e) {
    return e.what();
  }
  return "";
}

TEST(Igc, ReadsTheDateInBothForms) {
  const IgcFile old_form = parse("AXXX\nHFDTE090319\n");
  ASSERT_TRUE(old_form.date);
  EXPECT_EQ(old_form.date->year, 2019);
  EXPECT_EQ(old_form.date->month, 3);
  EXPECT_EQ(old_form.date->day, 9);
  const IgcFile new_form = parse("HFDTEDATE: 030418,01\nHFPLTPILOT: Anne Body\n");
  ASSERT_TRUE(new_form.date);
  EXPECT_EQ(new_form.date->year, 2018);
  EXPECT_EQ(new_form.date->month, 4);
  EXPECT_EQ(new_form.date->day, 3);
  EXPECT_EQ(new_form.headers.at("PLT"), "Anne Body");
}

TEST(Igc, ReadsABRecordExactly) {
  const IgcFile f = parse("B1200004612584N01249706EA0098801046\nB1200013839773S17608501WA-001200458\n");
  ASSERT_EQ(f.fixes.size(), 2u);
  EXPECT_DOUBLE_EQ(f.first_fix_utc_s, 12 * 3600.0);
  EXPECT_DOUBLE_EQ(f.fixes[0].latitude_deg, 46.0 + 12.584 / 60.0);
  EXPECT_DOUBLE_EQ(f.fixes[0].longitude_deg, 12.0 + 49.706 / 60.0);
  EXPECT_DOUBLE_EQ(f.fixes[0].pressure_altitude_m, 988.0);
  EXPECT_DOUBLE_EQ(f.fixes[0].gnss_altitude_m, 1046.0);
  EXPECT_DOUBLE_EQ(f.fixes[1].t_s, 1.0);
  EXPECT_DOUBLE_EQ(f.fixes[1].latitude_deg, -(38.0 + 39.773 / 60.0));
  EXPECT_DOUBLE_EQ(f.fixes[1].longitude_deg, -(176.0 + 8.501 / 60.0));
  EXPECT_DOUBLE_EQ(f.fixes[1].pressure_altitude_m, -12.0);
  EXPECT_TRUE(f.has_pressure_altitude());
}

TEST(Igc, ReadsExtensionsByTheirByteRanges) {
  const IgcFile f = parse(
      "I033638FXA3941ENL4246TAS\n"
      "B1016435346296N02025184EA001220012200701914312\n"
      "B1016445346296N02025184EA00122001220070190     \n");
  ASSERT_EQ(f.extensions.size(), 3u);
  EXPECT_EQ(f.extensions[2].code, "TAS");
  EXPECT_EQ(f.extensions[2].digits(), 5);
  const std::size_t tas = *f.extension("TAS");
  EXPECT_EQ(*f.fixes[0].extensions[tas], 14312);
  EXPECT_EQ(*f.fixes[0].extensions[*f.extension("FXA")], 7);
  EXPECT_EQ(*f.fixes[0].extensions[*f.extension("ENL")], 19);
  // Trailing blanks are stripped: the field is missing, not an error.
  EXPECT_FALSE(f.fixes[1].extensions[tas].has_value());
  EXPECT_FALSE(f.extension("VAT").has_value());
}

TEST(Igc, RollsOverMidnightAndDropsRepeatedBackwardAndInvalidFixes) {
  const IgcFile f = parse(
      "B2359584612584N01249706EA0098801046\n"
      "B2359594612584N01249706EA0098801046\n"
      "B2359594612584N01249706EA0098801046\n"   // repeated
      "B2359574612584N01249706EA0098801046\n"   // backward
      "B0000004612584N01249706EV0098801046\n"   // no 3-D fix
      "B0000014612584N01249706EA0098801046\n");
  ASSERT_EQ(f.fixes.size(), 3u);
  EXPECT_DOUBLE_EQ(f.fixes[2].t_s, 3.0);  // 23:59:58 to 00:00:01
  EXPECT_EQ(f.stats.midnight_rollovers, 1u);
  EXPECT_EQ(f.stats.repeated_timestamps, 1u);
  EXPECT_EQ(f.stats.backward_timestamps, 1u);
  EXPECT_EQ(f.stats.invalid_fixes, 1u);
  EXPECT_EQ(f.stats.b_records, 6u);
  EXPECT_DOUBLE_EQ(f.stats.longest_gap_s, 2.0);
}

TEST(Igc, SkipsTheRecordsLoggersWriteAndCrLfEndings) {
  const IgcFile f = parse(
      "ALXNABCFLIGHT:1\r\nHFDTE020911\r\nC020911101643020911000008\r\nLXNA comment\r\n"
      "B1016435346296N02025184EA0012200122\r\nE101644PEV\r\nF1016440102\r\nK101645123\r\n"
      "D20331\r\nJ020810WDI\r\nGABCDEF0123\r\n\r\n");
  EXPECT_EQ(f.fixes.size(), 1u);
  EXPECT_EQ(f.stats.skipped_records, 9u);
}

TEST(Igc, MalformedLinesNameTheFileAndLine) {
  EXPECT_EQ(error_of("HFDTE090319\nB12000046125\n"),
            "test.igc:2: B record is 12 characters long (at least 35 expected)");
  EXPECT_EQ(error_of("B1200004612584X01249706EA0098801046\n"),
            "test.igc:1: latitude hemisphere is 'X', not N or S");
  EXPECT_EQ(error_of("B1200004661584N01249706EA0098801046\n"),
            "test.igc:1: latitude out of range: '4661584N'");
  EXPECT_EQ(error_of("B1260004612584N01249706EA0098801046\n"), "test.igc:1: B record time out of range: '126000'");
  EXPECT_EQ(error_of("B1200004612584N01249706EX0098801046\n"), "test.igc:1: B record fix validity is 'X', not A or V");
  EXPECT_EQ(error_of("B1200004612584N01249706EA00988O1046\n"),
            "test.igc:1: GNSS altitude is not a number: 'O1046'");
  EXPECT_EQ(error_of("HFDTE320319\n"), "test.igc:1: HFDTE date out of range: '320319'");
  EXPECT_EQ(error_of("I023638FXA\n"),
            "test.igc:1: I record declares 2 extensions but is 10 characters long (expected 17)");
  EXPECT_EQ(error_of("I013035FXA\n"),
            "test.igc:1: I record extension FXA has bytes 30 to 35 (must follow byte 35, first <= last)");
  EXPECT_EQ(error_of("AOK\nhello\n"),
            "test.igc:2: not an IGC record: a line must start with one of A B C D E F G H I J K L, not 'h'");
}

TEST(Igc, AnUnreadableFileIsAnError) {
  EXPECT_THROW(read_igc("/nonexistent/flight.igc"), IgcError);
}

TEST(Igc, ReadsTheRealFilesQuirks) {
  const std::string dir = test::source_path("tests/data/igc/");
  const IgcFile repeated = read_igc(dir + "no_time_increment.igc");
  EXPECT_GT(repeated.stats.repeated_timestamps, 0u);
  const IgcFile newer = read_igc(dir + "new_date_format.igc");
  ASSERT_TRUE(newer.date);
  EXPECT_EQ(newer.date->year, 2018);
  const IgcFile olsztyn = read_igc(dir + "olsztyn.igc");
  EXPECT_EQ(olsztyn.stats.b_records, 2469u);
  EXPECT_TRUE(olsztyn.extension("TAS").has_value());
  EXPECT_TRUE(olsztyn.has_pressure_altitude());
}

// Hostile input: a real file with bytes changed or cut short is either read or
// refused with an IgcError, never anything else; what is read can be analysed.
TEST(Igc, MutatedFilesAreReadOrRefusedCleanly) {
  std::ifstream in(test::source_path("tests/data/igc/no_time_increment.igc"), std::ios::binary);
  const std::string original((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::mt19937_64 rng(12);
  int read = 0, refused = 0;
  for (int k = 0; k < 400; ++k) {
    std::string text = original;
    const int changes = 1 + static_cast<int>(rng() % 4);
    for (int c = 0; c < changes; ++c) text[rng() % text.size()] = static_cast<char>(rng() % 256);
    if (k % 3 == 0) text.resize(rng() % text.size());
    try {
      const IgcFile f = parse(text);
      ++read;
      if (!f.fixes.empty()) {
        try {
          (void)analyse_flight(read_flight(f, 0));
        } catch (const IgcError&) {
          // no flight in what is left: a clean refusal too
        }
      }
    } catch (const IgcError&) {
      ++refused;
    }
  }
  EXPECT_EQ(read + refused, 400);
  EXPECT_GT(refused, 0);
  EXPECT_GT(read, 0);
}

}  // namespace
}  // namespace soarsim::flightlog
