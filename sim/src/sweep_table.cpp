#include "soarsim/sim/sweep_table.hpp"

#include "soarsim/common/bounded_lines.hpp"

#include <boost/math/distributions/students_t.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "csv.hpp"
#include "soarsim/common/statistics.hpp"
#include "soarsim/sim/record.hpp"
#include "soarsim/sim/summary.hpp"

namespace soarsim::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string joined(const std::vector<std::string>& v, const char* sep) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : sep) + s;
  return out;
}

std::size_t need_column(const SweepTable& t, const std::string& name, const char* what) {
  if (const auto c = t.column(name)) return *c;
  throw SweepTableError(std::string(what) + ": no column " + name + " in summary.csv (columns: " +
                        joined(t.columns, ", ") + ")");
}

double metric_value(const SweepTable& t, std::size_t r, std::size_t c) {
  const std::optional<double> v = csv::number(t.rows[r][c]);
  if (!v) {
    throw SweepTableError("--metrics: " + t.columns[c] + " is not a number (row " + std::to_string(r + 1) + ": '" +
                          t.rows[r][c] + "')");
  }
  return *v;
}

std::vector<std::string> values_of(const SweepTable& t, std::size_t r, const std::vector<std::size_t>& cols) {
  std::vector<std::string> v;
  for (const std::size_t c : cols) v.push_back(t.rows[r][c]);
  return v;
}

void fill_defaults(const SweepTable& t, TableRequest& q) {
  if (q.by.empty()) {
    q.by = t.swept;
    q.by.push_back("uavs");
  }
  if (q.metrics.empty()) q.metrics = {"elapsed_s", "thermals_detected", "mission_complete", "separation_losses"};
}

/// Paired differences of each group from the reference (same run number, same
/// other identifying values).
std::vector<GroupRow> differences(const SweepTable& t, const TableRequest& q, const std::vector<std::size_t>& by,
                                  const std::vector<std::size_t>& metrics) {
  const auto& [key, value] = *q.against;
  const std::size_t key_col = need_column(t, key, "--against");
  if (std::find(by.begin(), by.end(), key_col) == by.end()) {
    throw SweepTableError("--against: " + key + " must be one of the --by columns (" + joined(q.by, ", ") + ")");
  }
  std::vector<std::size_t> identity;  // what pairs two runs, the key aside
  for (const std::string& name : t.swept) {
    if (name != key) identity.push_back(need_column(t, name, "--against"));
  }
  identity.push_back(need_column(t, "uavs", "--against"));
  std::map<std::pair<std::vector<std::string>, int>, std::size_t> reference;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (t.rows[r][key_col] == value) reference[{values_of(t, r, identity), t.run_number(r)}] = r;
  }
  if (reference.empty()) throw SweepTableError("--against: no run has " + key + "=" + value);
  // group -> per metric, in the sweep's order; the reference group itself left out
  std::vector<std::pair<std::vector<std::string>, std::vector<std::vector<double>>>> diffs;
  std::map<std::vector<std::string>, std::size_t> index;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const auto it = reference.find({values_of(t, r, identity), t.run_number(r)});
    if (it == reference.end() || t.rows[r][key_col] == value) continue;
    const auto [at, fresh] = index.try_emplace(values_of(t, r, by), diffs.size());
    if (fresh) diffs.push_back({at->first, {}});
    auto& per_metric = diffs[at->second].second;
    per_metric.resize(metrics.size());
    for (std::size_t m = 0; m < metrics.size(); ++m) {
      const double d = metric_value(t, r, metrics[m]) - metric_value(t, it->second, metrics[m]);
      if (!std::isnan(d)) per_metric[m].push_back(d);
    }
  }
  std::vector<GroupRow> out;
  for (const auto& [group, per_metric] : diffs) {
    for (std::size_t m = 0; m < metrics.size(); ++m) {
      out.push_back({group, t.columns[metrics[m]], statistic_of(per_metric[m])});
    }
  }
  return out;
}

std::string cell(double v) {
  if (std::isnan(v)) return "-";
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

}  // namespace

std::optional<std::size_t> SweepTable::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) return std::nullopt;
  return static_cast<std::size_t>(it - columns.begin());
}

int SweepTable::run_number(std::size_t r) const {
  const std::string& file = rows[r].back();
  const std::size_t at = file.rfind("_run");
  return at == std::string::npos ? 0 : std::atoi(file.c_str() + at + 4);
}

SweepTable read_sweep_table(const std::string& folder) {
  const std::string path = (std::filesystem::path(folder) / "summary.csv").string();
  std::ifstream in(path);
  if (!in) throw SweepTableError(path + ": cannot be read (not a sweep folder, or the sweep has not finished)");
  SweepTable t;
  std::string line;
  // A summary row is some 600 bytes; a million runs fit. Bounded, so that what
  // is not a summary (/dev/zero) is refused, not read on.
  BoundedLines lines(in, std::size_t{1} << 16, std::size_t{4} << 30);
  std::size_t n = 1;
  const auto next = [&] {
    try {
      return lines.next(line);
    } catch (const LineBoundError& e) {
      throw SweepTableError(path + ":" + std::to_string(n) + ": " + e.what() + ": not a sweep summary");
    }
  };
  if (!next()) throw SweepTableError(path + ": empty");
  t.columns = csv::cells(line);
  std::vector<std::string> summary_keys;
  for_each_field<RunSummary>([&](const auto& f) { summary_keys.emplace_back(f.info.name); });
  for (std::size_t c = 1; c < t.columns.size() && t.columns[c] != summary_keys.front(); ++c) {
    t.swept.push_back(t.columns[c]);
  }
  for (n = 2; next(); ++n) {
    if (line.empty()) continue;
    t.rows.push_back(csv::cells(line));
    if (t.rows.back().size() != t.columns.size()) {
      throw SweepTableError(path + ":" + std::to_string(n) + ": " + std::to_string(t.rows.back().size()) +
                            " cells, the header has " + std::to_string(t.columns.size()));
    }
  }
  return t;
}

