// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Scripted-actor controllers: the CARLA / scenario_runner behaviours Bench2Drive's scenarios use
// (reference/scenario-catalogue.md 1.3), over lane geometry given as polylines so that sim needs
// no route planner. Every speed here is in m/s; the catalogue's km/h values are converted by the
// caller (v_ms = v_kmh / 3.6). They are pure per-tick steppers over a ControllerContext: the
// World is one context, the scenario engine (scenarios/) another, so both move actors the same
// way.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "loopbench/common/ids.h"
#include "loopbench/common/pose2.h"
#include "loopbench/common/route.h"
#include "loopbench/common/time.h"
#include "loopbench/common/world_view.h"
#include "loopbench/sim/actors.h"

namespace loopbench::sim {

/// A polyline parametrised by arc length: the lane or plan an actor follows. Immutable.
class Path {
 public:
  Path() = default;
  /// Consecutive duplicate points are dropped.
  /// @throws std::invalid_argument when fewer than two distinct points remain.
  explicit Path(std::vector<Vec2> points);
  static Path FromPoses(const std::vector<Pose2>& poses);
  static Path FromRoute(const std::vector<RoutePoint>& points);

  /// m.
  double length() const { return arc_.empty() ? 0.0 : arc_.back(); }
  const std::vector<Vec2>& points() const { return points_; }
  /// The pose at arc length `s` (clamped to the path), `lateral` m to the left of it, heading
  /// along the segment.
  Pose2 PoseAt(double s, double lateral = 0.0) const;

  struct Projection {
    double s{0.0};        ///< m along the path.
    double lateral{0.0};  ///< m, positive to the left.
  };
  /// The closest point of the path to `point`, searched only between arc lengths `from` and
  /// `to` (the whole path by default).
  Projection Project(Vec2 point, double from = 0.0, double to = 1e300) const;

 private:
  std::size_t SegmentAt(double s) const;

