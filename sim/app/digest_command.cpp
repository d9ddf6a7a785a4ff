// soarsim digest RUN.h5 [--against DIGEST]

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "soarsim/sim/run_digest.hpp"

namespace soarsim::app {
namespace {

struct DigestOptions {
  std::string file;
  std::string against;
};

int digest(const DigestOptions& o) {
  if (!std::filesystem::is_regular_file(o.file)) {
    print_error(o.file + ": no such file (or not a file)");
    return kExitBadInput;
  }
  std::vector<sim::DigestEntry> mine;
  try {
    mine = sim::digest_run_file(o.file);
  } catch (const std::exception& e) {
    print_error(e.what());  // not an HDF5 file, or not a readable one: bad input
    return kExitBadInput;
  }
  if (o.against.empty()) {
    std::cout << sim::to_text(mine);
    return kExitOk;
  }
  std::ifstream in(o.against);
  if (!std::filesystem::is_regular_file(o.against) || !in) {
    print_error(o.against + ": cannot read");
    return kExitBadInput;
  }
  std::stringstream text;
  text << in.rdbuf();
  std::vector<sim::DigestEntry> theirs;
  try {
    theirs = sim::parse_digest(text.str());
  } catch (const std::exception& e) {
    print_error(o.against + ": " + e.what());
    return kExitBadInput;
  }
  std::map<std::string, std::uint64_t> expected, actual;
  for (const auto& e : theirs) expected[e.path] = e.hash;
  for (const auto& e : mine) actual[e.path] = e.hash;
  int differences = 0;
  for (const auto& [path, hash] : expected) {
    const auto it = actual.find(path);
    if (it == actual.end()) {
      std::cout << "missing  " << path << "\n";
      ++differences;
    } else if (it->second != hash) {
      std::cout << "changed  " << path << "\n";
      ++differences;
    }
  }
  for (const auto& [path, hash] : actual) {
    if (!expected.contains(path)) {
      std::cout << "new      " << path << "\n";
      ++differences;
    }
  }
  if (differences == 0) {
    std::cout << o.file << ": same as " << o.against << " (" << mine.size() << " entries)\n";
    return kExitOk;
  }
  std::cout << o.file << ": " << differences << " of " << expected.size()
            << " entries differ from " << o.against << "\n";
  return kExitRuntimeFailure;
}

}  // namespace

Command add_digest_command(CLI::App& app) {
  auto options = std::make_shared<DigestOptions>();
  CLI::App* cmd = app.add_subcommand(
      "digest",
      "Hash a run file's datasets and attributes (wall-clock values left out), or compare them "
      "with a saved digest (exit 1 when they differ).");
  cmd->add_option("file", options->file, "Run file (HDF5)")->required();
  cmd->add_option("--against", options->against, "Saved digest (the output of soarsim digest)");
  return [options] { return digest(*options); };
}

}  // namespace soarsim::app
