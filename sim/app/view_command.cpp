// soarsim view RUN.h5 [--out PAGE.html]: the replay page of a run or a real flight.

#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "soarsim/sim/replay_page.hpp"
#include "soarsim/sim/run_output.hpp"

namespace soarsim::app {
namespace {

struct ViewOptions {
  std::string file;
  std::string out;
  double trail_s = 120.0;
};

int view(const ViewOptions& o) {
  if (!output_file_usable(o.out)) return kExitBadInput;
  const std::string out =
      o.out.empty() ? std::filesystem::path(o.file).replace_extension(".html").string() : o.out;
  sim::ReplayOptions options;
  options.trail_s = o.trail_s;
  sim::ReplayPageStats stats;
  std::string page;
  try {
    page = sim::replay_page(o.file, options, &stats);
  } catch (const std::runtime_error& e) {  // not a run or flight file: bad input
    print_error(e.what());
    return kExitBadInput;
  }
  sim::write_text_atomically(out, page);
  std::cout << "soarsim view " << o.file << "\n"
            << (stats.flight ? "a real flight" : "a run") << ": " << stats.uavs << " track(s), "
            << stats.track_samples << " samples (every " << stats.track_stride << "), " << stats.frames
            << " wind-map frames, " << stats.events << " events\n"
            << "output      " << out << " (" << stats.bytes / 1024 << " KiB)\n";
  return kExitOk;
}

}  // namespace

Command add_view_command(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* cmd = app.add_subcommand(
      "view", "Write a self-contained HTML page that replays a run file (or a flight file of soarsim igc).");
  cmd->add_option("file", o->file, "Run file (HDF5), or a flight file of soarsim igc --out")->required();
  cmd->add_option("--out", o->out, "The page (default: the file's name with .html)");
  cmd->add_option("--trail", o->trail_s, "Seconds of track drawn behind each UAV (default 120)")
      ->check(finite_number())
      ->check(CLI::Range(0.0, 1e7));
  return [o] { return view(*o); };
}

}  // namespace soarsim::app