  std::vector<Vec2> points_;
  std::vector<double> arc_;  // arc length at each point
};

/// A signalised stop line on a path: the actor stops before `s` while the link is red or
/// yellow.
struct PathStop {
  double s{0.0};  ///< m along the path.
  std::string signal_id;
  int link_index{0};
};

/// What a controller sees of the world and may change in it, once per tick. The World
/// implements it; the views are those of the end of the previous tick.
class ControllerContext {
 public:
  virtual ~ControllerContext() = default;
  virtual Tick tick() const = 0;
  virtual const EgoState& ego() const = 0;
  /// Every actor but the ego, sorted by id. Stays valid through TrySpawn and Remove.
  virtual const std::vector<ActorView>& actors() const = 0;
  virtual SignalState Signal(const std::string& signal_id, int link_index) const = 0;
  /// Contacts of the ego that began during the previous tick.
  virtual const std::vector<ContactEvent>& new_contacts() const = 0;
  /// Adds an actor, or returns the null id when it would be off the map or overlap the ego or
  /// another scripted actor (a flow then retries on a later tick).
  virtual ActorId TrySpawn(const ActorSpec& spec) = 0;
  virtual void Remove(ActorId id) = 0;
  /// Sets a scripted actor's pose and velocity (m/s) for this tick.
  virtual void SetPose(ActorId id, const Pose2& pose, Vec2 velocity) = 0;
};

/// A behaviour that moves one actor or a flow of them. The World steps every controller once per
/// tick, in the order they were added, before it mirrors the actors into SUMO.
class Controller {
 public:
  virtual ~Controller() = default;
  /// Called once by World::AddController; `seed` comes from the episode seed.
  virtual void Start(ControllerContext& context, std::uint64_t seed);
  /// Advances by `dt` seconds.
  virtual void Step(ControllerContext& context, double dt) = 0;
  /// Called by World::RemoveController: flows remove the actors they spawned.
  virtual void Stop(ControllerContext& context);
  /// True once the behaviour has ended (e.g. a walker crossed, a cut-in was completed).
  virtual bool finished() const { return false; }
};

/// Vehicle detection and car following shared by BasicAgent-like controllers.
struct Detection {
  bool ignore_vehicles{false};  ///< Pedestrians and props never count (as in CARLA's agents).
  bool ignore_lights{false};
  /// Brakes for an obstacle in its path within base_vehicle_threshold + ratio * v[m/s] metres
  /// (CARLA: base_vehicle_threshold 5 m, detection_speed_ratio 1).
  double base_vehicle_threshold{5.0};
  double detection_speed_ratio{1.0};
  /// m: an obstacle counts only with its centre this close to the path (the actor's lane, not
  /// its offset line), as CARLA's same-lane test (half a 3.5 m lane).
  double lane_half_width{1.75};
};

/// BasicAgent (carla PythonAPI/agents/navigation/basic_agent.py): follows `path` at
/// `target_speed`, emergency-brakes (brake 0.5) for an obstacle in its path and for red or yellow
/// lights at `stops`, ignores stop signs. Stops at the path's end (finished() from then on).
struct BasicAgentParams {
  ActorId actor;
  Path path;
  double target_speed{20.0 / 3.6};  ///< m/s (CARLA's default 20 km/h).
  /// AdaptiveConstantVelocityAgent (YieldToEmergencyVehicle): when set, the target speed is the
  /// ego's speed plus this many m/s, every tick (catalogue B5: +25 m/s).
  std::optional<double> speed_over_ego;
  Detection detection;
  double lateral_offset{0.0};  ///< m, positive to the left (CARLA's offset: positive right).
  /// When set, the offset blends smoothly from lateral_offset to this over the first
  /// lateral_change_length m from where the actor starts on the path.
  std::optional<double> lateral_offset_end;
  double lateral_change_length{8.0};  ///< m.
  std::vector<PathStop> stops;
  double acceleration{3.0};  ///< m/s^2 when speeding up.
  double deceleration{4.0};  ///< m/s^2 of its emergency brake (brake 0.5).
  bool force_speed{false};   ///< Infinite acceleration (ConstantVelocityAgent).
  /// ConstantVelocityAgent: match a detected leader's speed instead of braking to a stop.
  bool match_leader_speed{false};
  /// s after which it stops where it is and is finished (<= 0: no limit).
  double duration{0.0};
};
std::unique_ptr<Controller> MakeBasicAgent(BasicAgentParams params);

/// ConstantVelocityAgent: forced speed (infinite acceleration); within base_vehicle_threshold +
/// v of a vehicle it matches that vehicle's speed along its own heading; stops at red lights
/// unless ignore_lights; after a contact with the ego it drops the forced speed.
std::unique_ptr<Controller> MakeConstantVelocity(ActorId actor, Path path, double speed,
                                                 Detection detection = {},
                                                 std::vector<PathStop> stops = {});

/// WaypointFollower: follows `path` at `speed`, ignoring lights; brakes for obstacles only when
/// `avoid_collision`.
std::unique_ptr<Controller> MakeWaypointFollower(ActorId actor, Path path, double speed,
                                                 bool avoid_collision = false);

/// KeepVelocity: the actor moves straight along its heading at the time it starts, at `speed`,
/// reacting to nothing, until it has covered `distance` m or `duration` s (each ignored when
/// <= 0), then stands. Walkers and force_speed get the speed at once; other vehicles accelerate
/// at `acceleration` (CARLA's bang-bang throttle). `idle` s of waiting come first.
struct KeepVelocityParams {
  ActorId actor;
  double speed{0.0};     ///< m/s.
  double distance{0.0};  ///< m.
  double duration{0.0};  ///< s.
  bool force_speed{false};
  double acceleration{3.5};  ///< m/s^2.
  double idle{0.0};          ///< s before it sets off.
};
std::unique_ptr<Controller> MakeKeepVelocity(const KeepVelocityParams& params);

/// A walker crossing the road straight ahead of it: KeepVelocity forced, at walking speed
/// (Bench2Drive's crossings use 1.3 to 2.0 m/s), for `distance` m after `idle` s.
std::unique_ptr<Controller> MakeWalkerCross(ActorId walker, double distance, double speed = 2.0,
                                            double idle = 0.0);
/// A walker running across (DOS's occluded pedestrian runs at 3.0 m/s).
std::unique_ptr<Controller> MakeWalkerRun(ActorId walker, double distance, double speed = 3.0);

/// SyncArrivalWithAgent: each tick the actor's speed along `path` is
/// dist(actor, actor_target) / (dist(ego, ego_target) / v_ego), so both arrive together
/// (0 while the ego stands). Finished once the actor is within `end_distance` of its target;
/// from then on it coasts along the path at its last speed (CARLA leaves the car to its physics),
/// so that a behaviour that follows (a cut-in) starts from a moving car.
struct SyncArrivalParams {
  ActorId actor;
  Path path;
  Vec2 actor_target;
  Vec2 ego_target;
  double end_distance{1.0};  ///< m.
  double max_speed{30.0};    ///< m/s.
};
std::unique_ptr<Controller> MakeSyncArrival(SyncArrivalParams params);

/// CutIn: one lane change from `from_lane` to `to_lane` at `speed_percentage` % of the ego's
/// speed when it starts (or at `target_speed`). The manoeuvre covers same_lane_time, change_time
/// and other_lane_time seconds at the actor's own speed at the start (catalogue 1.3: path lengths
/// = time x its own current speed), so a car moving at the target speed changes lane in about
/// change_time s (HighwayCutIn: 2 s) and one from standstill in min_change_length m. Then, when
/// then_speed > 0, it goes on along to_lane at then_speed for then_distance m. Afterwards the
/// actor keeps to_lane at its speed (finished() is true) until to_lane ends.
struct CutInParams {
  ActorId actor;
  /// The lane it leaves; empty (default): to_lane shifted sideways to where the actor starts.
  Path from_lane;
  Path to_lane;
  double speed_percentage{100.0};
  std::optional<double> target_speed;  ///< m/s; replaces speed_percentage when set.
  double same_lane_time{0.0};          ///< s.
  double change_time{2.0};             ///< s.
  double other_lane_time{0.0};         ///< s.
  /// m/s^2 towards the new speed; <= 0: at once (ConstantVelocityAgent).
  double acceleration{3.0};
  /// m. CARLA's legs are at least 0.1 m, and its vehicle physics spread a change from
  /// standstill over about a car length; without physics the change takes at least this.
  double min_change_length{3.0};
  double then_speed{0.0};     ///< m/s; <= 0: no follow-up.
  double then_distance{0.0};  ///< m.
};
std::unique_ptr<Controller> MakeCutIn(CutInParams params);

/// ActorFlow and its variants: actors spawned at the start of `path` whenever the last one is
/// more than d ~ U[gap_min, gap_max] m from it (resampled after every spawn), driven along the
/// path and removed within sink_distance of its end.
struct FlowParams {
  std::string name;  ///< Prefix of the spawned actors' names.
  Path path;
  double gap_min{10.0};       ///< m.
  double gap_max{20.0};       ///< m.
  double sink_distance{2.0};  ///< m.
  double speed{10.0};         ///< m/s.
  ActorSubtype subtype{ActorSubtype::kCar};
  /// Pre-fills the whole path at the start, spaced U[gap_min, gap_max].
  bool initial_actors{false};
  /// Plain ActorFlow: constant velocity ignoring everything until any flow actor touches the
  /// ego, then all respect vehicles. Otherwise they are BasicAgents with `detection` from the
  /// start.
  bool constant_until_contact{true};
  Detection detection;
  double lateral_offset{0.0};  ///< m, positive to the left.
  int max_actors{0};           ///< Spawns at most this many in all (<= 0: no limit).
};
std::unique_ptr<Controller> MakeFlow(FlowParams params);

/// ActorFlow(source, sink, [dmin, dmax], sink_dist = 2, speed): cars at constant `speed`
/// ignoring vehicles, lights and signs until a contact.
std::unique_ptr<Controller> MakeActorFlow(std::string name, Path path, double gap_min,
                                          double gap_max, double speed,
                                          bool initial_actors = false);
/// OppositeActorFlow: cars as BasicAgents at `speed` (the ego's speed limit) with
/// base_vehicle_threshold 10 m and detection_speed_ratio 1.6. The path runs from the source L
/// m upstream to the sink L m downstream, L = 1.5 * v[km/h] + 30 m (OppositeFlowHalfLength).
std::unique_ptr<Controller> MakeOppositeActorFlow(std::string name, Path path, double gap_min,
                                                  double gap_max, double speed);
/// The catalogue's L = 1.5 * v[km/h] + 30 m for a speed in m/s.
double OppositeFlowHalfLength(double speed);
/// InvadingActorFlow: opposite-lane BasicAgents every `spawn_distance` m at `speed`, shifted
/// `lateral_offset` m (positive to their left, i.e. over the centre line), detecting obstacles
/// within 10 m + 2 v.
std::unique_ptr<Controller> MakeInvadingActorFlow(std::string name, Path path,
                                                  double spawn_distance, double speed,
                                                  double lateral_offset);
/// BicycleFlow: bicycles along a bike lane at `speed`, ignoring lights and vehicles.
std::unique_ptr<Controller> MakeBicycleFlow(std::string name, Path path, double gap_min,
                                            double gap_max, double speed,
                                            bool initial_actors = false);

}  // namespace loopbench::sim
