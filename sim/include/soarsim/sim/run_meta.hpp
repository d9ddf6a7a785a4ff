#pragma once
/// @file
/// /meta of a run file (and of a field file): what made it.

#include <cstdint>
#include <string>
#include <tuple>

#include "soarsim/sim/record.hpp"

namespace soarsim::sim {

struct RunMeta {
  std::string soarsim_version;
  std::string soarsim_build;
  std::uint64_t seed = 0;
  std::string scenario_file;
  std::string scenario_yaml;
  double dt_s = 0.0;
  double log_period_s = 0.0;
  std::string frame;

  static constexpr RecordInfo info{"meta", "what made the file"};
  static constexpr auto fields() {
    using R = RunMeta;
    return std::tuple{
        field("soarsim_version", &R::soarsim_version, "", ""),
        field("soarsim_build", &R::soarsim_build, "",
              "the git commit built, with -dirty-HASH (a hash of the diff) for uncommitted changes, or unknown")
            .as_provenance(),
        field("seed", &R::seed, "", "the run's seed"),
        field("scenario_file", &R::scenario_file, "", "the path it was read from").as_provenance(),
        field("scenario_yaml", &R::scenario_yaml, "", "the scenario file's text"),
        field("dt_s", &R::dt_s, "s", "the engine's step"),
        field("log_period_s", &R::log_period_s, "s", "track sampling period"),
        field("frame", &R::frame, "", "axes and angle conventions")};
  }
};

/// /meta attributes added when the scenario has environment.origin: where (0, 0, 0)
/// of the local frame is on the WGS-84 ellipsoid, for exports.
struct OriginMeta {
  double origin_latitude_deg = 0.0;
  double origin_longitude_deg = 0.0;
  double origin_altitude_m = 0.0;

  static constexpr RecordInfo info{"meta", "with environment.origin"};
  static constexpr auto fields() {
    using R = OriginMeta;
    return std::tuple{field("origin_latitude_deg", &R::origin_latitude_deg, "deg", "WGS-84"),
                      field("origin_longitude_deg", &R::origin_longitude_deg, "deg", ""),
                      field("origin_altitude_m", &R::origin_altitude_m, "m", "above the ellipsoid")};
  }
};

/// /meta attribute added when keys were set from outside the file (a sweep's
/// grid point, `soarsim sweep --set`): applied over scenario_yaml.
struct SettingsMeta {
  std::string settings;

  static constexpr RecordInfo info{"meta", "with settings"};
  static constexpr auto fields() {
    return std::tuple{field("settings", &SettingsMeta::settings, "",
                            "with settings: key=value;... applied over scenario_yaml (a sweep's grid point)")};
  }
};

}  // namespace soarsim::sim
