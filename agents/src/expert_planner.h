// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "loopbench/agents/planner.h"

#include "expert_gap.h"
#include "expert_merge.h"
#include "route_following.h"

namespace loopbench::agents {

/// Tunable constants of the rule-based expert.
struct ExpertParams {
  double horizon{60.0};             ///< m of route scanned for obstacles and stop lines.
  double corridor_half_width{1.3};  ///< m beyond the obstacle's half width.
  double time_headway{1.5};         ///< s, IDM T.
  double min_gap{4.0};              ///< m, IDM s0 (bumper to bumper).
  double comfortable_braking{3.0};  ///< m/s^2, IDM b.
  double max_acceleration{2.0};     ///< m/s^2, IDM a.
  double prediction_time{1.0};      ///< s: actors are also checked where they will be then.
  bool react_to_actors{true};
  bool react_to_lights{true};
  bool bypass_obstacles{true};  ///< Pass stopped scenario obstacles that block the lane.
  double bypass_detect_range{
      40.0};                     ///< m ahead within which a blocking obstacle is planned around.
  double bypass_margin{0.6};     ///< m of lateral clearance kept from a passed obstacle.
  double bypass_ramp{10.0};      ///< m over which the ego shifts sideways (and back).
  double bypass_wait_gap{9.0};   ///< m behind the obstacle where the ego waits for a gap.
  double bypass_hold_time{2.0};  ///< s held up behind an obstacle before passing it.
  double bypass_speed{8.0};      ///< m/s, speed cap while shifted.
  // Yielding (expert_junction.cc): other actors' paths are predicted over `conflict_horizon`
  // and the ego gives way where one would be in the ego's path when the ego is.
  bool yield_to_crossing{true};
  double conflict_horizon{6.0};     ///< s of prediction of other actors' paths.
  double conflict_margin{0.6};      ///< s of time gap wanted before and after an actor.
  double conflict_lookahead{45.0};  ///< m of route ahead where conflicts are looked for.
  bool stop_at_stop_signs{true};
  double stop_sign_hold{0.3};     ///< s standing still at a stop sign before going on.
  bool slow_when_occluded{true};  ///< Cap the speed where trucks hide a junction ahead.
  bool yield_to_emergency{true};  ///< Move over a lane for emergency vehicles from behind.
  double lane_width{3.5};         ///< m: the sideways move to the next lane.
  /// Merge into reachable gaps of vehicles joining the route (expert_merge.cc).
  bool merge_into_gaps{true};
};

/// The privileged rule-based planner: follows the route by pure pursuit, keeps an IDM gap to
/// whatever is in its corridor, stops at red (and catchable yellow) lights and at stop signs,
/// gives way to actors whose predicted path crosses its own, and passes stopped obstacles.
class ExpertPlanner final : public Planner {
 public:
  explicit ExpertPlanner(const ExpertParams& params = {}) : params_(params) {}
  void Reset(std::uint64_t seed) override;
  VehicleControl Step(const Observation& observation) override;
  bool privileged() const override { return true; }

 private:
  /// Bumper-to-bumper gap (m) and speed along the route (m/s) of the closest thing ahead.
  struct Leader {
    double gap{1e9};
    double speed{0.0};
  };
  /// What the expert remembers of an actor from the last tick, to estimate turn and braking.
  struct Track {
    double heading{0.0};       ///< rad, of the velocity (of the pose when standing).
    double speed{0.0};         ///< m/s.
    double yaw_rate{0.0};      ///< rad/s, smoothed.
    double acceleration{0.0};  ///< m/s^2 along the path, smoothed.
    double time{0.0};          ///< s when seen.
    double first_seen{0.0};    ///< s when it appeared.
    int stream{-1};            ///< Index in streams_, or -1.
  };
  Leader FindLeader(const Observation& observation) const;
  /// Plans a sideways pass around stopped scenario obstacles blocking the route ahead (once
  /// `held` up by them) and slow cyclists in the lane: sets bypass_ when the gap to other
  /// traffic (oncoming included) allows it, else waiting_for_gap_.
  void PlanBypass(const Observation& observation, bool held);
  /// Keeps an active pass shifted until the moving cyclists it passes are well behind, and
  /// gives a pass up (back into the lane behind the obstacles) while the ego is not yet beside
  /// them and oncoming traffic no longer leaves the gap.
  void KeepBypassPastMovers(const Observation& observation);
  /// Whether traffic other than the obstacles leaves room for the pass in `profile`.
  /// m/s: the speed cap while shifting out along `profile`, for its ramp's length (the
  /// cautious one when passing moving cyclists).
  double PullOutSpeed(const LateralProfile& profile, bool passing_movers) const;
  bool BypassIsClear(const Observation& observation, const LateralProfile& profile,
                     const std::vector<size_t>& cluster) const;
  double IdmAcceleration(double speed, double desired_speed, const Leader& leader) const;
  /// Moves over a lane to the left for an emergency vehicle with its lights on that comes up
  /// behind in the ego's lane (when the target lane has the gap), and keeps the shift until it
  /// has gone by.
  void YieldToEmergency(const Observation& observation);

