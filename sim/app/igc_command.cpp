// soarsim igc FLIGHT.igc [--flight K] [--json] [--out FLIGHT.h5] [--scenario OUT.yaml] [--step S]
//                        [--signal plain|total_energy] [--sink S] [--h-threshold H] [--sustained-climb S]
// soarsim real-flights FILE.igc... [--out TABLE.md]

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "soarsim/flightlog/analysis.hpp"
#include "soarsim/flightlog/igc.hpp"
#include "soarsim/sim/experiments/real_flights.hpp"
#include "soarsim/sim/flight_file.hpp"
#include "soarsim/sim/run_output.hpp"
#include "soarsim/sim/scenario.hpp"

namespace soarsim::app {
namespace {

namespace fl = flightlog;
namespace ex = sim::experiments;

struct IgcOptions {
  std::string file;
  int flight = 1;
  bool json = false;
  std::string out;
  std::string scenario;
  std::optional<double> step_s;
  std::string signal = "total_energy";
  double sink_mps = fl::AnalysisParams{}.sink_rate_mps;
  double h_threshold_m = thermals::DetectorParams{}.h_threshold_m;
  double sustained_climb_s = *fl::flight_detector().sustained_climb_s;
  std::string command_line;
};

void print_summary(const fl::IgcFile& file, const fl::FlightAnalysis& a, fl::AltitudeSignal signal) {
  const auto line = [](const char* name, const fl::Scores& s) {
    std::cout << "  " << std::left << std::setw(13) << name << s.climbs_detected << " of " << s.climbs
              << " climbs detected, " << s.detections << " detections, " << std::fixed << std::setprecision(1)
              << s.unconfirmed_per_hour << " unconfirmed per hour\n";
  };
  std::cout << "soarsim igc " << file.path << ": flight " << a.flight.index + 1 << ", " << a.flight.samples.size()
            << " fixes over " << std::fixed << std::setprecision(0) << a.flight.duration_s() << " s, altitude from "
            << name_of(a.flight.altitude_source) << (file.extension("TAS") ? ", TAS logged" : "") << "\n"
            << "climbs      " << a.climbs.size() << " circling climbs\n";
  if (a.wind_mps) {
    std::cout << "wind        " << std::setprecision(1) << a.wind_mps->x() << " m/s east, " << a.wind_mps->y()
              << " m/s north (the circles' drift)\n";
  }
  std::cout << "Algorithm 1 (scored climbs: 60 s or more at 0.5 m/s or more; '" << name_of(signal)
            << "' is written)\n";
  line("plain", a.plain_scores);
  line("total energy", a.total_energy_scores);
}

int igc(const IgcOptions& o) {
  const std::optional<fl::AltitudeSignal> signal = enum_from_name<fl::AltitudeSignal>(o.signal);
  if (!signal) {
    print_error("--signal: '" + o.signal + "' is not plain or total_energy");
    return kExitBadInput;
  }
  if (!output_file_usable(o.out) || !output_file_usable(o.scenario, "--scenario")) return kExitBadInput;
  fl::AnalysisParams params;
  params.sink_rate_mps = o.sink_mps;
  params.detector.h_threshold_m = o.h_threshold_m;
  params.detector.sustained_climb_s =
      o.sustained_climb_s > 0.0 ? std::optional<double>(o.sustained_climb_s) : std::nullopt;
  params.resample_step_s = o.step_s;
  fl::IgcFile file;
  fl::FlightAnalysis a;
  try {
    file = fl::read_igc(o.file);
    a = fl::analyse_flight(fl::read_flight(file, o.flight - 1), params);
  } catch (const fl::IgcError& e) {
    print_error(e.what());
    return kExitBadInput;
  }
  if (!o.out.empty()) sim::write_flight_file(o.out, o.file, a, *signal);
  if (!o.scenario.empty()) {
    const std::string yaml = ex::day_scenario_yaml(file, a, {}, o.command_line);
    sim::write_atomically(o.scenario, [&](const std::string& temporary) {
      sim::write_whole_file(temporary, yaml);
      sim::load_scenario(temporary);  // what we write must load: checked before it is in place
    });
  }
  if (o.json) {
    std::cout << ex::flight_json(file, a, *signal).dump() << "\n";
  } else {
    print_summary(file, a, *signal);
    if (!o.out.empty()) std::cout << "output      " << o.out << "\n";
    if (!o.scenario.empty()) std::cout << "scenario    " << o.scenario << "\n";
  }
  return kExitOk;
}

struct RealFlightsOptions {
  std::vector<std::string> files;
  std::string out;
  std::string command_line;
};

int real_flights(const RealFlightsOptions& o) {
  if (!output_file_usable(o.out)) return kExitBadInput;
  std::vector<ex::RealFlightRow> rows;
  try {
    for (const std::string& f : o.files) {
      for (ex::RealFlightRow& r : ex::real_flight_rows(f)) rows.push_back(std::move(r));
    }
  } catch (const fl::IgcError& e) {
    print_error(e.what());
    return kExitBadInput;
  }
  const std::string table = ex::real_flights_markdown(rows, o.command_line);
  if (o.out.empty()) {
    std::cout << table;
  } else {
    sim::write_text_atomically(o.out, table);
    std::cout << "output      " << o.out << " (" << rows.size() << " flights)\n";
  }
  return kExitOk;
}

std::string joined(const char* command, const std::vector<std::string>& words) {
  std::string s = std::string("soarsim ") + command;
  for (const std::string& w : words) s += " " + w;
  return s;
}

}  // namespace

Command add_igc_command(CLI::App& app) {
  auto o = std::make_shared<IgcOptions>();
  CLI::App* cmd = app.add_subcommand(
      "igc", "Run Algorithm 1 and the estimators along a real flight (IGC file), find its circling climbs.");
  cmd->add_option("file", o->file, "IGC flight-recorder file")->required();
  cmd->add_option("--flight", o->flight, "Which flight of the file (1-based; a file may hold several)")
      ->check(CLI::Range(1, 100000));
  cmd->add_flag("--json", o->json, "Print the analysis as one JSON object");
  cmd->add_option("--out", o->out, "Also write the analysis as an HDF5 flight file (the run layout)");
  cmd->add_option("--scenario", o->scenario, "Also write a scenario of the day (its climbs as thermals)");
  cmd->add_option("--step", o->step_s, "Resample the log at this step (s) for Algorithm 1 (default: as logged)")
      ->check(finite_number())
      ->check(CLI::Range(0.01, 60.0));
  cmd->add_option("--signal", o->signal, "Detections written: plain or total_energy (default)");
  cmd->add_option("--sink", o->sink_mps, "The glider's sink rate for the estimators (m/s, default 0.7)")
      ->check(finite_number())
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--h-threshold", o->h_threshold_m, "Algorithm 1's H_threshold (m, default 2)")
      ->check(finite_number())
      ->check(CLI::Range(0.001, 1000.0));
  cmd->add_option("--sustained-climb", o->sustained_climb_s,
                  "Detect a climb still going on after this long (s, default 20; 0: at its end, as Algorithm 1)")
      ->check(finite_number())
      ->check(CLI::Range(0.0, 3600.0));
  return [o] {
    std::ostringstream c;
    c << "soarsim igc " << o->file << " --flight " << o->flight << " --scenario " << o->scenario;
    o->command_line = c.str();
    return igc(*o);
  };
}

Command add_real_flights_command(CLI::App& app) {
  auto o = std::make_shared<RealFlightsOptions>();
  CLI::App* cmd = app.add_subcommand("real-flights", "Tabulate every flight of IGC files (results/real_flights.md).");
  cmd->add_option("files", o->files, "IGC files")->required();
  cmd->add_option("--out", o->out, "Write the markdown table here (default: print it)");
  return [o] {
    o->command_line = joined("real-flights", o->files) + (o->out.empty() ? "" : " --out " + o->out);
    return real_flights(*o);
  };
}

}  // namespace soarsim::app
