#pragma once
/// @file
/// What a run records, in memory, until it is written to HDF5 (run_output.hpp):
/// each UAV's track at the log period, the true thermals' centres, and one
/// table per kind of event (events.hpp). Every record is typed (record.hpp).

#include <cstdint>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "soarsim/common/ids.hpp"
#include "soarsim/sim/autopilot.hpp"
#include "soarsim/sim/events.hpp"
#include "soarsim/sim/record.hpp"

namespace soarsim::sim {

/// One sample of a UAV's track (/uavs/<id>/: one 1-D dataset per field).
struct TrackSample {
  double t_s = 0.0;
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  double heading_rad = 0.0;
  double bank_rad = 0.0;
  double climb_rate_mps = 0.0;
  FlightMode mode = FlightMode::glide;
  static constexpr RecordInfo info{
      "uavs", "one UAV's track at the log period, at its failure and at the end"};
  static constexpr auto fields() {
    using R = TrackSample;
    return std::tuple{field("t_s", &R::t_s, "s", "simulated time"),
                      field("x_m", &R::x_m, "m", "east"), field("y_m", &R::y_m, "m", "north"),
                      field("z_m", &R::z_m, "m", "altitude"),
                      field("heading_rad", &R::heading_rad, "rad", "from x, counter-clockwise"),
                      field("bank_rad", &R::bank_rad, "rad", "the bank commanded (limited)"),
                      field("climb_rate_mps", &R::climb_rate_mps, "m/s", "over the last step"),
                      field("mode", &R::mode, "", "the autopilot's mode").stored_as(Storage::i8)};
  }
};

/// A true thermal's centre at one time (/thermals/track).
struct ThermalTrackSample {
  double t_s = 0.0;
  ThermalId thermal;
  double x_m = 0.0, y_m = 0.0, peak_mps = 0.0;
  static constexpr RecordInfo info{"track", "true thermal centres at the log period (truth)"};
  static constexpr auto fields() {
    using R = ThermalTrackSample;
    return std::tuple{field("t_s", &R::t_s, "s", "simulated time"),
                      field("thermal", &R::thermal, "", "true thermal id"),
                      field("x_m", &R::x_m, "m", "centre"), field("y_m", &R::y_m, "m", ""),
                      field("peak_mps", &R::peak_mps, "m/s", "peak vertical velocity after decay")};
  }
};

/// One thermal's parameters (/thermals/all: at birth; a field file's
/// /thermals/truth: at its time).
struct ThermalRecord {
  ThermalId id;
  double x_m = 0.0, y_m = 0.0, peak_mps = 0.0, radius_m = 0.0, max_altitude_m = 0.0;
  double drift_x_mps = 0.0, drift_y_mps = 0.0, birth_s = 0.0, lifetime_s = 0.0;
  static constexpr RecordInfo info{"all", "every thermal that lived, at its birth (truth)"};
  static constexpr auto fields() {
    using R = ThermalRecord;
    return std::tuple{field("id", &R::id, "", "true thermal id"), field("x_m", &R::x_m, "m", "centre"),
                      field("y_m", &R::y_m, "m", ""),
                      field("peak_mps", &R::peak_mps, "m/s", "peak vertical velocity"),
                      field("radius_m", &R::radius_m, "m", ""),
                      field("max_altitude_m", &R::max_altitude_m, "m", "no lift at and above"),
                      field("drift_x_mps", &R::drift_x_mps, "m/s", ""),
                      field("drift_y_mps", &R::drift_y_mps, "m/s", ""),
                      field("birth_s", &R::birth_s, "s", ""),
                      field("lifetime_s", &R::lifetime_s, "s", "")};
  }
};

/// A PoI at the end of the run (/pois/: one 1-D dataset per field).
struct PoiRecord {
  PointId id;
  double x_m = 0.0, y_m = 0.0;
  double visit_t_s = 0.0;
  UavId visitor;
  static constexpr RecordInfo info{"pois", "every PoI at the end of the run"};
  static constexpr auto fields() {
    using R = PoiRecord;
    return std::tuple{field("id", &R::id, "", ""), field("x_m", &R::x_m, "m", ""),
                      field("y_m", &R::y_m, "m", ""),
                      field("visit_t_s", &R::visit_t_s, "s", "NaN if not visited"),
                      field("visitor", &R::visitor, "", "-1 if none")};
  }
};

/// One kind of records as a table of numbers (ids, flags and enums as their
/// values), for readers that go by name rather than by type: tests, scripts,
/// bindings. Built from the typed records; the field list names its columns.
class EventTable {
 public:
  template <class R>
  static EventTable of(const std::vector<R>& records) {
    EventTable t;
    t.name_ = std::string(R::info.name);
    t.columns_ = field_infos<R>();
    for (const R& r : records) {
      for_each_value(r, [&](const FieldInfo&, const auto& v) { t.values_.push_back(cell_value(v)); });
    }
    return t;
  }

  const std::string& name() const { return name_; }
  const std::vector<FieldInfo>& columns() const { return columns_; }
  std::size_t rows() const { return columns_.empty() ? 0 : values_.size() / columns_.size(); }
  double at(std::size_t row, std::size_t column) const { return values_[row * columns_.size() + column]; }
  /// Index of the named column. @throws std::out_of_range
  std::size_t column(std::string_view name) const;

 private:
  std::string name_;
  std::vector<FieldInfo> columns_;
  std::vector<double> values_;  // row-major
};

/// Everything a run logged.
struct RunLog {
  std::vector<std::vector<TrackSample>> tracks;  ///< by UAV index (= UAV id)
  EventLog events;
  std::vector<ThermalTrackSample> thermal_track;

  /// The events called name (an EventLog kind's info.name) as a table. @throws std::out_of_range
  EventTable table(std::string_view name) const;
};

}  // namespace soarsim::sim
