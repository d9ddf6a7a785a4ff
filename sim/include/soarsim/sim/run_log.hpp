#pragma once
/// @file
/// What a run records, in memory, until it is written to HDF5 (run_output.hpp):
/// each UAV's track at the log period, and one table per kind of event.

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace soarsim::sim {

/// One UAV's track, sampled at the log period, at its failure and at the end.
/// Columns are parallel arrays; mode holds FlightMode values.
struct UavTrack {
  std::vector<double> t_s, x_m, y_m, z_m, heading_rad, bank_rad, climb_rate_mps;
  std::vector<std::int8_t> mode;

  std::size_t size() const { return t_s.size(); }
};

/// A table of events of one kind: named, typed columns, one row per event.
/// Integer columns hold ids and counts (exact up to 2^53).
class EventTable {
 public:
  enum class Type : std::uint8_t { f64, i64 };
  struct Column {
    std::string name;
    Type type = Type::f64;
  };

  EventTable(std::string name, std::vector<Column> columns);

  /// Appends one row. @throws std::invalid_argument if row has the wrong length.
  void append(std::initializer_list<double> row);

  const std::string& name() const { return name_; }
  const std::vector<Column>& columns() const { return columns_; }
  std::size_t rows() const { return columns_.empty() ? 0 : values_.size() / columns_.size(); }
  double at(std::size_t row, std::size_t column) const {
    return values_[row * columns_.size() + column];
  }
  /// Index of the named column. @throws std::out_of_range
  std::size_t column(const std::string& name) const;

 private:
  std::string name_;
  std::vector<Column> columns_;
  std::vector<double> values_;  // row-major
};

/// Everything a run logged.
struct RunLog {
  std::vector<UavTrack> tracks;  ///< by UAV index (= UAV id)
  std::vector<EventTable> events;
  /// True thermal centres at the log period: t_s, thermal, x_m, y_m, peak_mps.
  EventTable thermal_track{"track", {{"t_s", EventTable::Type::f64},
                                     {"thermal", EventTable::Type::i64},
                                     {"x_m", EventTable::Type::f64},
                                     {"y_m", EventTable::Type::f64},
                                     {"peak_mps", EventTable::Type::f64}}};

  /// The table called name. @throws std::out_of_range
  EventTable& table(const std::string& name);
  const EventTable& table(const std::string& name) const;
};

}  // namespace soarsim::sim
