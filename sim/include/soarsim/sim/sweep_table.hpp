#pragma once
/// @file
/// Statistics of a sweep by group (soarsim table): a sweep's summary.csv read
/// back, grouped by any of its columns (the swept keys, uavs, ...), and for each
/// group and metric the count, mean, standard deviation, a 95 % confidence
/// interval of the mean (Student t, n - 1 degrees of freedom) and the median.
/// Against a reference group (KEY=V), the paired differences: a run of a group is
/// paired with the run of the reference that has the same run number and the same
/// value of every other identifying column (uavs and every swept key but KEY) —
/// the runs that share their random numbers (sweep.hpp).

#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace soarsim::sim {

/// Bad use of a sweep table (an unknown column, a missing file): exit 2.
class SweepTableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// summary.csv as text cells, with what the sweep knows of its columns.
struct SweepTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> swept;  ///< the swept keys (between run and the summary's keys)
  std::optional<std::size_t> column(const std::string& name) const;
  /// The run number of row r within its point and UAV count (from its file name).
  int run_number(std::size_t r) const;
};

/// Reads DIR/summary.csv. @throws SweepTableError
SweepTable read_sweep_table(const std::string& folder);

/// Mean, spread and interval of one metric over n values.
struct Statistic {
  std::size_t n = 0;
  double mean = 0.0, sd = 0.0, ci_low = 0.0, ci_high = 0.0, median = 0.0;
};

/// Statistic of values; sd and the interval need two values (NaN otherwise).
Statistic statistic_of(const std::vector<double>& values);

struct GroupRow {
  std::vector<std::string> group;  ///< the values of the --by columns
  std::string metric;
  Statistic stat;
};

struct TableRequest {
  std::vector<std::string> by;       ///< empty: the swept keys and uavs
  std::vector<std::string> metrics;  ///< empty: elapsed_s, thermals_detected, mission_complete, separation_losses
  std::optional<std::pair<std::string, std::string>> against;  ///< KEY=V, KEY one of by
};

struct TableResult {
  std::vector<std::string> by;
  std::vector<GroupRow> groups;
  std::vector<GroupRow> differences;  ///< with against: each group less the reference (paired)
  std::string against;                ///< "KEY=V" or empty
};

/// @throws SweepTableError on an unknown column, a metric that is not a number,
/// or a reference group that is not in the sweep
TableResult tabulate(const SweepTable& table, TableRequest request);

std::string table_markdown(const TableResult& t);
std::string table_csv(const TableResult& t);
nlohmann::json table_json(const TableResult& t);

}  // namespace soarsim::sim
