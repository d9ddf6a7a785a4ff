#pragma once
/// @file
/// The Thermal Manager's access control (paper §III, models.md §4): each UAV's
/// use of a thermal is a slot (entry time, entry altitude, climb rate, top);
/// it climbs linearly from entry to top and then leaves. Two slots in one
/// thermal are safe when, over the time both climb, the climbers never cross in
/// altitude and stay at least d_safety apart. A plan that enters a thermal gets
/// the earliest safe entry time; the UAV circles outside and waits until then.

#include <optional>
#include <span>
#include <vector>

#include "soarsim/common/ids.hpp"

namespace soarsim::planner {

struct ClimbSlot {
  UavId uav;
  ThermalId thermal;
  double entry_s = 0.0;
  double entry_z_m = 0.0;
  double climb_rate_mps = 1.9;
  double top_m = 0.0;  ///< where the climb ends

  double exit_s() const { return entry_s + std::max(0.0, top_m - entry_z_m) / climb_rate_mps; }
  double z_at(double t_s) const;
};

/// Two slots are safe together (any thermals: different thermals always are).
bool slots_compatible(const ClimbSlot& a, const ClimbSlot& b, double d_safety_m);

/// A climb the planner wants: it arrives at arrival_s at arrival_z_m and, if it
/// must wait, circles outside losing sink_mps.
struct ClimbRequest {
  UavId uav;
  ThermalId thermal;
  double arrival_s = 0.0;
  double arrival_z_m = 0.0;
  double sink_mps = 1.11;
  double climb_rate_mps = 1.9;
  double top_m = 0.0;
  double lowest_entry_z_m = 0.0;  ///< waiting must not take it below this
};

/// The earliest safe slot for request against the slots of the other UAVs, or
/// none if waiting would take it below lowest_entry_z_m.
std::optional<ClimbSlot> earliest_safe_slot(const ClimbRequest& request,
                                            std::span<const ClimbSlot> others, double d_safety_m);

/// The slots the UAVs' current plans hold (one UAV may hold several in a chain).
class ThermalAccess {
 public:
  /// Replaces a UAV's slots.
  void set(UavId uav, std::vector<ClimbSlot> slots);
  void clear(UavId uav) { set(uav, {}); }
  /// Every slot of the other UAVs in the thermal.
  std::vector<ClimbSlot> others_in(ThermalId thermal, UavId uav) const;
  std::span<const ClimbSlot> all() const { return slots_; }

 private:
  std::vector<ClimbSlot> slots_;
};

}  // namespace soarsim::planner
