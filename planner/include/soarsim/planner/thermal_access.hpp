#pragma once
/// @file
/// The Thermal Manager's access control (paper §III, models.md §4): each UAV's
/// use of a thermal is a slot (entry time, entry altitude, climb rate, top);
/// it climbs linearly from entry to top and then leaves. Two slots in one
/// thermal are safe when, over the time both climb, the climbers never cross in
/// altitude and stay at least d_safety apart. A plan that enters a thermal gets
/// the earliest safe entry time; the UAV circles outside and waits until then.

#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "soarsim/common/geometry.hpp"
#include "soarsim/common/ids.hpp"
#include "soarsim/common/paper.hpp"

namespace soarsim::planner {

struct ClimbSlot {
  UavId uav;
  ThermalId thermal;
  double entry_s = 0.0;
  double entry_z_m = 0.0;
  double climb_rate_mps = paper::kClimbRate_mps;
  double top_m = 0.0;  ///< where the climb ends
  /// The wait outside before the entry, if any (hold_from_s < entry_s): from
  /// hold_from_s, arriving at hold_z_m, on a circle whose centre is
  /// hold_offset_m from the thermal's (it drifts with the thermal). Infinite: no wait.
  double hold_from_s = std::numeric_limits<double>::infinity();
  double hold_z_m = 0.0;
  Vec2 hold_offset_m = Vec2::Zero();
  /// When the UAV was first granted a slot in this thermal, carried over while its
  /// plans keep one there: its place in the thermal's queue.
  double queued_s = 0.0;

  bool holds() const { return hold_from_s < entry_s; }
  double exit_s() const { return entry_s + std::max(0.0, top_m - entry_z_m) / climb_rate_mps; }
  double z_at(double t_s) const;
};

/// Where a climb in progress circles, as its climber reports it (its
/// autopilot's circle, centring included): a slot says when and how high a UAV
/// climbs; this says where, once it has begun.
struct ClimbCircle {
  UavId uav;
  ThermalId thermal;
  double t_s = 0.0;
  Vec2 centre_m = Vec2::Zero();   ///< at t_s
  Vec2 drift_mps = Vec2::Zero();  ///< how the centre moves
  double radius_m = 0.0;          ///< the largest it may grow to (a search's circle grows)
  double z_m = 0.0;               ///< the climber's altitude at t_s

  Vec2 centre_at(double t) const { return centre_m + drift_mps * (t - t_s); }
};

/// Two slots are safe together (any thermals: different thermals always are).
bool slots_compatible(const ClimbSlot& a, const ClimbSlot& b, double d_safety_m);

/// The thermal's queue: a slot keeps clear of every climb begun by now_s and of
/// every slot queued before it (equal times by UAV id). A slot queued after it fits
/// around it instead, so a UAV ahead that replans a little later or lower keeps its
/// place and the UAV behind moves back; slots that each kept clear of all others
/// made the two swap places at every replanning, both waiting longer each time.
bool keeps_clear_of(const ClimbSlot& mine, const ClimbSlot& other, double now_s);

/// A climb the planner wants: it arrives at arrival_s at arrival_z_m and, if it
/// must wait, circles outside losing sink_mps.
struct ClimbRequest {
  UavId uav;
  ThermalId thermal;
  double arrival_s = 0.0;
  double arrival_z_m = 0.0;
  double sink_mps = paper::kSinkRate_mps;
  double climb_rate_mps = paper::kClimbRate_mps;
  double top_m = 0.0;
  double lowest_entry_z_m = 0.0;  ///< waiting must not take it below this
  /// A slot behind another climber is timed this much more than d_safety below
  /// it; one that is new to the thermal (keeps_place false) is also checked so
  /// against every slot there. One that keeps its place (its plan already held a
  /// slot in this thermal) is checked at d_safety alone.
  double margin_m = 0.0;
  bool keeps_place = false;
  double queued_s = 0.0;  ///< the slot's place in the queue (ClimbSlot::queued_s)
};

/// The earliest safe slot for request against the slots of the other UAVs (at
/// d_safety, plus the request's margin as it says), or none if waiting would
/// take it below lowest_entry_z_m. The caller passes the slots it must keep clear
/// of (keeps_clear_of).
std::optional<ClimbSlot> earliest_safe_slot(const ClimbRequest& request,
                                            std::span<const ClimbSlot> others, double d_safety_m);

/// The slots the UAVs' current plans hold (one UAV may hold several in a chain).
class ThermalAccess {
 public:
  /// Replaces a UAV's slots.
  void set(UavId uav, std::vector<ClimbSlot> slots);
  void clear(UavId uav) { set(uav, {}); }
  /// The slots in thermal from are in thermal to (two beliefs of one thermal merged).
  void rename(ThermalId from, ThermalId to);
  /// Every slot of the other UAVs in the thermal.
  std::vector<ClimbSlot> others_in(ThermalId thermal, UavId uav) const;
  std::span<const ClimbSlot> all() const { return slots_; }

