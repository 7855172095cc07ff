// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <optional>
#include <vector>

#include "loopbench/common/ids.h"
#include "loopbench/common/route.h"

/// Merging along the road (expert_merge.cc): vehicles whose paths join the ego's route ahead
/// (an on-ramp, a lane the route moves into, a car cutting in) are projected onto the route as
/// virtual cars, at the arc where they would be now had they always driven along it. The ego
/// then picks a gap between two of them that it can reach in time and slots into it, matching
/// their speed, or waits before the merge point until one comes.
namespace loopbench::agents::expert {

/// A vehicle joining (or on) the ego's route, projected onto it.
struct FlowCar {
  ActorId id;
  double arc{0.0};     ///< m of route arc of its centre, projected to now.
  double speed{0.0};   ///< m/s along the route.
  double length{4.5};  ///< m.
  bool yields{false};  ///< It brakes for the ego (background traffic); flows do not.
  bool joined{false};  ///< Already on the ego's path (else still joining it from the side).
};

/// What the gap choice needs of the ego.
struct MergeSituation {
  double ego_arc{0.0};     ///< m of route arc of the ego's centre.
  double ego_speed{0.0};   ///< m/s.
  double ego_length{4.9};  ///< m.
  double merge_arc{0.0};   ///< m of route arc where the first car's path joins the route.
  double top_speed{13.9};  ///< m/s the ego may drive at.
};

/// The gap chosen: between `front` (the car the ego follows; null for the open road ahead of
/// all) and `rear` (the car that will follow the ego; null when none).
struct MergeGap {
  bool found{false};
  ActorId front;
  ActorId rear;
  double front_arc{1e9};  ///< m of arc of the front car's rear bumper (virtual, now).
  double front_speed{0.0};
};

/// m kept in front of and behind the ego inside a gap, for a flow at `speed` m/s.
double FrontMargin(double speed);
double RearMargin(double speed);

/// Picks the foremost gap of `cars` (sorted by arc, front first) that the ego can enter before
/// the car behind it reaches the merge point, accelerating from its speed; `keep` (the front
/// car of the gap chosen last tick) is kept while still reachable with smaller margins. Always
/// finds the gap behind the last car when no other will do.
/// The highest speed (m/s) at which the route's curvature within `horizon` m of point `from`
/// keeps lateral acceleration under `max_lateral_acceleration` m/s^2, the curvature taken over
/// at least 6 m of route: a short kink where a ramp's lane joins the road (which pure pursuit
/// rounds off) does not read as a hairpin. Speed limits are not applied.
double SpanCurveSpeed(const DenseRoute& route, size_t from, double horizon = 30.0,
                      double max_lateral_acceleration = 2.5);

MergeGap ChooseGap(const std::vector<FlowCar>& cars, const MergeSituation& situation,
                   std::optional<ActorId> keep = std::nullopt);

/// A lane change the route makes: the dense route keeps the lane's heading while its points
/// slant across, from index `start` (still in the old lane) to `end` (in the new one).
struct RouteLaneChange {
  size_t start{0};
  size_t end{0};
  double shift{0.0};  ///< m sideways, positive left.
};

/// The lane changes of `route` that move 2.5 m or more sideways outside junctions, in order;
/// changes the same way less than 5 m apart are one (two lanes at once).
std::vector<RouteLaneChange> FindLaneChanges(const DenseRoute& route);

/// A vehicle near the lanes a lane change moves into, in a frame along the ego's old lane.
struct LaneCar {
  ActorId id;
  double s{0.0};       ///< m along the old lane, of its centre.
  double d{0.0};       ///< m to the left of the old lane's centre line.
  double speed{0.0};   ///< m/s along the lane.
  double length{4.5};  ///< m.
  double width{1.9};   ///< m.
  bool yields{false};  ///< It brakes for the ego (background traffic).
};

/// A lane change to be made from now on.
struct LaneChangeManoeuvre {
  double ego_s{0.0};       ///< m along the old lane, of the ego's centre.
  double ego_d{0.0};       ///< m the ego is left of the old lane's centre line now.
  double ego_speed{0.0};   ///< m/s.
  double ego_length{4.9};  ///< m.
  double ego_width{2.1};   ///< m.
  double shift{0.0};       ///< m to the left the ego ends up (the new lane's centre).
  double distance{20.0};   ///< m of road over which it moves across.
  double done{0.0};        ///< m of `distance` already behind the ego (a change under way).
  double top_speed{13.9};  ///< m/s the ego speeds up to if it is slower.
};

/// Whether the lane change keeps FrontMargin / RearMargin (a car that yields: 2 m behind) to
/// every car in `cars` while its body overlaps theirs sideways, from now until 3 s after it is
/// across (a smooth cubic sideways profile), the cars keeping their speed and lateral place, the
/// ego its speed (or speeding up at
/// 2 m/s^2 to `top_speed` when slower than 3 m/s).
bool LaneChangeIsClear(const std::vector<LaneCar>& cars, const LaneChangeManoeuvre& manoeuvre);

/// Where to line up beside the cars of the new lane while holding the old one: a gap between
/// two of them (or behind or ahead of them all) with the margins and 2 m to spare.
struct LaneSlot {
  bool found{false};
  double s{0.0};      ///< m along the old lane of the gap's middle, now.
  double speed{0.0};  ///< m/s the gap moves at.
  ActorId rear;       ///< The car behind the gap (null: ahead of all of them).
};
/// m the ego at `ego_s` m and `ego_speed` m/s would be behind the middle of `slot` once it has
/// matched the slot's speed at 1.5 m/s^2 (negative: ahead of it).
double SlotError(const LaneSlot& slot, double ego_s, double ego_speed);
/// The gap with the smallest SlotError; the gap behind `keep` while it still fits and is not
/// 10 m worse.
LaneSlot ChooseLaneSlot(const std::vector<LaneCar>& cars, double ego_s, double ego_speed,
                        double ego_length, std::optional<ActorId> keep = std::nullopt);

/// What the expert keeps of the lane changes of its route from tick to tick.
struct LaneChangeState {
  const DenseRoute* route{nullptr};  ///< The route the changes were found on.
  size_t route_size{0};
  std::vector<RouteLaneChange> changes;
  std::vector<double> arc;  ///< m of arc by route index.
  size_t next{0};           ///< The change ahead (index into `changes`).
  enum class Mode { kNone, kRoute, kHold, kPlanned };
  Mode mode{Mode::kNone};
  double plan_start{0.0};       ///< m of arc where the planned move across begins.
  double plan_distance{0.0};    ///< m it takes.
  double plan_from{0.0};        ///< m left of the old lane the ego was when it began.
  size_t deadline{0};           ///< Route index by which the ego must be across.
  double acceleration{1e9};     ///< m/s^2 bound the lane change puts on the ego this tick.
  std::vector<ActorId> cars;    ///< Cars of the lanes moved into this tick.
  std::optional<ActorId> slot;  ///< The car behind the gap lined up with (kHold).
  DenseRoute planned;           ///< The route the expert drives while holding or moving across.
};

}  // namespace loopbench::agents::expert
