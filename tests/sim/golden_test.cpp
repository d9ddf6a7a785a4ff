// Regression test on scenario outputs: the golden scenario's summary and the
// digest of its run file must match tests/golden/. A change in behaviour fails
// here until the golden files are regenerated on purpose:
//   scripts/update-golden.sh   (SOARSIM_UPDATE_GOLDEN=1 makes this test write them)

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "soarsim/sim/engine.hpp"
#include "soarsim/sim/run_digest.hpp"
#include "soarsim/sim/run_output.hpp"
#include "soarsim/sim/scenario.hpp"
#include "support/temp_dir.hpp"
#include "support/paths.hpp"

namespace soarsim::sim {
namespace {

const std::string kGolden = test::source_path("tests/golden/");

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  ASSERT_TRUE(out.good()) << "cannot write " << path;
}

nlohmann::json deterministic(const RunSummary& s) {
  nlohmann::json j = to_json(s);
  for (const std::string& key : wall_clock_summary_keys()) j.erase(key);
  return j;
}

struct Output {
  RunSummary summary;
  std::vector<DigestEntry> digest;
};

Output run(const std::string& scenario_path, std::optional<std::uint64_t> seed = std::nullopt) {
  const Scenario s = load_scenario(scenario_path, {seed, std::nullopt});
  const RunResult r = Engine(s).run();
  test::TempDir dir;
  write_run_file(dir.file("run.h5"), s, r);
  return {r.summary, digest_run_file(dir.file("run.h5"))};
}

TEST(Golden, ShortMissionMatchesItsGoldenFiles) {
  const Output out = run(kGolden + "short_mission.yaml");
  const std::string summary_path = kGolden + "short_mission.summary.json";
  const std::string digest_path = kGolden + "short_mission.digest";
  const char* update = std::getenv("SOARSIM_UPDATE_GOLDEN");
  if (update != nullptr && std::string(update) == "1") {
    write(summary_path, deterministic(out.summary).dump(2) + "\n");
    write(digest_path, to_text(out.digest));
    std::cout << "golden files written: " << summary_path << ", " << digest_path << "\n";
    return;
  }
  const std::string hint = "\nIf the change is intended, regenerate with scripts/update-golden.sh.";

  const nlohmann::json expected = nlohmann::json::parse(read_text(summary_path));
  const nlohmann::json actual = deterministic(out.summary);
  EXPECT_EQ(actual, expected) << "summary differs (JSON patch from golden to now): "
                              << nlohmann::json::diff(expected, actual).dump() << hint;

  std::map<std::string, std::uint64_t> want, have;
  for (const DigestEntry& e : parse_digest(read_text(digest_path))) want[e.path] = e.hash;
  for (const DigestEntry& e : out.digest) have[e.path] = e.hash;
  std::string changed;
  for (const auto& [path, hash] : want) {
    if (!have.contains(path)) changed += "\n  missing " + path;
    else if (have[path] != hash) changed += "\n  changed " + path;
  }
  for (const auto& [path, hash] : have) {
    if (!want.contains(path)) changed += "\n  new     " + path;
  }
  EXPECT_TRUE(changed.empty()) << "run file differs from " << digest_path << ":" << changed << hint;
}

TEST(Golden, TheGoldenScenarioExercisesEveryBlock) {
  // A golden file only guards what the scenario makes happen.
  const nlohmann::json golden = nlohmann::json::parse(read_text(kGolden + "short_mission.summary.json"));
  EXPECT_TRUE(golden["mission_complete"].get<bool>());
  EXPECT_EQ(golden["separation_losses"].get<int>(), 0);
  EXPECT_GE(golden["thermals_identified"].get<int>(), 1);
  EXPECT_GE(golden["thermal_climbs"].get<int>(), 1);
  EXPECT_GE(golden["conflicts_detected"].get<int>(), 1);
  EXPECT_GE(golden["uavs"].get<int>(), 2);
}

TEST(RunDigest, IsTheSameForTheSameRunAndLeavesOutWallClock) {
  const Output a = run(kGolden + "short_mission.yaml");
  const Output b = run(kGolden + "short_mission.yaml");
  EXPECT_EQ(a.digest, b.digest);
  for (const DigestEntry& e : a.digest) {
    EXPECT_EQ(e.path.rfind("/profile", 0), std::string::npos) << e.path;
    EXPECT_NE(e.path, "/summary@wall_s");
  }
  // Datasets and attributes both appear.
  bool dataset = false, attribute = false;
  for (const DigestEntry& e : a.digest) {
    dataset = dataset || e.path == "/uavs/0/z_m";
    attribute = attribute || e.path == "/summary@elapsed_s";
  }
  EXPECT_TRUE(dataset);
  EXPECT_TRUE(attribute);
}

TEST(RunDigest, AnotherSeedChangesTheDigest) {
  const Output a = run(kGolden + "short_mission.yaml");
  const Output b = run(kGolden + "short_mission.yaml", 8);
  std::map<std::string, std::uint64_t> hashes;
  for (const DigestEntry& e : a.digest) hashes[e.path] = e.hash;
  int changed = 0;
  for (const DigestEntry& e : b.digest) changed += hashes.contains(e.path) && hashes[e.path] != e.hash;
  EXPECT_GT(changed, 10);
  EXPECT_NE(hashes.at("/meta@seed"),
            std::find_if(b.digest.begin(), b.digest.end(),
                         [](const DigestEntry& e) { return e.path == "/meta@seed"; })->hash);
}

TEST(RunDigest, RoundTripsThroughText) {
  const std::vector<DigestEntry> d = {{"/a", 0x0123456789abcdefULL}, {"/b c@d", 42}};
  EXPECT_EQ(parse_digest(to_text(d)), d);
  EXPECT_THROW(parse_digest("/a 12\n"), std::runtime_error);
  EXPECT_THROW(parse_digest("/a 00000000000000zz\n"), std::runtime_error);
  EXPECT_THROW(parse_digest("/a -000000000000001\n"), std::runtime_error);
  EXPECT_THROW(parse_digest(" 0123456789abcdef\n"), std::runtime_error);
}

}  // namespace
}  // namespace soarsim::sim
