#include "soarsim/sim/sweep.hpp"

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "csv.hpp"
#include "experiments/written_decimal.hpp"
#include "hdf5_file.hpp"
#include "soarsim/common/enum_names.hpp"
#include "soarsim/common/parallel.hpp"
#include "soarsim/sim/record.hpp"
#include "soarsim/common/random.hpp"
#include "soarsim/sim/engine.hpp"
#include "soarsim/sim/run_output.hpp"

namespace soarsim::sim {

std::vector<std::vector<ScenarioSetting>> grid_points(const std::vector<SweepAxis>& axes) {
  std::vector<std::vector<ScenarioSetting>> points{{}};
  for (const SweepAxis& axis : axes) {
    std::vector<std::vector<ScenarioSetting>> next;
    for (const auto& p : points) {
      for (const std::string& v : axis.values) {
        next.push_back(p);
        next.back().push_back({axis.key, v});
      }
    }
    points = std::move(next);
  }
  return points;
}

namespace {

/// NAME.tmp-PID-N, as write_atomically names its temporaries.
bool is_temporary_name(const std::string& name) {
  const std::size_t at = name.rfind(".tmp-");
  if (at == std::string::npos || at == 0) return false;
  const std::string tail = name.substr(at + 5);
  const std::size_t dash = tail.find('-');
  const auto digits = [](const std::string& s) {
    return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  return dash != std::string::npos && digits(tail.substr(0, dash)) && digits(tail.substr(dash + 1));
}

}  // namespace

std::vector<std::string> remove_stale_temporaries(const std::string& folder) {
  std::vector<std::string> removed;
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return removed;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    if (!entry.is_regular_file(ec) || !is_temporary_name(entry.path().filename().string())) continue;
    if (std::filesystem::remove(entry.path(), ec)) removed.push_back(entry.path().string());
  }
  std::sort(removed.begin(), removed.end());
  return removed;
}

std::vector<Scenario> parse_sweep_points(const Scenario& parsed, const std::vector<SweepAxis>& axes,
                                         const std::vector<int>& counts) {
  std::vector<Scenario> points;
  for (const std::vector<ScenarioSetting>& point : grid_points(axes)) {
    std::vector<ScenarioSetting> settings = parsed.settings;
    settings.insert(settings.end(), point.begin(), point.end());
    points.push_back(parse_scenario_text(parsed.file, parsed.source_text, settings));
    for (const int n : counts) (void)resolve_scenario(points.back(), {.uav_count = n});
    if (counts.empty()) (void)resolve_scenario(points.back(), {});
  }
  return points;
}

std::vector<SweepRun> plan_sweep(const Scenario& parsed, const std::vector<int>& counts, int runs,
                                 const std::string& folder, std::size_t grid_size) {
  std::vector<int> uavs;
  for (const int n : counts) {
    if (std::find(uavs.begin(), uavs.end(), n) == uavs.end()) uavs.push_back(n);
  }
  if (uavs.empty()) uavs = {static_cast<int>(parsed.uavs.list.empty() ? parsed.uavs.count : parsed.uavs.list.size())};
  std::vector<SweepRun> out;
  for (std::size_t p = 0; p < grid_size; ++p) {
    for (const int n : uavs) {
      for (int r = 0; r < runs; ++r) {
        SweepRun run;
        run.index = static_cast<int>(out.size());
        run.point = static_cast<int>(p);
        run.uavs = n;
        run.run = r;
        run.seed = stream_key(parsed.simulation.seed, "sweep.run", static_cast<std::uint64_t>(r)).value;
        char name[64];
        if (grid_size > 1) {
          std::snprintf(name, sizeof name, "p%03zu_uavs%d_run%04d.h5", p, n, r);
        } else {
          std::snprintf(name, sizeof name, "uavs%d_run%04d.h5", n, r);
        }
        run.file = (std::filesystem::path(folder) / name).string();
        out.push_back(run);
      }
    }
  }
  return out;
}

RunSummary run_sweep_run(const Scenario& parsed, const SweepRun& run) {
  const Scenario s = resolve_scenario(parsed, {.seed = run.seed, .uav_count = run.uavs});
  const RunResult r = Engine(s).run();
  write_run_file(run.file, s, r);
  return r.summary;
}

std::vector<SweepRecord> execute_sweep(
    const std::vector<Scenario>& points, const std::vector<SweepRun>& runs, int jobs, int offset, int stride,
    const std::function<void(int, int, const SweepRecord&)>& progress) {
  std::vector<const SweepRun*> mine;
  for (const SweepRun& r : runs) {
    if (r.index % stride == offset) mine.push_back(&r);
  }
  std::vector<SweepRecord> records(mine.size());
  std::mutex report;
  int done = 0;
  parallel_for(mine.size(), jobs, [&](std::size_t k) {
    const SweepRun& run = *mine[k];
    const Scenario& parsed = points.at(static_cast<std::size_t>(run.point));
    // A complete file from an earlier sweep of this same scenario text and
    // settings, seed, UAV count and soarsim version stands; anything else is run again.
    std::optional<RunSummary> summary;
    if (run_file_matches(run.file, {run.seed, run.uavs, parsed.source_text, settings_text(parsed.settings)})) {
      summary = read_run_summary(run.file);
    }
    if (!summary) summary = run_sweep_run(parsed, run);
    records[k] = SweepRecord{run, *summary};
    std::lock_guard<std::mutex> lock(report);
    ++done;
    if (progress) progress(done, static_cast<int>(mine.size()), records[k]);
  });
  return records;
}

namespace {

/// A summary value as CSV text: enums by name, doubles to 10 significant digits
/// (summary.h5 holds them whole).
template <class M>
std::string csv_cell(const M& v) {
  if constexpr (std::is_enum_v<M>) {
    return std::string(name_of(v));
  } else if constexpr (std::is_same_v<M, std::string>) {
    return v;
  } else if constexpr (std::is_same_v<M, double>) {
    return experiments::written_text(v);
  } else {
    return std::to_string(v);
  }
}


}  // namespace

std::string summary_csv_keys() {
  std::string keys;
  for_each_field<RunSummary>([&](const auto& f) { keys += (keys.empty() ? "" : ",") + std::string(f.info.name); });
  return keys;
}

std::string summary_csv_values(const RunSummary& summary) {
  std::string cells;
  bool first = true;
  for_each_value(summary, [&](const FieldInfo&, const auto& v) {
    cells += (first ? "" : ",") + csv_cell(v);
    first = false;
  });
  return cells;
}

std::string summary_csv(const std::vector<SweepRecord>& records, const std::vector<SweepAxis>& axes,
                        const std::vector<std::vector<ScenarioSetting>>& points) {
  std::ostringstream csv;
  csv << "run";
  for (const SweepAxis& a : axes) csv << ',' << csv::quoted(a.key);
  csv << ',' << summary_csv_keys() << ",file\n";
  for (const SweepRecord& r : records) {
    csv << r.run.index;
    for (std::size_t k = 0; k < axes.size(); ++k) {
      csv << ',' << csv::quoted(points.at(static_cast<std::size_t>(r.run.point)).at(k).value);
    }
    csv << ',' << summary_csv_values(r.summary);
    csv << ',' << std::filesystem::path(r.run.file).filename().string() << '\n';
  }
  return csv.str();
}

namespace {

// /runs: run, then every numeric summary key (enums as integers, with their
// names in "<key>_values"); /seed: the seeds, all 64 bits.
bool numeric_axis(const SweepAxis& a) {
  return std::all_of(a.values.begin(), a.values.end(), [](const std::string& v) { return csv::number(v).has_value(); });
}

// /runs: run, each swept key (its number, or the index of its value with the
// values in "<key>_values"), then every numeric summary key (enums as integers,
// with their names in "<key>_values"); /seed: the seeds, all 64 bits.
void write_summary_table(const h5::Group& root, const std::vector<SweepRecord>& records,
                         const std::vector<SweepAxis>& axes, const std::vector<std::vector<ScenarioSetting>>& points) {
  std::vector<h5::Group::Field> columns{{"run", true}};
  for (const SweepAxis& a : axes) columns.push_back({a.key, !numeric_axis(a)});
  for_each_field<RunSummary>([&](const auto& f) {
    if (f.info.storage == Storage::f64 || f.info.storage == Storage::i64) {
      columns.push_back({std::string(f.info.name), f.info.storage == Storage::i64});
    }
  });
  std::vector<double> rows;
  std::vector<std::int64_t> seeds;
  for (const SweepRecord& r : records) {
    rows.push_back(static_cast<double>(r.run.index));
    for (std::size_t k = 0; k < axes.size(); ++k) {
      const std::string& v = points.at(static_cast<std::size_t>(r.run.point)).at(k).value;
      const auto& values = axes[k].values;
      rows.push_back(numeric_axis(axes[k])
                         ? *csv::number(v)
                         : static_cast<double>(std::find(values.begin(), values.end(), v) - values.begin()));
    }
    for_each_value(r.summary, [&](const FieldInfo& f, const auto& v) {
      using M = std::decay_t<decltype(v)>;
      if constexpr (!std::is_same_v<M, std::string> && !std::is_same_v<M, std::uint64_t>) {
        if (f.storage == Storage::f64 || f.storage == Storage::i64) rows.push_back(cell_value(v));
      }
    });
    seeds.push_back(static_cast<std::int64_t>(r.run.seed));
  }
  root.write_table("runs", columns, rows);
  for (const SweepAxis& a : axes) {
    if (numeric_axis(a)) continue;
    const std::vector<std::string_view> names(a.values.begin(), a.values.end());
    root.dataset_attribute("runs", a.key + "_values", enum_values_text(names));
  }
  for_each_field<RunSummary>([&](const auto& f) {
    if (!f.info.enum_names.empty()) {
      root.dataset_attribute("runs", std::string(f.info.name) + "_values", enum_values_text(f.info.enum_names));
    }
  });
  root.write("seed", seeds);
  root.attribute("columns", std::string("as summary.csv; seed as int64 bits"));
}

}  // namespace

std::vector<SweepRecord> write_sweep_summary(const std::vector<SweepRun>& runs, const std::string& folder,
                                             const std::vector<SweepAxis>& axes) {
  const std::vector<std::vector<ScenarioSetting>> points = grid_points(axes);
  std::vector<SweepRecord> records;
  for (const SweepRun& run : runs) {
    const std::optional<RunSummary> s = read_run_summary(run.file);
    if (!s) throw std::runtime_error("sweep: " + run.file + " is missing or incomplete");
    records.push_back({run, *s});
  }
  write_text_atomically((std::filesystem::path(folder) / "summary.csv").string(),
                        summary_csv(records, axes, points));
  std::lock_guard<std::mutex> lock(hdf5_mutex());
  write_atomically((std::filesystem::path(folder) / "summary.h5").string(), [&](const std::string& tmp) {
    h5::File file(tmp);
    write_summary_table(file.root(), records, axes, points);
    file.close();
  });
  return records;
}

}  // namespace soarsim::sim