  /// A virtual leader at the ego's bumper while the ego stands beside its route lane (pulling
  /// out of a parking slot) and a vehicle in that lane is beside it or closing in from behind.
  Leader MergeLeader(const Observation& observation) const;

  // expert_junction.cc
  /// Updates tracks_ from this tick's actors.
  void UpdateTracks(const Observation& observation);
  /// A vehicle seen for the first time at `time` s: its stream (streams_) when it is a
  /// scenario car appearing where others have.
  void NoteAppearance(const ActorView& actor, double time, Track& track);
  /// A virtual leader where the ego must stop for a stop sign it has not yet stopped at.
  Leader StopSignLeader(const Observation& observation);
  /// A virtual leader before the first place where another actor's predicted path meets the
  /// ego's within the time margin, unless the ego can no longer stop before it. `held_speed`
  /// m/s: a cap below the route's speed limits and curves that holds the ego now (an
  /// obstacle's pass, an emergency vehicle, an occlusion), 1e9 when there is none.
  Leader ConflictLeader(const Observation& observation, double held_speed);
  /// Speed cap (m/s) while large vehicles beside the path hide the junction ahead: low enough
  /// to stop before it for an actor that comes out from behind them. Huge when unobstructed.
  double OcclusionSpeedCap(const Observation& observation) const;
  /// Arc length (m) of the ego's centre along the route.
  double EgoArc(const Observation& observation) const;

  // expert_merge.cc
  /// Merging along the road: the acceleration (m/s^2) that slots the ego into a reachable gap
  /// of the vehicles whose paths join its route ahead (or waits before the merge point), with a
  /// short headway while a flow car that does not brake for it follows close; 1e9 when there is
  /// no merge. Sets merge_joining_, merge_flow_, merge_active_ and merge_floor_.
  double MergeAcceleration(const Observation& observation, double desired_speed);
  /// The merge's part of MergeAcceleration (the gap among cars joining the route).
  double MergeGapAcceleration(const Observation& observation, double desired_speed);
  /// Holds back a lane change the route makes until the lanes it moves into have a gap, lined
  /// up with it at its speed, then moves across from where the ego is: the observation with
  /// the route the expert drives this tick (the route itself, or lane_change_.planned).
  const Observation& HoldLaneChange(const Observation& observation);
  /// Whether `id` joins the route ahead and the merge handles it (not the crossing logic).
  bool IsMergePartner(ActorId id) const;
  /// Whether `id` is one of the cars of an active merge (not the ordinary gap keeping).
  bool InMergeFlow(ActorId id) const;

  ExpertParams params_;
  RouteFollower follower_;
  LateralProfile bypass_;    ///< Active sideways shift; offset 0 when none.
  std::vector<double> arc_;  ///< Cumulative arc length (m) of the route, by index.
  const DenseRoute* arc_route_{nullptr};
  bool waiting_for_gap_{false};  ///< A bypass is planned but traffic does not allow it yet.
  size_t wait_index_{0};         ///< Route index where the full sideways shift must begin.
  double held_since_{0.0};       ///< s: last time the ego moved at 1 m/s or more.
  std::map<ActorId, Track> tracks_;
  std::vector<ActorId> passing_;         ///< Moving actors the active pass goes around.
  std::vector<ActorId> bypass_cluster_;  ///< Stopped obstacles the active pass goes around.
  double bypass_rear_{0.0};              ///< m of arc: the rear of the first of them.
  ActorId emergency_;                    ///< Emergency vehicle the active shift lets by.
  double emergency_wait_speed_{1e9};     ///< m/s cap to fall behind a car in the lane moved to.
  std::vector<ActorId> yielding_;        ///< Actors given way to on the last tick.
  std::vector<std::string> stops_done_;  ///< Stop signs already stopped at (ids).
  double pending_stop_arc_{1e18};  ///< m of arc where the ego must next stand for a stop sign.
  double standing_since_{-1.0};    ///< s since the ego stands still; < 0 when moving.
  expert::GapState gap_;           ///< Gap acceptance (expert_junction.cc).
  std::vector<expert::Stream> streams_;  ///< Flows seen appearing (expert_junction.cc).
  std::vector<ActorId> gap_partners_;    ///< Actors whose paths the taken gap passes between.
  std::vector<ActorId> merge_joining_;   ///< Vehicles joining the route ahead (expert_merge.cc).
  std::vector<ActorId> merge_flow_;      ///< All cars of the active merge, front first.
  bool merge_active_{false};
  double merge_floor_{-1e9};                ///< m/s^2 the ego keeps at least while merging ahead.
  double merge_keep_speed_{0.0};            ///< m/s to keep ahead of a car that will not brake.
  double merge_arc_{0.0};                   ///< m of arc where the merge's first join is.
  std::optional<ActorId> merge_gap_front_;  ///< Front car of the gap chosen last tick.
  std::vector<ActorId> merge_followers_;    ///< Flow cars following close on the last tick.
  expert::LaneChangeState lane_change_;     ///< Lane changes held for a gap (expert_merge.cc).
  Observation lane_change_observation_;     ///< The observation with lane_change_.planned.
};

}  // namespace loopbench::agents