 private:
  std::vector<ClimbSlot> slots_;
};

/// The vertical rule in flight. Slots assume every climber reaches its exit
/// altitude; one that stops short (a top lower than believed, weaker lift)
/// would be caught by the climber below. So a climber is held level while a UAV
/// above it (circling in the same thermal, within horizontal_reach_m, on an
/// orbit that comes within horizontal_reach_m of its own, or on its way into the
/// same thermal and within horizontal_reach_m of the climber's circle) is less
/// than vertical_gap_m higher and not climbing nearly as fast, or less than
/// minimum_gap_m higher whatever its rate (a climb already in progress can be
/// extended past the slots others planned around); it climbs on once that UAV
/// has gone or climbs again; and a UAV above that holds it and sinks makes way
/// (climbs_making_way). No UAV enters a thermal where another circles less
/// than minimum_gap_m above or below it, or less than vertical_gap_m below it
/// (the engine's entry gate, sim::Autopilot::gate_entry): it waits outside.
struct ClimbStackRule {
  double horizontal_reach_m = 65.0;  ///< the horizontal minimum plus the stacking margin
  double vertical_gap_m = 40.0;      ///< max(vertical minimum, d_safety) plus the stacking margin
  double nominal_climb_rate_mps = paper::kClimbRate_mps;
  /// The UAV above keeps ahead while its recent climb rate is within this of the nominal.
  double keep_ahead_margin_mps = 0.3;
  /// max(vertical minimum, d_safety): a UAV above closer than this holds the
  /// climber below whatever the two climb at (climbing on would keep the gap
  /// below the minimum at best).
  double minimum_gap_m = 25.0;
  /// A climber sinking onto one it holds makes way (climbs_making_way) once its
  /// climb has lasted this long: before, its recent climb rate still carries the
  /// glide's sink (three time constants of the engine's 5 s low-pass), and a UAV
  /// just in would leave, replan into the thermal and leave again.
  double make_way_after_s = 15.0;

  /// The entry gate's window: a UAV above_m over a climber in the thermal it
  /// enters (negative: below it) may not enter.
  bool bars_entry(double above_m) const {
    return std::abs(above_m) < minimum_gap_m || (above_m > 0.0 && above_m < vertical_gap_m);
  }
};

/// One UAV as the stacking rule sees it.
struct StackedUav {
  UavId uav;
  bool active = true;       ///< false once out of the mission
  bool climbing = false;    ///< climbing in a thermal now (its autopilot commands a climb)
  ThermalId circling_in;    ///< the thermal it circles in (climbing or held), or none
  /// The thermal whose entry it flies to next (or waits outside), or none. A UAV
  /// gliding in above a climber, later than its slot (a maneuver on the way),
  /// sinks toward the climber rising under it: the slot that kept them apart
  /// assumed it would enter on time.
  ThermalId entering;
  Vec3 position_m = Vec3::Zero();
  /// The circle it flies while circling (orbit_radius_m 0: not circling). Two
  /// beliefs of one thermal, or two thermals side by side, put two climbers on
  /// orbits that come close once a turn though their thermals differ.
  Vec2 orbit_centre_m = Vec2::Zero();
  double orbit_radius_m = 0.0;
  double climb_rate_mps = 0.0;  ///< recent climb rate (low-passed over a few seconds)
  double climb_age_s = 0.0;     ///< how long its climb has lasted (circling in a thermal)
};

/// Who holds a climber level: the UAV above and the gap to it.
struct HeldClimb {
  UavId above;
  double gap_m = 0.0;
};

/// For each UAV (same order), the UAV above that holds its climb level, or none.
/// Among UAVs at exactly one altitude the higher index counts as above.
std::vector<std::optional<HeldClimb>> held_climbs(std::span<const StackedUav> uavs,
                                                  const ClimbStackRule& rule);

/// For each UAV (same order), whether it ends its climb now to make way: it
/// circles in a thermal (for at least the rule's make_way_after_s), holds a
/// climber below it (held, from held_climbs) and sinks (its recent climb rate
/// below zero: off the core, or above the top). The
/// climber below is held level and cannot get out of its way; sinking on, it
/// would come down onto it (stress missions 4819 of seed 1 and 2572 of seed 3).
std::vector<bool> climbs_making_way(std::span<const StackedUav> uavs,
                                    std::span<const std::optional<HeldClimb>> held, const ClimbStackRule& rule);

}  // namespace soarsim::planner
