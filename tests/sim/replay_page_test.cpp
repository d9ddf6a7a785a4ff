#include "soarsim/sim/replay_page.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "soarsim/sim/engine.hpp"
#include "soarsim/sim/run_output.hpp"
#include "support/paths.hpp"
#include "support/scenario_text.hpp"
#include "support/temp_dir.hpp"

namespace soarsim::sim {
namespace {

/// The data a page holds (the JSON of its data script).
nlohmann::json data_of(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"data\">";
  const std::size_t a = page.find(open);
  const std::size_t b = page.find("</script>", a);
  EXPECT_NE(a, std::string::npos);
  return nlohmann::json::parse(page.substr(a + open.size(), b - a - open.size()));
}

std::string run_file(const test::TempDir& dir, const Scenario& s, const std::string& name = "run.h5") {
  const RunResult result = Engine(s).run();
  write_run_file(dir.file(name), s, result);
  return dir.file(name);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(ReplayPage, APageHoldsTheRunAndNeedsNoNetwork) {
  const test::TempDir dir;
  const std::string path = run_file(dir, load_scenario(test::source_path("tests/golden/short_mission.yaml")));
  ReplayPageStats stats;
  const std::string page = replay_page(path, {}, &stats);
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  EXPECT_EQ(page.find("src="), std::string::npos);  // nothing loaded from elsewhere
  const nlohmann::json d = data_of(page);
  EXPECT_EQ(d["uavs"].size(), 3u);
  EXPECT_EQ(stats.uavs, 3u);
  EXPECT_FALSE(stats.flight);
  EXPECT_GE(d["wind"]["frames"].size(), 2u);
  EXPECT_LE(d["wind"]["nx"].get<int>(), 128);
  EXPECT_GT(d["beliefs"].size(), 0u);   // it detects and identifies thermals
  EXPECT_GT(d["maneuvers"].size(), 0u);  // and resolves conflicts
  bool detection = false, conflict = false;
  for (const auto& e : d["events"]) {
    detection = detection || e["kind"] == "detection";
    conflict = conflict || e["kind"] == "conflict";
  }
  EXPECT_TRUE(detection && conflict);
  EXPECT_EQ(stats.bytes, page.size());
}

TEST(ReplayPage, TracksAreDecimatedToTheirBudget) {
  const test::TempDir dir;
  const std::string path = run_file(dir, load_scenario(test::source_path("tests/golden/short_mission.yaml")));
  ReplayOptions few;
  few.max_track_samples = 300;
  ReplayPageStats stats;
  (void)replay_page(path, few, &stats);
  EXPECT_GT(stats.track_stride, 1u);
  EXPECT_LE(stats.track_samples, 300u + 3u);  // each track's last sample kept
}

TEST(ReplayPage, ThePapersSingleUavRunMakesAPageOfAtMostFiveMegabytes) {
  const test::TempDir dir;
  const std::string path = run_file(dir, load_scenario(test::source_path("scenarios/paper_single_uav.yaml")));
  ReplayPageStats stats;
  const std::string page = replay_page(path, {}, &stats);
  EXPECT_LE(page.size(), 5u * 1000u * 1000u);
  EXPECT_EQ(stats.track_stride, 1u);  // no need to decimate
  EXPECT_GT(stats.frames, 40u);       // a frame every 30 s of a 24-minute mission
}

TEST(ReplayPage, TextFromTheFileCannotEndTheDataScript) {
  const test::TempDir dir;
  const Scenario s = resolve_scenario(parse_scenario_text("</script><b>x.yaml", R"(
simulation: {duration_limit_s: 30}
uavs: {list: [{x_m: 100, y_m: 100, z_m: 900}]}
pois: {list: [{x_m: 1900, y_m: 1900}]}
)"), {});
  const std::string page = replay_page(run_file(dir, s));
  const std::string empty_page = replay_page(run_file(dir, test::scenario(R"(
simulation: {duration_limit_s: 30}
uavs: {list: [{x_m: 100, y_m: 100, z_m: 900}]}
pois: {list: [{x_m: 1900, y_m: 1900}]}
)"), "plain.h5"));
  EXPECT_EQ(count(page, "</script>"), count(empty_page, "</script>"));
  EXPECT_NE(data_of(page)["title"].get<std::string>().find("</script><b>x.yaml"), std::string::npos);
}

TEST(ReplayPage, ARealFlightsFileMakesAPageToo) {
  const test::TempDir dir;
  const test::CommandResult r = test::run_command(
      test::soarsim_exe() + " igc " + test::igc_data("olsztyn.igc") + " --out flight.h5", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  ReplayPageStats stats;
  const std::string page = replay_page(dir.file("flight.h5"), {}, &stats);
  EXPECT_TRUE(stats.flight);
  const nlohmann::json d = data_of(page);
  EXPECT_EQ(d["uavs"].size(), 1u);
  EXPECT_TRUE(d["wind"].is_null());
  EXPECT_GT(d["climbs"].size(), 0u);
  EXPECT_GT(stats.events, 0u);  // its detections
}

TEST(ReplayPage, AFileThatIsNeitherIsAnErrorNamingIt) {
  const test::TempDir dir;
  EXPECT_THROW((void)replay_page(dir.file("none.h5")), std::runtime_error);
  const Scenario s = test::scenario("uavs: {count: 1}\n");
  thermals::truth::ThermalField field(s.thermals.field, s.initial_thermals, s.field_seed());
  write_field_file(dir.file("field.h5"), s, field, 0.0, 600.0);
  try {
    (void)replay_page(dir.file("field.h5"));
    FAIL() << "a field file is not a run";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("field.h5: /summary"), std::string::npos) << e.what();
  }
}

TEST(ReplayPage, TheCommandWritesThePageAndRefusesWhatIsNotARun) {
  const test::TempDir dir;
  const std::string path = run_file(dir, load_scenario(test::source_path("tests/golden/short_mission.yaml")));
  const test::CommandResult ok = test::run_command(test::soarsim_exe() + " view run.h5", dir.path());
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_NE(test::read_text(dir.file("run.html")).find("soarsim replay"), std::string::npos);
  dir.write("text.h5", "not HDF5\n");
  const test::CommandResult bad = test::run_command(test::soarsim_exe() + " view text.h5 --out bad.html", dir.path());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("soarsim: error: text.h5: not an HDF5 file"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("bad.html")));
}

TEST(ReplayPage, TheCommandViewsAnIgcLogItself) {
  const test::TempDir dir;
  const test::CommandResult ok = test::run_command(
      test::soarsim_exe() + " view " + test::igc_data("olsztyn.igc") + " --out flight.html", dir.path());
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_NE(ok.out.find("a real flight"), std::string::npos) << ok.out;
  const nlohmann::json d = data_of(test::read_text(dir.file("flight.html")));
  EXPECT_NE(d["title"].get<std::string>().find("olsztyn.igc, flight 1"), std::string::npos);
  EXPECT_GT(d["climbs"].size(), 0u);
  std::size_t files = 0;
  for (const auto& f : std::filesystem::directory_iterator(dir.path())) files += f.is_regular_file();
  EXPECT_EQ(files, 1u);  // the page, and no flight file left behind
  dir.write("bad.igc", "AXXX\nB123\n");
  const test::CommandResult bad = test::run_command(test::soarsim_exe() + " view bad.igc", dir.path());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("soarsim: error: bad.igc:2"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("bad.html")));
}

}  // namespace
}  // namespace soarsim::sim
