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

/// A regular file: else prints why not (a symlink loop is bad input, not an exception).
bool regular_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) return true;
  print_error(path + ": " + (ec ? ec.message() : std::string("no such file (or not a file)")));
  return false;
}

/// Prints each entry missing, changed or new against the saved digest; their count.
int print_differences(const std::vector<sim::DigestEntry>& mine, const std::vector<sim::DigestEntry>& theirs) {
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
  return differences;
}

int digest(const DigestOptions& o) {
  if (!regular_file(o.file)) return kExitBadInput;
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
  if (!regular_file(o.against)) return kExitBadInput;
  std::ifstream in(o.against);
  if (!in) {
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
  const int differences = print_differences(mine, theirs);
  if (differences == 0) {
    std::cout << o.file << ": same as " << o.against << " (" << mine.size() << " entries)\n";
    return kExitOk;
  }
  std::cout << o.file << ": " << differences << " of " << theirs.size()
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
