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

}  // namespace loopbench::agents::expert
