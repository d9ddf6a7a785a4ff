#pragma once
/// @file
/// Points to visit (paper §III, Mission Planner and Point Assigner): PoIs set by
/// the operator and TPs generated from detections. Their positions and whether
/// they have been visited are shared knowledge of the whole team.
///
/// PoIs are fixed over the ground. Thermal points explore a thermal, which drifts
/// with the air mass, so they move with the drift believed for it at their
/// creation: in a wind the second pass meets the thermal the first one found,
/// not the ground it was over (in still air they are fixed).

#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "soarsim/common/enum_names.hpp"
#include "soarsim/common/geometry.hpp"
#include "soarsim/common/ids.hpp"

namespace soarsim::planner {

enum class PointKind : std::uint8_t {
  poi,            ///< point of interest, set by the operator
  thermal_point,  ///< TP1, TPc or TP2 of a detected thermal
};

inline constexpr std::array<std::string_view, 2> kPointKindNames = {"poi", "thermal_point"};
constexpr std::span<const std::string_view> enum_names(PointKind) { return kPointKindNames; }
constexpr std::string_view to_string(PointKind kind) { return name_of(kind); }

struct MissionPoint {
  PointId id;
  PointKind kind = PointKind::poi;
  Vec2 position_m = Vec2::Zero();  ///< where it is at created_s
  bool visited = false;
  double visited_s = 0.0;
  UavId visitor;
  // Thermal points only:
  ThermalId thermal;     ///< the believed thermal they explore
  int sequence = 0;      ///< 0, 1, 2 for TP1, TPc, TP2
  UavId assigned_to;     ///< the UAV that flies them (the detecting one, for now)
  double created_s = 0.0;  ///< when the first detection made them
  Vec2 drift_mps = Vec2::Zero();  ///< their thermal's believed drift then
  bool dropped = false;  ///< no longer to visit (its thermal was identified or forgotten)

  bool open() const { return !visited && !dropped; }
  /// Where it is at t_s over the ground (a PoI: always position_m).
  Vec2 position_at(double t_s) const { return position_m + drift_mps * (t_s - created_s); }
};

/// The points still to visit and those visited: PoIs set at the start, thermal
/// points added on detections and dropped when their thermal is identified or
/// forgotten. Ids are never reused.
class MissionPoints {
 public:
  PointId add_poi(const Vec2& position_m);
  /// Adds (TP1, TPc, TP2) of a believed thermal, where they are at t_s and
  /// moving at drift_mps, assigned to uav.
  std::array<PointId, 3> add_thermal_points(ThermalId thermal, const std::array<Vec2, 3>& points,
                                            const Vec2& drift_mps, UavId uav, double t_s);
  /// Drops the unvisited thermal points of a thermal (they stay listed, marked
  /// dropped); returns their ids.
  std::vector<PointId> drop_thermal_points(ThermalId thermal);
  /// Drops the open thermal points made max_age_s or more before t_s; returns
  /// their thermals (each once, in point order) and ids.
  struct Expired {
    std::vector<ThermalId> thermals;
    std::vector<PointId> points;
  };
  Expired expire_thermal_points(double t_s, double max_age_s);
  /// When the next open thermal point will be max_age_s old (infinity: none open).
  double next_thermal_point_expiry_s(double max_age_s) const;
  /// Marks a point visited. @pre it is not visited
  void visit(std::size_t index, double t_s, UavId uav);

  std::span<const MissionPoint> all() const { return points_; }
  const MissionPoint& operator[](std::size_t i) const { return points_[i]; }
  std::size_t size() const { return points_.size(); }
  std::size_t unvisited_pois() const { return unvisited_pois_; }

 private:
  IdSource<PointId> ids_;
  std::vector<MissionPoint> points_;
  std::size_t unvisited_pois_ = 0;
};

/// What the Autopilot reports of its UAV (paper Fig. 2), the planners' view of it.
struct UavReport {
  UavId id;
  double t_s = 0.0;
  Vec3 position_m = Vec3::Zero();
  double heading_rad = 0.0;
  bool active = true;  ///< false once failed or out of the mission
};

}  // namespace soarsim::planner