Statistic statistic_of(const std::vector<double>& values) {
  Statistic s;
  s.n = values.size();
  if (values.empty()) return {0, kNaN, kNaN, kNaN, kNaN, kNaN};
  s.mean = mean(values);
  s.median = median(values);
  if (values.size() < 2) {
    s.sd = s.ci_low = s.ci_high = kNaN;
    return s;
  }
  s.sd = sample_standard_deviation(values);
  const boost::math::students_t t(static_cast<double>(values.size() - 1));
  const double half = boost::math::quantile(boost::math::complement(t, 0.025)) * s.sd /
                      std::sqrt(static_cast<double>(values.size()));
  s.ci_low = s.mean - half;
  s.ci_high = s.mean + half;
  return s;
}

TableResult tabulate(const SweepTable& t, TableRequest q) {
  fill_defaults(t, q);
  std::vector<std::size_t> by, metrics;
  for (const std::string& name : q.by) by.push_back(need_column(t, name, "--by"));
  for (const std::string& name : q.metrics) metrics.push_back(need_column(t, name, "--metrics"));
  // Groups in the sweep's order (first appearance), not sorted as text.
  std::vector<std::pair<std::vector<std::string>, std::vector<std::size_t>>> groups;
  std::map<std::vector<std::string>, std::size_t> index;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const auto [it, fresh] = index.try_emplace(values_of(t, r, by), groups.size());
    if (fresh) groups.push_back({it->first, {}});
    groups[it->second].second.push_back(r);
  }
  TableResult out;
  out.by = q.by;
  for (const auto& [group, rows] : groups) {
    for (const std::size_t m : metrics) {
      std::vector<double> v;
      for (const std::size_t r : rows) {
        const double x = metric_value(t, r, m);
        if (!std::isnan(x)) v.push_back(x);  // a run that has no value for it (NaN) is left out
      }
      out.groups.push_back({group, t.columns[m], statistic_of(v)});
    }
  }
  if (q.against) {
    out.differences = differences(t, q, by, metrics);
    out.against = q.against->first + "=" + q.against->second;
  }
  return out;
}

std::string table_markdown(const TableResult& t) {
  std::ostringstream o;
  const auto table = [&](const std::vector<GroupRow>& rows, const char* n_name) {
    o << "| " << joined(t.by, " | ") << " | metric | " << n_name << " | mean | sd | 95 % CI | median |\n|";
    for (std::size_t i = 0; i < t.by.size() + 6; ++i) o << "---|";
    o << "\n";
    for (const GroupRow& g : rows) {
      o << "| " << joined(g.group, " | ") << " | " << g.metric << " | " << g.stat.n << " | " << cell(g.stat.mean)
        << " | " << cell(g.stat.sd) << " | [" << cell(g.stat.ci_low) << ", " << cell(g.stat.ci_high) << "] | "
        << cell(g.stat.median) << " |\n";
    }
  };
  table(t.groups, "runs");
  if (!t.against.empty()) {
    o << "\nPaired differences from " << t.against << " (same run number and other keys):\n\n";
    table(t.differences, "pairs");
  }
  return o.str();
}

std::string table_csv(const TableResult& t) {
  std::ostringstream o;
  o << "table," << joined(t.by, ",") << ",metric,n,mean,sd,ci_low,ci_high,median\n";
  const auto rows = [&](const std::vector<GroupRow>& v, const std::string& name) {
    for (const GroupRow& g : v) {
      o << name;
      for (const std::string& k : g.group) o << ',' << (k.find(',') == std::string::npos ? k : "\"" + k + "\"");
      o << ',' << g.metric << ',' << g.stat.n << ',' << cell(g.stat.mean) << ',' << cell(g.stat.sd) << ','
        << cell(g.stat.ci_low) << ',' << cell(g.stat.ci_high) << ',' << cell(g.stat.median) << '\n';
    }
  };
  rows(t.groups, "group");
  rows(t.differences, "difference from " + t.against);
  return o.str();
}

nlohmann::json table_json(const TableResult& t) {
  const auto rows = [&](const std::vector<GroupRow>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (const GroupRow& g : v) {
      nlohmann::json keys;
      for (std::size_t k = 0; k < t.by.size(); ++k) keys[t.by[k]] = g.group[k];
      const auto num = [](double x) { return std::isnan(x) ? nlohmann::json(nullptr) : nlohmann::json(x); };
      a.push_back({{"group", keys},          {"metric", g.metric},          {"n", g.stat.n},
                   {"mean", num(g.stat.mean)}, {"sd", num(g.stat.sd)},        {"ci_low", num(g.stat.ci_low)},
                   {"ci_high", num(g.stat.ci_high)}, {"median", num(g.stat.median)}});
    }
    return a;
  };
  nlohmann::json j{{"by", t.by}, {"groups", rows(t.groups)}};
  if (!t.against.empty()) {
    j["against"] = t.against;
    j["differences"] = rows(t.differences);
  }
  return j;
}

}  // namespace soarsim::sim
