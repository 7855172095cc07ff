// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The scenario engine: resolves placements on the map, fires triggers, runs behaviour trees
// and moves scripted actors. Every motion is one of sim's controllers (loopbench/sim/
// controllers.h: KeepVelocity, BasicAgent, CutIn, SyncArrivalWithAgent, the flows), stepped here
// once per tick over the paths the engine plans on the map; the engine is their
// ControllerContext, so any ScenarioWorld (sim's, or a test's recording one) sees the same motion.
#include "loopbench/scenarios/scenario_episode.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <set>

#include "loopbench/common/error.h"
#include "loopbench/common/random.h"
#include "loopbench/routes/route_planner.h"
#include "loopbench/sim/actors.h"
#include "loopbench/sim/controllers.h"

#include "geometry.h"
#include "scenario_schema.h"
#include "value.h"

namespace loopbench::scenarios {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDegrees = std::numbers::pi / 180.0;
/// Bench2Drive's ScenarioTriggerer fires when the ego's route point is within 2 m of T.
constexpr double kTriggerDistance = 2.0;
/// Flow cars are deleted this close to their sink (ActorFlow sink_dist).
constexpr double kSinkDistance = 2.0;
/// m kept free around a flow's source before its next car appears.
constexpr double kFlowSpawnClearance = 0.5;
/// m from a BicycleFlow's source to the bike lane it rides (Bench2Drive: 10 m).
constexpr double kBikeLaneReach = 10.0;
/// m a BicycleFlow rides past its junction's exit (Bench2Drive: 40 m).
constexpr double kBikeFlowPastExit = 40.0;
/// m off every lane at which the world refuses a spawn (sim::ActorSpec::max_distance_off_lane).
constexpr double kMaxSpawnOffLane = 5.0;
/// A yield failure and a scenario timeout each multiply the score by this (Bench2Drive 2.0).
constexpr double kScenarioPenalty = 0.7;

/// A placement or value that cannot be resolved on this map.
class ResolveError : public std::runtime_error {
 public:
  ResolveError(SourceMark mark, const std::string& reason)
      : std::runtime_error(reason), mark_(std::move(mark)) {}
  const SourceMark& mark() const { return mark_; }

 private:
  SourceMark mark_;
};

ActorKind WorldKind(const std::string& kind) {
  if (kind == "pedestrian") return ActorKind::kPedestrian;
  if (kind == "static") return ActorKind::kStatic;
  return ActorKind::kVehicle;
}

SignalState ParseState(const std::string& word) {
  if (word == "red") return SignalState::kRed;
  if (word == "yellow") return SignalState::kYellow;
  if (word == "green") return SignalState::kGreen;
  return SignalState::kOff;
}

struct ActorRuntime {
  const ActorDecl* decl{nullptr};  ///< Null for flow actors.
  ActorSpawn spawn;
  ScenarioActorState state;
  /// The controller of its own motion (null while none, and for flow actors: their flow's
  /// controller moves them). Owned by Impl::drivers.
  sim::Controller* controller{nullptr};
  bool done{false};  ///< Its last motion finished (or was stopped).
  int flow{-1};
  bool marker{false};  ///< Never sent to the world.
  bool resolved{false};
};

/// A controller the engine steps every tick: one actor's motion, or a flow (flow >= 0).
struct Driver {
  std::unique_ptr<sim::Controller> controller;
  int flow{-1};
};

struct FlowRuntime {
  std::string name;  ///< "flow<n>": its actors are "flow<n>#<k>".
  int spawned{0};
};

struct ConditionRuntime {
  const Condition* spec{nullptr};
  double start_time{0.0};
  double start_odometer{0.0};
  double held_since{-1.0};
  bool entered{false};
  Pose2 point;
  double amount{0.0};
  double delay{0.0};
  int actor{-1};
  std::optional<std::pair<double, double>> junction;
  std::vector<ConditionRuntime> children;
};

struct NodeRuntime {
  const Behaviour* spec{nullptr};
  bool started{false};
  bool done{false};
  std::vector<NodeRuntime> children;
  size_t current{0};
  ConditionRuntime condition;
  std::vector<int> actors;
  double end_time{kInf};
};

struct NoiseSource {
  std::vector<Vec2> points;
  std::vector<double> signs;  ///< Per point, the sign of the mean (drawn once).
  double radius{2.0};
  double throttle_mean{0.03}, throttle_std{0.01}, steer_mean{0.055}, steer_std{0.015};
};

}  // namespace

struct ScenarioEpisode::Impl {
  std::shared_ptr<const Scenario> scenario;
  const routes::RoadNetwork& network;
  RouteGeometry route;
  std::uint64_t seed;
  Evaluator evaluator;
  std::vector<Diagnostic>* diagnostics{nullptr};  ///< Check mode: collect instead of throw.

  double trigger_s{0.0};
  Pose2 trigger_pose;
  std::optional<Pose2> ego_start;
  std::map<std::string, Pose2> point_poses;
  std::set<std::string> resolving;
  std::vector<ActorRuntime> actors;
  std::vector<Driver> drivers;  ///< In the order they started.
  std::vector<FlowRuntime> flows;
  std::vector<NoiseSource> noise;
  std::vector<ScenarioActorState> states;  ///< Mirror of actors' states for the public view.
  RandomStream noise_random{0};

  ScenarioWorld* world{nullptr};
  NodeRuntime root;
  std::optional<ConditionRuntime> end;
  double timeout{kInf};
  bool triggered{false};
  bool ended{false};
  bool timed_out{false};
  double trigger_time{0.0};
  double now{0.0};
  size_t ego_index{0};
  double ego_s{0.0};
  double odometer{0.0};
  std::optional<Vec2> last_ego_position;
  EgoState ego;
  loopbench::Tick tick_now{0};
  std::vector<ActorView> world_views;  ///< The world's actors at the end of its last step.
  std::vector<ActorView> snapshot;     ///< What the controllers see this tick, by id.
  std::set<std::uint32_t> own_ids;     ///< Every world id the engine's actors ever had.
  std::map<std::uint32_t, int> by_id;  ///< Live world id -> actor index.
  int stepping_flow{-1};               ///< The flow whose controller runs now, or -1.
  std::uint64_t controllers_started{0};

  /// The engine as the controllers' ControllerContext.
  class Host final : public sim::ControllerContext {
   public:
    explicit Host(Impl& impl) : impl_(impl) {}
    loopbench::Tick tick() const override { return impl_.tick_now; }
    const EgoState& ego() const override { return impl_.ego; }
    const std::vector<ActorView>& actors() const override { return impl_.snapshot; }
    SignalState Signal(const std::string& /*signal_id*/, int /*link_index*/) const override {
      return SignalState::kOff;  // scripted actors get no stop lines: they ignore lights
    }
    const std::vector<ContactEvent>& new_contacts() const override {
      static const std::vector<ContactEvent> kNone;
      return impl_.world ? impl_.world->NewContacts() : kNone;
    }
    ActorId TrySpawn(const sim::ActorSpec& spec) override { return impl_.SpawnFlowActor(spec); }
    void Remove(ActorId id) override {
      if (const auto it = impl_.by_id.find(id.value); it != impl_.by_id.end()) {
        impl_.RemoveActor(it->second);
      }
    }
    void SetPose(ActorId id, const Pose2& pose, Vec2 velocity) override {
      impl_.SetPose(id, pose, velocity);
    }

   private:
    Impl& impl_;
  };
  Host host{*this};
  bool wrong_direction_test{true};
  std::vector<CriterionEvent> events;

  Impl(std::shared_ptr<const Scenario> s, const routes::RoadNetwork& n, const DenseRoute& r,
       std::uint64_t episode_seed, std::vector<Diagnostic>* diags)
      : scenario(std::move(s)),
        network(n),
        route(r),
        seed(episode_seed),
        evaluator(MixSeed(episode_seed, "scenario")),
        diagnostics(diags),
        noise_random(MixSeed(episode_seed, "control_noise")) {
    SampleParameters();
    Guard([&] {
      trigger_pose = Resolve(scenario->trigger, nullptr);
      size_t index = 0;
      trigger_s = route.Project(trigger_pose.position, &index, 0);
      const double off = Distance(route.At(trigger_s).position, trigger_pose.position);
      if (off > kTriggerDistance) {
        throw ResolveError(scenario->trigger.mark,
                           "the trigger point is " + Format(off) +
                               " m from the route; it fires only within 2 m, so never");
      }
    });
    for (const auto& [name, placement] : scenario->points) {
      Guard([&] { ResolvePoint(name); });
    }
    for (const ActorDecl& decl : scenario->actors) {
      ActorRuntime actor;
      actor.decl = &decl;
      actor.marker = decl.kind == "marker";
      actor.spawn.name = scenario->name + "/" + decl.name;
      actor.spawn.kind = WorldKind(decl.kind);
      actor.spawn.model = decl.model;
      actor.spawn.colour = decl.colour;
      actor.spawn.emergency = decl.kind == "emergency";
      actor.spawn.lights_on = decl.lights_on || decl.kind == "emergency";
      const Footprint footprint = DefaultFootprint(decl.model);
      Guard([&] {
        actor.spawn.length = evaluator.Number(decl.length, footprint.length);
        actor.spawn.width = evaluator.Number(decl.width, footprint.width);
      });
      actor.state.name = decl.name;
      actor.state.length = actor.spawn.length;
      actor.state.width = actor.spawn.width;
      actors.push_back(std::move(actor));
    }
    for (size_t i = 0; i < actors.size(); ++i) {
      Guard([&] { ResolveActor(static_cast<int>(i)); });
    }
    if (scenario->ego_start) {
      Guard([&] { ego_start = Resolve(*scenario->ego_start, nullptr); });
    }
    Guard([&] { timeout = evaluator.Number(scenario->timeout, kInf); });
    CheckOverlaps();
    SyncStates();
  }

  static std::string Format(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.1f", value);
    return buffer;
  }

  /// Runs `f`; a resolution problem is collected (check mode) or thrown as InputError.
  template <typename F>
  bool Guard(F&& f) {
    try {
      f();
      return true;
    } catch (const ResolveError& error) {
      Report(error.mark(), error.what());
    } catch (const ValueError& error) {
      Report(error.mark(), error.what());
    }
    return false;
  }

  void Report(const SourceMark& mark, const std::string& message) {
    if (diagnostics) {
      diagnostics->push_back({mark, message});
      return;
    }
    throw InputError(mark.file,
                     mark.line > 0
                         ? "line " + std::to_string(mark.line) + ":" + std::to_string(mark.column)
                         : "",
                     message);
  }

  void SampleParameters() {
    for (const ParameterDecl& parameter : scenario->parameters) {
      Guard([&] { evaluator.SetParameter(parameter.name, evaluator.Evaluate(parameter.value)); });
    }
  }

  int ActorIndex(const std::string& name) const {
    for (size_t i = 0; i < actors.size(); ++i) {
      if (actors[i].decl && actors[i].decl->name == name) return static_cast<int>(i);
    }
    return -1;
  }

  Pose2 ResolvePoint(const std::string& name) {
    if (const auto it = point_poses.find(name); it != point_poses.end()) return it->second;
    const auto spec = scenario->points.find(name);
    if (spec == scenario->points.end()) {
      const int actor = ActorIndex(name);
      if (actor >= 0) return ResolveActor(actor);
      throw ResolveError({scenario->file, 0, 0}, "unknown point '" + name + "'");
    }
    if (!resolving.insert("point:" + name).second) {
      throw ResolveError(spec->second.mark, "point '" + name + "' is defined through itself");
    }
    const Pose2 pose = ResolveGuarded("point:" + name, spec->second);
    point_poses[name] = pose;
    return pose;
  }

  /// Resolve with `key` marked as in progress (cycle detection), unmarked even on errors.
  Pose2 ResolveGuarded(const std::string& key, const Placement& placement) {
    resolving.insert(key);
    try {
      const Pose2 pose = Resolve(placement, nullptr);
      resolving.erase(key);
      return pose;
    } catch (...) {
      resolving.erase(key);
      throw;
    }
  }

  Pose2 ResolveActor(int index) {
    ActorRuntime& actor = actors[static_cast<size_t>(index)];
    if (actor.resolved || !actor.decl) return actor.spawn.pose;
    const std::string key = "actor:" + actor.decl->name;
    if (!resolving.insert(key).second) {
      throw ResolveError(actor.decl->spawn.mark,
                         "actor '" + actor.decl->name + "' is placed relative to itself");
    }
    resolving.erase(key);
    actor.spawn.pose = ResolveGuarded(key, actor.decl->spawn);
    SnapOffRoadSpawn(actor.decl->spawn, &actor.spawn.pose);
    actor.state.pose = actor.spawn.pose;
    actor.resolved = true;
    return actor.spawn.pose;
  }

  /// m from `p` to the edge of the nearest lane of any type (as the world's spawn check).
  double DistanceOffLanes(Vec2 p) const {
    double best = kInf;
    for (const routes::LaneType type :
         {routes::LaneType::kDriving, routes::LaneType::kSidewalk, routes::LaneType::kBike,
          routes::LaneType::kParking, routes::LaneType::kShoulder, routes::LaneType::kOther}) {
      if (const auto nearest = network.NearestLane({p, 0.0}, type)) {
        const double half = network.lanes()[static_cast<size_t>(nearest->lane)].width / 2.0;
        best = std::min(best, std::max(0.0, nearest->distance - half));
      }
    }
    return best;
  }

  /// A spawn measured sideways from a point (a crossing road's approach, as square to the
  /// route) that lands off every lane, because the crossing road meets the junction at an
  /// angle, moves onto the nearest driving lane leading towards that point, aimed at it.
  void SnapOffRoadSpawn(const Placement& placement, Pose2* pose) {
    if (placement.anchor != Anchor::kPoint && placement.anchor != Anchor::kActor) return;
    if (!placement.lane.empty() || placement.lateral.empty()) return;
    if (DistanceOffLanes(pose->position) <= kMaxSpawnOffLane) return;
    const int actor = placement.anchor == Anchor::kActor ? ActorIndex(placement.ref) : -1;
    const Vec2 target = (actor >= 0 ? ResolveActor(actor) : ResolvePoint(placement.ref)).position;
    const double reach = Distance(target, pose->position);
    for (const auto& candidate : network.LanesWithin(*pose, 0.5 * reach)) {
      if (network.lanes()[static_cast<size_t>(candidate.lane)].internal) continue;
      const Vec2 to_target = target - candidate.projection.position;
      if (Dot(candidate.projection.Forward(), to_target) < 0.5 * Norm(to_target)) continue;
      *pose = {candidate.projection.position, std::atan2(to_target.y, to_target.x)};
      return;
    }
  }

  /// The lane a placement names, seen from `base` (a centre-line pose of a driving lane).
  LanePoint ChooseLane(const Pose2& base, const std::string& lane, bool left,
                       const SourceMark& mark, const std::string& where) {
    const auto nearest = network.NearestLane(base, routes::LaneType::kDriving);
    if (!nearest || nearest->distance > 4.0) {
      throw ResolveError(mark, "no driving lane at " + where);
    }
    const int own = nearest->lane;
    const auto at = [&](int index) { return ProjectOnLane(network, index, base.position); };
    if (lane.empty() || lane == "route") return at(own);
    const int step = left ? 1 : -1;
    const std::string side = left ? "left" : "right";
    if (lane == "right" || lane == "left") {
      const int adjacent = AdjacentLane(network, own, lane == "left" ? 1 : -1);
      if (adjacent >= 0) {
        const auto type = network.lanes()[static_cast<size_t>(adjacent)].type;
        if (type != routes::LaneType::kSidewalk && type != routes::LaneType::kOther) {
          return at(adjacent);
        }
      }
      throw ResolveError(mark, "no lane to the " + lane + " of the route lane '" +
                                   network.lanes()[static_cast<size_t>(own)].id + "' at " + where);
    }
    if (lane == "rightmost") {
      int index = own;
      for (int next = AdjacentLane(network, index, step); next >= 0;
           next = AdjacentLane(network, index, step)) {
        if (network.lanes()[static_cast<size_t>(next)].type != routes::LaneType::kDriving) break;
        index = next;
      }
      return at(index);
    }
    if (lane == "opposite" || lane == "opposite_rightmost" || lane == "opposite_any") {
      int best = -1;
      double best_offset = kInf;
      for (const auto& candidate : network.LanesWithin(base, 12.0, routes::LaneType::kDriving)) {
        if (std::fabs(candidate.heading_difference) < 2.0) continue;
        const double offset = base.ToLocal(candidate.projection.position).y;
        if (offset > 0.5 && offset < best_offset) {
          best_offset = offset;
          best = candidate.lane;
        }
      }
      if (best < 0) throw ResolveError(mark, "no opposite-direction lane at " + where);
      if (lane == "opposite_any") {
        // Bench2Drive draws a flow's source among the opposite entry lanes (catalogue E1). One
        // draw an episode, counted from the centre line, so that a flow's source and its sink
        // across the junction name the same lane.
        std::vector<int> lanes{best};
        for (int next = AdjacentLane(network, lanes.back(), -1);
             next >= 0 &&
             network.lanes()[static_cast<size_t>(next)].type == routes::LaneType::kDriving;
             next = AdjacentLane(network, lanes.back(), -1)) {
          lanes.push_back(next);
        }
        return at(lanes[MixSeed(seed, std::string_view("opposite_any")) % lanes.size()]);
      }
      if (lane == "opposite_rightmost") {
        // The opposite lanes' own rightmost driving lane (the one that turns right).
        for (int next = AdjacentLane(network, best, -1);
             next >= 0 &&
             network.lanes()[static_cast<size_t>(next)].type == routes::LaneType::kDriving;
             next = AdjacentLane(network, best, -1)) {
          best = next;
        }
      }
      return at(best);
    }
    const routes::LaneType type = lane == "sidewalk"  ? routes::LaneType::kSidewalk
                                  : lane == "parking" ? routes::LaneType::kParking
                                                      : routes::LaneType::kBike;
    // Walk the edge's lanes towards the side first, then any lane of that type on the side.
    for (int next = AdjacentLane(network, own, step); next >= 0;
         next = AdjacentLane(network, next, step)) {
      if (network.lanes()[static_cast<size_t>(next)].type == type) return at(next);
    }
    int best = -1;
    double best_offset = kInf;
    for (const auto& candidate : network.LanesWithin(base, 25.0, type)) {
      const double offset = base.ToLocal(candidate.projection.position).y * (left ? 1.0 : -1.0);
      if (offset > 0.5 && offset < best_offset) {
        best_offset = offset;
        best = candidate.lane;
      }
    }
    if (best < 0 && type == routes::LaneType::kSidewalk) {
      // Highways (CARLA Town04/06) have shoulders instead; Bench2Drive places its props from
      // the road's outer lane, so take the first shoulder outwards, else that lane's outer edge.
      int outer = own;
      for (int next = AdjacentLane(network, own, step); next >= 0;
           next = AdjacentLane(network, next, step)) {
        const routes::LaneType next_type = network.lanes()[static_cast<size_t>(next)].type;
        if (next_type == routes::LaneType::kShoulder) return at(next);
        if (next_type == routes::LaneType::kDriving || next_type == routes::LaneType::kParking) {
          outer = next;
        }
      }
      LanePoint edge = at(outer);
      const double half_width = network.lanes()[static_cast<size_t>(outer)].width / 2.0;
      edge.pose.position = edge.pose.ToWorld({0.0, left ? half_width : -half_width});
      return edge;
    }
    if (best < 0) throw ResolveError(mark, "no " + lane + " lane on the " + side + " at " + where);
    return at(best);
  }

  bool LaneResolves(const Pose2& base, const std::string& lane, bool left, const SourceMark& mark,
                    const std::string& where) {
    try {
      ChooseLane(base, lane, left, mark, where);
      return true;
    } catch (const ResolveError&) {
      return false;
    }
  }

  /// `origin` moved s m along its driving lane (straight when it is on none).
  Pose2 AlongRoad(const Pose2& origin, double s) const {
    const auto nearest = network.NearestLane(origin, routes::LaneType::kDriving);
    if (!nearest || nearest->distance > 4.0 || std::fabs(nearest->heading_difference) > 1.0) {
      return {origin.position + origin.Forward() * s, origin.heading};
    }
    return AlongLane(network, nearest->lane, nearest->s, s);
  }

  /// Resolves a placement to a pose; `ego_pose` stands for the ego when anchored to it.
  Pose2 Resolve(const Placement& placement, const Pose2* ego_pose) {
    const double s = evaluator.Number(placement.s, 0.0);
    const std::string side = evaluator.Word(placement.side, "right");
    const bool left = side == "left";
    if (side != "left" && side != "right") {
      throw ResolveError(placement.mark, "side must be left or right, not '" + side + "'");
    }
    const std::string lane = evaluator.Word(placement.lane, "route");
    if (!kLaneWords.contains(lane)) {
      throw ResolveError(placement.mark, "unknown lane '" + lane + "'");
    }
    Pose2 base;
    std::string where;
    bool on_route = false;
    switch (placement.anchor) {
      case Anchor::kAbsolute: {
        base.position = {evaluator.Number(placement.x, 0.0), evaluator.Number(placement.y, 0.0)};
        const auto nearest = network.NearestLane({base.position, 0.0}, routes::LaneType::kDriving);
        if (nearest) base.heading = nearest->projection.heading;
        where = "(" + Format(base.position.x) + ", " + Format(base.position.y) + ")";
        if (!placement.lane.empty() && nearest) base = nearest->projection;
        break;
      }
      case Anchor::kRoute:
      case Anchor::kTrigger:
      case Anchor::kJunctionEntry:
      case Anchor::kJunctionExit: {
        double from = placement.anchor == Anchor::kRoute ? 0.0 : trigger_s;
        if (placement.anchor == Anchor::kJunctionEntry ||
            placement.anchor == Anchor::kJunctionExit) {
          const int n = static_cast<int>(evaluator.Number(placement.junction, 1.0));
          const auto junction = route.JunctionAfter(trigger_s, n);
          if (!junction) {
            throw ResolveError(placement.mark, "the route has no junction " + std::to_string(n) +
                                                   " after the trigger point");
          }
          from = placement.anchor == Anchor::kJunctionEntry ? std::max(0.0, junction->first - 1.0)
                                                            : junction->second + 1.0;
        }
        double at = from + s;
        if (placement.stop_at_junction) {
          // CARLA's walk stops at a junction; beyond the route we cannot see one, so stop at
          // the route's ends too.
          if (s > 0.0) at = route.StopBeforeJunction(from, at);
          at = std::clamp(at, 0.0, route.length());
        }
        base = route.At(at);
        on_route = true;
        where = "s = " + Format(at) + " m along the route";
        if (at < 0.0 || at > route.length()) {
          // Beyond the route: snap the straight extrapolation to a lane going the same way.
          const auto nearest = network.NearestLane(base, routes::LaneType::kDriving);
          if (!nearest || nearest->distance > 3.0 || std::fabs(nearest->heading_difference) > 0.5) {
            throw ResolveError(placement.mark, where + " is off the route (length " +
                                                   Format(route.length()) +
                                                   " m) and no lane continues it there");
          }
          base = nearest->projection;
        }
        break;
      }
      case Anchor::kActor:
      case Anchor::kPoint: {
        const int actor = placement.anchor == Anchor::kActor ? ActorIndex(placement.ref) : -1;
        const Pose2 origin = actor >= 0 ? ResolveActor(actor) : ResolvePoint(placement.ref);
        base = {origin.position + origin.Forward() * s, origin.heading};
        where = "'" + placement.ref + "'";
        if (s != 0.0 && !placement.lane.empty() &&
            !LaneResolves(base, lane, left, placement.mark, where)) {
          // Straight ahead left the road (a bend): follow the lanes, as CARLA's waypoint.next.
          base = AlongRoad(origin, s);
        }
        break;
      }
      case Anchor::kEgo: {
        const Pose2 origin = ego_pose ? *ego_pose : trigger_pose;
        base = {origin.position + origin.Forward() * s, origin.heading};
        where = "the ego";
        break;
      }
    }
    double lane_width = 3.5;
    if (on_route || !placement.lane.empty()) {
      const LanePoint chosen = ChooseLane(base, lane, left, placement.mark, where);
      const routes::Lane& l = network.lanes()[static_cast<size_t>(chosen.lane)];
      lane_width = l.width;
      base.position = chosen.pose.position;
      if (lane != "route" || placement.anchor != Anchor::kAbsolute) {
        base.heading = chosen.pose.heading;
      }
    }
    evaluator.SetParameter("lane_width", {lane_width, ""});
    const double lateral = evaluator.Number(placement.lateral, 0.0) * (left ? -1.0 : 1.0);
    const double heading = evaluator.Number(placement.heading, 0.0) * (left ? -1.0 : 1.0);
    return {base.ToWorld({0.0, -lateral}), WrapAngle(base.heading + heading * kDegrees)};
  }

  void CheckOverlaps() {
    struct Box {
      std::string name;
      Pose2 pose;
      double length, width;
      SourceMark mark;
    };
    std::vector<Box> boxes;
    const Pose2 ego_pose =
        ego_start ? *ego_start
                  : (route.route().points.empty() ? Pose2{} : route.route().points[0].pose);
    boxes.push_back({"the ego at its start", ego_pose, 4.89, 2.12, scenario->trigger.mark});
    for (const ActorRuntime& actor : actors) {
      if (actor.marker || !actor.decl) continue;
      const bool at_start = actor.decl->appear == "start";
      for (const Box& other : boxes) {
        if (other.name.starts_with("the ego") && !at_start) continue;
        if (BoxesOverlap(actor.spawn.pose, actor.spawn.length, actor.spawn.width, other.pose,
                         other.length, other.width)) {
          Report(
              actor.decl->spawn.mark,
              "actor '" + actor.decl->name + "' overlaps " +
                  (other.name.starts_with("the ego") ? other.name : "actor '" + other.name + "'") +
                  " at its spawn point");
        }
      }
      boxes.push_back({actor.decl->name, actor.spawn.pose, actor.spawn.length, actor.spawn.width,
                       actor.decl->spawn.mark});
    }
  }

  // ---- checks of what can happen on this route (validate) ----

  /// Whether a condition can ever hold on this route; reports when it cannot.
  bool Feasible(const Condition& condition) {
    using Kind = Condition::Kind;
    switch (condition.kind) {
      case Kind::kAll: {
        bool all = true;
        for (const auto& child : condition.children) all = Feasible(child) && all;
        return all;
      }
      case Kind::kAny: {
        std::vector<Diagnostic> inner;
        std::vector<Diagnostic>* outer = diagnostics;
        diagnostics = &inner;
        bool any = false;
        for (const auto& child : condition.children) any = Feasible(child) || any;
        diagnostics = outer;
        if (!any) {
          Report(condition.mark, "no branch of this 'any' can ever fire on the route" +
                                     (inner.empty() ? "" : ": " + inner.front().message));
        }
        return any;
      }
      case Kind::kEgoNear:
      case Kind::kEgoTimeToArrival: {
        bool ok = true;
        Guard([&] {
          const Pose2 point = Resolve(condition.point, &trigger_pose);
          const double amount = evaluator.Number(condition.amount, 0.0);
          const double closest = route.DistanceAfter(point.position, trigger_s);
          const double reach =
              condition.kind == Kind::kEgoNear ? amount : amount * route.MaxSpeedLimit();
          if (closest >= reach) {
            ok = false;
            Report(condition.mark, "trigger can never fire: the route passes no closer than " +
                                       Format(closest) + " m to its point (needs < " +
                                       Format(reach) + " m)");
          }
        });
        return ok;
      }
      case Kind::kEgoLeftJunction: {
        bool ok = true;
        Guard([&] {
          const int n = static_cast<int>(evaluator.Number(condition.amount, 1.0));
          if (!route.JunctionAfter(trigger_s, n)) {
            ok = false;
            Report(condition.mark, "trigger can never fire: the route has no junction " +
                                       std::to_string(n) + " after the trigger point");
          }
        });
        return ok;
      }
      default:
        Guard([&] {
          evaluator.Number(condition.amount, 0.0);
          evaluator.Number(condition.delay, 0.0);
        });
        return true;
    }
  }

  /// Resolves every point and value of a behaviour tree once, reporting what fails.
  void DryRun(const Behaviour& behaviour) {
    for (const auto& child : behaviour.children) DryRun(child);
    if (behaviour.kind == Behaviour::Kind::kWait) Feasible(behaviour.condition);
    for (const auto& [key, value] : behaviour.args.values) {
      Guard([&] { evaluator.Evaluate(value); });
    }
    for (const auto& [key, placement] : behaviour.args.points) {
      Guard([&] { Resolve(placement, &trigger_pose); });
    }
    for (const auto& [key, list] : behaviour.args.point_lists) {
      for (const auto& placement : list) Guard([&] { Resolve(placement, &trigger_pose); });
    }
    if (behaviour.kind == Behaviour::Kind::kActorFlow) {
      Guard([&] { FlowPath(behaviour, &trigger_pose); });
    }
    if (behaviour.kind == Behaviour::Kind::kCutIn) {
      for (const auto& name : behaviour.actors) {
        const int index = ActorIndex(name);
        // Only an actor that cuts in from its spawn can be checked before the run.
        if (index < 0 || moved_before_cut_in.contains(name)) continue;
        Guard([&] {
          const std::string direction = evaluator.Word(behaviour.args.values.at("direction"), "");
          TargetLane(actors[static_cast<size_t>(index)].spawn.pose, direction, behaviour.mark);
        });
      }
    }
  }

  std::set<std::string> moved_before_cut_in;

  void CollectMoved(const Behaviour& behaviour) {
    using Kind = Behaviour::Kind;
    if (behaviour.kind == Kind::kDrive || behaviour.kind == Kind::kSyncArrival ||
        behaviour.kind == Kind::kKeepVelocity || behaviour.kind == Kind::kChaseEgo) {
      moved_before_cut_in.insert(behaviour.actors.begin(), behaviour.actors.end());
    }
    for (const auto& child : behaviour.children) CollectMoved(child);
  }

  void CheckAll() {
    CollectMoved(scenario->behaviour);
    DryRun(scenario->behaviour);
    for (const auto& hook : scenario->background) DryRun(hook);
    if (scenario->end) Feasible(*scenario->end);
  }

  // ---- runtime ----

  void SyncStates() {
    states.clear();
    for (const ActorRuntime& actor : actors) states.push_back(actor.state);
  }

  void Appear(int index) {
    ActorRuntime& actor = actors[static_cast<size_t>(index)];
    if (actor.state.visible || actor.state.removed) return;
    actor.state.visible = true;
    actor.state.pose = actor.spawn.pose;
    if (!actor.marker && world) actor.state.id = world->Spawn(actor.spawn);
    if (!actor.state.id.is_null()) {
      own_ids.insert(actor.state.id.value);
      by_id[actor.state.id.value] = index;
    }
  }

  void RemoveActor(int index) {
    ActorRuntime& actor = actors[static_cast<size_t>(index)];
    if (actor.state.removed) return;
    if (actor.state.visible && !actor.state.id.is_null() && world) world->Remove(actor.state.id);
    by_id.erase(actor.state.id.value);
    DropController(index);
    actor.state.visible = false;
    actor.state.removed = true;
    actor.state.moving = false;
    actor.state.id = {};
    actor.state.velocity = {};
    actor.done = true;
  }

  // ---- controllers ----

  /// A scenario actor as the controllers see it.
  static ActorView ViewOf(const ActorRuntime& actor) {
    ActorView view;
    view.id = actor.state.id;
    view.kind = actor.spawn.kind;
    view.pose = actor.state.pose;
    view.velocity = actor.state.velocity;
    view.length = actor.state.length;
    view.width = actor.state.width;
    return view;
  }

  /// The scenario's live actors as they are now and the world's others (background traffic) as
  /// its last step left them, sorted by id.
  void BuildSnapshot() {
    snapshot.clear();
    for (const ActorRuntime& actor : actors) {
      if (actor.state.visible && !actor.state.removed && !actor.state.id.is_null()) {
        snapshot.push_back(ViewOf(actor));
      }
    }
    for (const ActorView& view : world_views) {
      if (!own_ids.contains(view.id.value)) snapshot.push_back(view);
    }
    std::sort(snapshot.begin(), snapshot.end(),
              [](const ActorView& a, const ActorView& b) { return a.id < b.id; });
  }

  void SetPose(ActorId id, const Pose2& pose, Vec2 velocity) {
    const auto it = by_id.find(id.value);
    if (it == by_id.end()) return;
    ActorRuntime& actor = actors[static_cast<size_t>(it->second)];
    actor.state.pose = pose;
    actor.state.velocity = velocity;
    if (world) world->Move(id, pose, velocity);
  }

  /// Ends the actor's own motion, if it has one.
  void DropController(int index) {
    ActorRuntime& actor = actors[static_cast<size_t>(index)];
    if (actor.controller == nullptr) return;
    std::erase_if(
        drivers, [&](const Driver& driver) { return driver.controller.get() == actor.controller; });
    actor.controller = nullptr;
  }

  std::uint64_t NextControllerSeed() {
    return MixSeed(MixSeed(seed, std::string_view("controller")), controllers_started++);
  }

  /// Hands actor `index` to `controller` from this tick on (replacing its last motion).
  void StartController(int index, std::unique_ptr<sim::Controller> controller) {
    DropController(index);
    ActorRuntime& actor = actors[static_cast<size_t>(index)];
    actor.controller = controller.get();
    actor.done = false;
    actor.state.moving = true;
    drivers.push_back({std::move(controller), -1});
    BuildSnapshot();
    actor.controller->Start(host, NextControllerSeed());
  }

  /// Steps every controller once, in the order they started.
  void StepControllers() {
    BuildSnapshot();
    for (Driver& driver : drivers) {
      stepping_flow = driver.flow;
      driver.controller->Step(host, kTickSeconds);
    }
    stepping_flow = -1;
    for (ActorRuntime& actor : actors) {
      if (actor.controller == nullptr) continue;
      actor.done = actor.controller->finished();
      actor.state.moving = !actor.done;
    }
  }

  /// ControllerContext::TrySpawn for the flow being stepped: a new flow actor, or the null id
  /// while its source is not clear.
  ActorId SpawnFlowActor(const sim::ActorSpec& spec) {
    if (stepping_flow < 0 || !world) return {};
    FlowRuntime& flow = flows[static_cast<size_t>(stepping_flow)];
    ActorRuntime actor;
    actor.flow = stepping_flow;
    const bool bicycle = spec.subtype == ActorSubtype::kBicycle;
    const std::string tag = flow.name + "#" + std::to_string(flow.spawned + 1);
    actor.spawn.name = scenario->name + "/" + tag;
    actor.spawn.kind = ActorKind::kVehicle;
    actor.spawn.model = bicycle ? "bicycle" : "car";
    const Footprint footprint = DefaultFootprint(actor.spawn.model);
    actor.spawn.length = footprint.length;
    actor.spawn.width = footprint.width;
    actor.spawn.pose = spec.pose;
    if (!SpawnFree(actor.spawn)) return {};
    actor.state.name = tag;
    actor.state.length = actor.spawn.length;
    actor.state.width = actor.spawn.width;
    ++flow.spawned;
    actors.push_back(std::move(actor));
    const int index = static_cast<int>(actors.size()) - 1;
    Appear(index);
    actors.back().state.moving = true;
    return actors.back().state.id;
  }

  /// Whether a flow actor fits at its spawn pose now. A car stopped there (queued behind the ego
  /// or another car) holds the next one back, as Bench2Drive's ActorFlow spawns only when its
  /// source is clear, instead of the spawn being refused mid-run.
  bool SpawnFree(const ActorSpawn& spawn) const {
    const double length = spawn.length + 2.0 * kFlowSpawnClearance;
    const double width = spawn.width + 2.0 * kFlowSpawnClearance;
    if (BoxesOverlap(spawn.pose, length, width, ego.pose, ego.length, ego.width)) return false;
    for (const ActorRuntime& other : actors) {
      if (!other.state.visible || other.state.removed || other.marker) continue;
      if (BoxesOverlap(spawn.pose, length, width, other.state.pose, other.state.length,
                       other.state.width)) {
        return false;
      }
    }
    return true;
  }

  std::vector<int> Indices(const std::vector<std::string>& names) const {
    std::vector<int> indices;
    for (const auto& name : names) {
      const int index = ActorIndex(name);
      if (index >= 0) indices.push_back(index);
    }
    return indices;
  }

  double Arg(const Behaviour& b, const std::string& key, double fallback) {
    const auto it = b.args.values.find(key);
    return it == b.args.values.end() ? fallback : evaluator.Number(it->second, fallback);
  }
  std::string Word(const Behaviour& b, const std::string& key, const std::string& fallback) {
    const auto it = b.args.values.find(key);
    return it == b.args.values.end() ? fallback : evaluator.Word(it->second, fallback);
  }
  bool Flag(const Behaviour& b, const std::string& key, bool fallback) {
    const auto it = b.args.values.find(key);
    return it == b.args.values.end() ? fallback : evaluator.Flag(it->second, fallback);
  }

  /// A lane-following path from `pose` (nearest lane of a vehicle), `length` m.
  Path LanePath(const Pose2& pose, double length, double* right_offset) {
    const auto nearest = network.NearestLane(pose, routes::LaneType::kDriving);
    if (!nearest) return Path({pose.position, pose.position + pose.Forward() * length});
    const LanePoint point = ProjectOnLane(network, nearest->lane, pose.position);
    if (right_offset) *right_offset = point.right;
    return Path(FollowLane(network, nearest->lane, point.s, length));
  }

  int TargetLane(const Pose2& pose, const std::string& direction, const SourceMark& mark) {
    const auto nearest = network.NearestLane(pose, routes::LaneType::kDriving);
    if (!nearest) throw ResolveError(mark, "the cut-in actor is on no lane");
    // From a parking or side lane the nearest driving lane may already be the target.
    const LanePoint here = ProjectOnLane(network, nearest->lane, pose.position);
    const double w = network.lanes()[static_cast<size_t>(nearest->lane)].width;
    if (std::fabs(here.right) > 0.6 * w) return nearest->lane;
    const int target = AdjacentLane(network, nearest->lane, direction == "left" ? 1 : -1);
    if (target < 0 ||
        network.lanes()[static_cast<size_t>(target)].type != routes::LaneType::kDriving) {
      throw ResolveError(mark, "no driving lane to the " + direction + " of the cut-in actor");
    }
    return target;
  }

  /// BicycleFlow's plan (catalogue C6): from the Biking lane nearest the source (within
  /// kBikeLaneReach), along the bike lanes (straight on first) through the next junction to
  /// kBikeFlowPastExit beyond its exit. Nullopt when no bike lane is that near or it reaches no
  /// junction exit.
  std::optional<Path> BikeLanePath(const Pose2& source) const {
    const auto nearest = network.NearestLane(source, routes::LaneType::kBike);
    if (!nearest || nearest->distance > kBikeLaneReach) return std::nullopt;
    std::vector<Vec2> points;
    const auto append = [&](const std::vector<Vec2>& shape, double from, double to) {
      const Path lane_path(shape);
      if (lane_path.empty()) return;
      to = std::min(to, lane_path.length());
      if (points.empty()) points.push_back(lane_path.At(from).position);
      double s = 0.0;
      for (size_t i = 1; i < shape.size(); ++i) {
        s += Distance(shape[i - 1], shape[i]);
        if (s <= from + 1e-6) continue;
        if (s >= to) break;
        if (Distance(points.back(), shape[i]) > 1e-6) points.push_back(shape[i]);
      }
      points.push_back(lane_path.At(to).position);
    };
    int lane = nearest->lane;
    double from = nearest->s;
    bool crossed = false;  // through a junction: the next ordinary lane is its exit
    for (int hops = 0; hops < 64 && lane >= 0; ++hops) {
      const routes::Lane& l = network.lanes()[static_cast<size_t>(lane)];
      if (crossed && !l.internal) {
        append(l.shape, 0.0, kBikeFlowPastExit);
        return Path(std::move(points));
      }
      append(l.shape, from, kInf);
      crossed = crossed || l.internal;
      from = 0.0;
      const routes::Connection* next = StraightOnConnection(network, lane);
      if (next == nullptr) break;
      if (next->via_lane >= 0 && next->via_lane != lane) {
        append(network.lanes()[static_cast<size_t>(next->via_lane)].shape, 0.0, kInf);
        crossed = true;
      }
      crossed = crossed || network.lanes()[static_cast<size_t>(lane)].junction >= 0;
      lane = next->to_lane;
    }
    return std::nullopt;
  }

  Path FlowPath(const Behaviour& b, const Pose2* ego_pose) {
    const Pose2 source = Resolve(b.args.points.at("source"), ego_pose);
    const Pose2 sink = Resolve(b.args.points.at("sink"), ego_pose);
    // Bicycles ride the bike lanes to their computed end (the sink only serves towns without
    // one); the route planner below knows only the driving lanes.
    if (Word(b, "kind", "vehicle") == "bicycle") {
      if (auto bike = BikeLanePath(source)) return std::move(*bike);
    }
    try {
      const DenseRoute path =
          routes::PlanRoute(network, {source.position, sink.position}, b.mark.ToString());
      std::vector<Vec2> path_points;
      for (const RoutePoint& point : path.points) path_points.push_back(point.pose.position);
      if (path_points.size() >= 2) return Path(std::move(path_points));
    } catch (const InputError& error) {
      throw ResolveError(b.mark, "flow: no lane path from source to sink (" + error.reason() + ")");
    }
    return Path({source.position, sink.position});
  }

  /// A path planned on the lanes from `from` to `to`, straight when there is none.
  Path PlannedPath(Vec2 from, Vec2 to, const Behaviour& b) const {
    try {
      const DenseRoute path = routes::PlanRoute(network, {from, to}, b.mark.ToString());
      std::vector<Vec2> points;
      for (const RoutePoint& p : path.points) points.push_back(p.pose.position);
      Path planned(std::move(points));
      if (!planned.empty()) return planned;
    } catch (const InputError&) {
    }
    return Path({from, to});
  }

  /// sim's form of a path, cut at `length` m (whole when longer). Degenerate paths become a
  /// short stub along `heading`, so that a controller always has two points.
  static sim::Path ToSim(const Path& path, const Pose2& start, double length = kInf) {
    std::vector<Vec2> points;
    double covered = 0.0;
    for (const Vec2 p : path.points()) {
      if (!points.empty()) {
        const double step = Distance(points.back(), p);
        if (covered + step >= length) {
          if (step > 0.0)
            points.push_back(points.back() + (p - points.back()) * ((length - covered) / step));
          covered = length;
          break;
        }
        covered += step;
      }
      points.push_back(p);
    }
    if (points.size() < 2 || covered < 1e-6) {
      points = {start.position, start.position + start.Forward() * 0.01};
    }
    try {
      return sim::Path(std::move(points));
    } catch (const std::invalid_argument&) {
      return sim::Path({start.position, start.position + start.Forward() * 0.01});
    }
  }

  void StartMotion(const Behaviour& b, int index) {
    ActorRuntime& actor = actors[static_cast<size_t>(index)];
    if (!actor.state.visible) Appear(index);
    const Pose2 pose = actor.state.pose;
    const ActorId id = actor.state.id;
    using Kind = Behaviour::Kind;
    std::unique_ptr<sim::Controller> controller;
    switch (b.kind) {
      case Kind::kKeepVelocity: {
        // Straight along its heading, reacting to nothing (KeepVelocity). The types use it for
        // walkers and ConstantVelocityAgent adversaries, both at their speed at once.
        sim::KeepVelocityParams params;
        params.actor = id;
        params.speed = Arg(b, "speed", 0.0);
        const double distance = Arg(b, "distance", kInf);
        params.distance = std::isfinite(distance) ? std::max(distance, 1e-3) : 0.0;
        params.duration = Arg(b, "duration", 0.0);
        params.force_speed = true;
        controller = sim::MakeKeepVelocity(params);
        break;
      }
      case Kind::kDrive: {
        // Along the lane (or a planned path to its target): a BasicAgent that ignores lights,
        // at `speed` at once (ConstantVelocityAgent) or gathering it at `accel`.
        const double distance = Arg(b, "distance", kInf);
        sim::BasicAgentParams params;
        params.actor = id;
        double offset = 0.0;  // m right of the lane centre
        if (b.args.points.contains("target")) {
          const Pose2 target = Resolve(b.args.points.at("target"), &ego.pose);
          params.path = ToSim(PlannedPath(pose.position, target.position, b), pose, distance);
        } else {
          params.path =
              ToSim(LanePath(pose, std::isfinite(distance) ? distance + 20.0 : 600.0, &offset),
                    pose, distance);
        }
        params.lateral_offset = -offset;
        if (b.args.values.contains("lateral")) params.lateral_offset_end = -Arg(b, "lateral", 0.0);
        params.target_speed = Arg(b, "speed", 0.0);
        const double accel = Arg(b, "accel", 0.0);
        params.force_speed = accel <= 0.0;
        if (accel > 0.0) params.acceleration = accel;
        params.duration = Arg(b, "duration", 0.0);
        params.detection.ignore_lights = true;
        params.detection.ignore_vehicles = !Flag(b, "brake_for_ego", false);
        params.detection.base_vehicle_threshold = 10.0;
        params.match_leader_speed = true;
        controller = sim::MakeBasicAgent(std::move(params));
        break;
      }
      case Kind::kCutIn: {
        const std::string direction = Word(b, "direction", "left");
        const int target = TargetLane(pose, direction, b.mark);
        const LanePoint point = ProjectOnLane(network, target, pose.position);
        sim::CutInParams params;
        params.actor = id;
        params.to_lane = ToSim(Path(FollowLane(network, target, point.s, 400.0)), pose);
        if (b.args.values.contains("speed")) {
          params.target_speed = Arg(b, "speed", 0.0);
        } else {
          params.speed_percentage = Arg(b, "speed_ego_percent", 100.0);
        }
        params.same_lane_time = Arg(b, "same_lane_time", 0.0);
        params.change_time = Arg(b, "change_time", 2.0);
        params.other_lane_time = Arg(b, "other_lane_time", 2.0);
        params.acceleration = Arg(b, "accel", 0.0);  // 0: at once
        params.then_speed = Arg(b, "then_speed", 0.0);
        params.then_distance = Arg(b, "then_distance", 0.0);
        controller = sim::MakeCutIn(std::move(params));
        break;
      }
      case Kind::kSyncArrival: {
        sim::SyncArrivalParams params;
        params.actor = id;
        params.actor_target = Resolve(b.args.points.at("actor_target"), &ego.pose).position;
        params.ego_target = Resolve(b.args.points.at("ego_target"), &ego.pose).position;
        params.path = ToSim(PlannedPath(pose.position, params.actor_target, b), pose);
        params.end_distance = Arg(b, "end_distance", 5.0);
        controller = sim::MakeSyncArrival(std::move(params));
        break;
      }
      case Kind::kChaseEgo: {
        // AdaptiveConstantVelocityAgent: the ego's speed plus speed_over_ego at once, matching
        // the speed of a vehicle in its path within detection + v.
        double offset = 0.0;
        sim::BasicAgentParams params;
        params.actor = id;
        params.path = ToSim(LanePath(pose, 800.0, &offset), pose);
        params.lateral_offset = -offset;
        params.speed_over_ego = Arg(b, "speed_over_ego", 25.0);
        params.force_speed = true;
        params.match_leader_speed = true;
        params.detection.ignore_lights = true;
        params.detection.base_vehicle_threshold = Arg(b, "detection", 10.0);
        params.detection.detection_speed_ratio = 1.0;
        controller = sim::MakeBasicAgent(std::move(params));
        break;
      }
      default:
        return;
    }
    StartController(index, std::move(controller));
  }

  void StartFlow(const Behaviour& b) {
    const int flow_index = static_cast<int>(flows.size());
    FlowRuntime flow;
    flow.name = "flow" + std::to_string(flow_index + 1);
    sim::FlowParams params;
    params.name = flow.name;
    params.path = ToSim(FlowPath(b, &ego.pose), ego.pose);
    params.speed = Arg(b, "speed", 10.0);
    params.gap_min = Arg(b, "gap_min", 20.0);
    params.gap_max = std::max(params.gap_min, Arg(b, "gap_max", 50.0));
    params.sink_distance = kSinkDistance;
    params.initial_actors = Flag(b, "prefill", false);
    const double lateral = Arg(b, "lateral", 0.0);  // m to the right
    params.lateral_offset = -lateral;
    params.max_actors = static_cast<int>(Arg(b, "max_actors", 0.0));
    if (Word(b, "kind", "vehicle") == "bicycle") {
      // BicycleFlow: BasicAgents ignoring lights and vehicles.
      params.subtype = ActorSubtype::kBicycle;
      params.constant_until_contact = false;
      params.detection.ignore_lights = true;
      params.detection.ignore_vehicles = true;
    } else if (Flag(b, "brakes", false)) {
      // OppositeActorFlow (10 m + 1.6 v) or, shifted over the centre line, InvadingActorFlow
      // (10 m + 2 v): BasicAgents braking for what is in their path.
      params.constant_until_contact = false;
      params.detection.ignore_lights = true;
      params.detection.base_vehicle_threshold = 10.0;
      params.detection.detection_speed_ratio = lateral != 0.0 ? 2.0 : 1.6;
    } else {
      // ActorFlow: constant velocity, ignoring everything until one of them collides.
      params.constant_until_contact = true;
    }
    flows.push_back(flow);
    drivers.push_back({sim::MakeFlow(std::move(params)), flow_index});
    BuildSnapshot();
    stepping_flow = flow_index;
    drivers.back().controller->Start(host, MixSeed(seed, "flow" + std::to_string(flow_index)));
    stepping_flow = -1;
  }

  void ApplyLights(const Behaviour& b) {
    const std::string ego_state = Word(b, "ego", "green");
    const std::string others = Word(b, "others", "red");
    if (ego_state == "normal" && others == "normal") {
      if (world) world->ReleaseSignals();
      return;
    }
    const int n = static_cast<int>(Arg(b, "junction", 1.0));
    const auto junction = route.JunctionAfter(trigger_s, n);
    if (!junction || !world) return;
    const Pose2 entry = route.At(junction->first);
    // The route's own links at this junction: stop lines near its entry.
    std::set<std::pair<std::string, int>> ego_links;
    std::string signal;
    for (const StopLine& line : routes::StopLinesOnRoute(network, route.route())) {
      const Vec2 middle = (line.left + line.right) * 0.5;
      if (Distance(middle, entry.position) < 15.0) {
        ego_links.insert({line.signal_id, line.link_index});
        signal = line.signal_id;
      }
    }
    if (signal.empty()) return;  // not signalised: nothing to override
    int source_lane = -1;
    if (b.args.points.contains("source")) {
      const Pose2 source = Resolve(b.args.points.at("source"), &ego.pose);
      const auto nearest = network.NearestLane(source, routes::LaneType::kDriving);
      if (nearest) source_lane = nearest->lane;
    }
    const SignalState source_state = ParseState(Word(b, "source_state", "green"));
    for (const routes::Connection& connection : network.connections()) {
      if (connection.signal_id != signal || connection.link_index < 0) continue;
      const bool ego_link = ego_links.contains({signal, connection.link_index});
      // `others: normal` forces only the route's links (DOS's forced green on the ego's lane).
      if (others == "normal" && !ego_link && source_lane < 0) continue;
      SignalState state = ParseState(others);
      if (ego_link) state = ParseState(ego_state);
      // The source approach: any link from the source lane (or the lanes it feeds from).
      if (source_lane >= 0 && connection.from_lane == source_lane) state = source_state;
      world->OverrideSignal(signal, connection.link_index, state);
    }
  }

  BackgroundHook EvaluateHook(const Behaviour& b) {
    BackgroundHook hook;
    hook.name = b.hook;
    for (const auto& [key, value] : b.args.values) {
      const Sampled sampled = evaluator.Evaluate(value);
      if (sampled.is_word()) {
        hook.words[key] = sampled.word;
      } else {
        hook.numbers[key] = sampled.number;
      }
    }
    for (const auto& [key, placement] : b.args.points) {
      hook.points[key] = Resolve(placement, &ego.pose).position;
    }
    if (const auto junction = route.JunctionAfter(trigger_s, 1)) {
      // The junction the hook is about (HandleJunctionScenario): its middle on the route.
      hook.points["junction"] = route.At((junction->first + junction->second) / 2).position;
    }
    return hook;
  }

  void StartNoise(const Behaviour& b) {
    NoiseSource source;
    for (const auto& placement : b.args.point_lists.at("points")) {
      source.points.push_back(Resolve(placement, &ego.pose).position);
      source.signs.push_back(noise_random.Uniform(0.0, 1.0) < 0.5 ? -1.0 : 1.0);
    }
    source.radius = Arg(b, "radius", 2.0);
    source.throttle_mean = Arg(b, "throttle_mean", 0.03);
    source.throttle_std = Arg(b, "throttle_std", 0.01);
    source.steer_mean = Arg(b, "steer_mean", 0.055);
    source.steer_std = Arg(b, "steer_std", 0.015);
    noise.push_back(std::move(source));
  }

  double Gaussian(double mean, double deviation) {
    // Box-Muller over our own uniform stream (the standard distributions are not portable).
    const double u1 = std::max(1e-12, noise_random.Uniform(0.0, 1.0));
    const double u2 = noise_random.Uniform(0.0, 1.0);
    return mean + deviation * std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
  }

  ConditionRuntime MakeCondition(const Condition& spec) {
    ConditionRuntime runtime;
    runtime.spec = &spec;
    runtime.start_time = now;
    runtime.start_odometer = odometer;
    runtime.delay = evaluator.Number(spec.delay, 0.0);
    using Kind = Condition::Kind;
    switch (spec.kind) {
      case Kind::kEgoNear:
      case Kind::kEgoTimeToArrival:
      case Kind::kEgoPassed:
        runtime.point = Resolve(spec.point, &ego.pose);
        break;
      case Kind::kEgoLeftJunction:
        runtime.junction =
            route.JunctionAfter(trigger_s, static_cast<int>(evaluator.Number(spec.amount, 1.0)));
        break;
      default:
        break;
    }
    if (spec.kind != Kind::kEgoLeftJunction) runtime.amount = evaluator.Number(spec.amount, 0.0);
    runtime.actor = ActorIndex(spec.actor);
    for (const auto& child : spec.children) runtime.children.push_back(MakeCondition(child));
    return runtime;
  }

  bool Holds(ConditionRuntime& c) {
    using Kind = Condition::Kind;
    bool now_true = false;
    const ActorRuntime* actor = c.actor >= 0 ? &actors[static_cast<size_t>(c.actor)] : nullptr;
    switch (c.spec->kind) {
      case Kind::kAlways:
        now_true = true;
        break;
      case Kind::kEgoNear:
        now_true = Distance(ego.pose.position, c.point.position) < c.amount;
        break;
      case Kind::kEgoTimeToArrival: {
        const double speed = ego.speed();
        now_true = speed > 0.1 && Distance(ego.pose.position, c.point.position) / speed < c.amount;
        break;
      }
      case Kind::kTime:
        now_true = now - c.start_time >= c.amount - 1e-9;
        break;
      case Kind::kEgoDrove:
        now_true = odometer - c.start_odometer >= c.amount;
        break;
      case Kind::kEgoPassed:
        now_true = Dot(c.point.Forward(), ego.pose.position - c.point.position) > 0.0;
        break;
      case Kind::kEgoLeftJunction:
        if (c.junction) {
          if (ego_s >= c.junction->first) c.entered = true;
          now_true = c.entered && ego_s > c.junction->second + 0.5;
        }
        break;
      case Kind::kActorNearEgo:
        now_true = actor && actor->state.visible &&
                   Distance(actor->state.pose.position, ego.pose.position) < c.amount;
        break;
      case Kind::kActorDone:
        now_true = actor && (actor->state.removed || actor->done);
        break;
      case Kind::kActorAheadOfEgo:
        now_true = actor && actor->state.visible &&
                   Dot(ego.pose.Forward(), actor->state.pose.position - ego.pose.position) >
                       (actor->state.length + ego.length) / 2.0;
        break;
      case Kind::kAll:
        now_true = true;
        for (auto& child : c.children) now_true = Holds(child) && now_true;
        break;
      case Kind::kAny:
        for (auto& child : c.children) now_true = Holds(child) || now_true;
        break;
    }
    if (c.delay <= 0.0) return now_true;
    if (now_true && c.held_since < 0.0) c.held_since = now;
    return c.held_since >= 0.0 && now - c.held_since >= c.delay - 1e-9;
  }

  NodeRuntime MakeNode(const Behaviour& spec) {
    NodeRuntime node;
    node.spec = &spec;
    for (const auto& child : spec.children) node.children.push_back(MakeNode(child));
    return node;
  }

  void StartNode(NodeRuntime& node) {
    node.started = true;
    const Behaviour& b = *node.spec;
    node.actors = Indices(b.actors);
    using Kind = Behaviour::Kind;
    switch (b.kind) {
      case Kind::kWait:
        node.condition = MakeCondition(b.condition);
        break;
      case Kind::kAppear:
        for (int index : node.actors) Appear(index);
        node.done = true;
        break;
      case Kind::kRemove:
        for (int index : node.actors) RemoveActor(index);
        node.done = true;
        break;
      case Kind::kStop:
        for (int index : node.actors) {
          ActorRuntime& actor = actors[static_cast<size_t>(index)];
          DropController(index);
          actor.done = true;
          actor.state.moving = false;
          actor.state.velocity = {};
          if (world && !actor.state.id.is_null()) world->Move(actor.state.id, actor.state.pose, {});
        }
        node.done = true;
        break;
      case Kind::kKeepVelocity:
      case Kind::kDrive:
      case Kind::kCutIn:
      case Kind::kSyncArrival:
      case Kind::kChaseEgo:
        for (int index : node.actors) StartMotion(b, index);
        break;
      case Kind::kActorFlow:
        StartFlow(b);
        break;
      case Kind::kOpenDoor:
        for (int index : node.actors) {
          ActorRuntime& actor = actors[static_cast<size_t>(index)];
          if (!actor.state.visible) Appear(index);
          if (world && !actor.state.id.is_null()) {
            world->SetDoor(actor.state.id, Word(b, "side", "left") == "left", true);
          }
        }
        node.done = true;
        break;
      case Kind::kTrafficLights:
        ApplyLights(b);
        node.end_time = now + Arg(b, "duration", 0.0);
        node.done = !b.args.values.contains("duration");
        break;
      case Kind::kBackground:
        if (world) world->Background(EvaluateHook(b));
        node.done = true;
        break;
      case Kind::kControlNoise:
        StartNoise(b);
        break;
      case Kind::kCriterion:
        wrong_direction_test = Word(b, "wrong_direction", "on") == "on";
        node.done = true;
        break;
      default:
        break;
    }
  }

  /// Advances a node one tick; true when it is done.
  bool TickNode(NodeRuntime& node) {
    if (node.done) return true;
    if (!node.started) StartNode(node);
    if (node.done) return true;
    using Kind = Behaviour::Kind;
    switch (node.spec->kind) {
      case Kind::kSequence:
        while (node.current < node.children.size() && TickNode(node.children[node.current])) {
          ++node.current;
        }
        node.done = node.current >= node.children.size();
        break;
      case Kind::kParallel: {
        bool all = true;
        for (auto& child : node.children) all = TickNode(child) && all;
        node.done = all;
        break;
      }
      case Kind::kRace: {
        bool any = false;
        for (auto& child : node.children) any = TickNode(child) || any;
        node.done = any;
        break;
      }
      case Kind::kWait:
        node.done = Holds(node.condition);
        break;
      case Kind::kKeepVelocity:
      case Kind::kDrive:
      case Kind::kCutIn:
      case Kind::kSyncArrival: {
        bool all = true;
        for (int index : node.actors) {
          const ActorRuntime& actor = actors[static_cast<size_t>(index)];
          all = all && (actor.done || actor.state.removed);
        }
        node.done = all;
        break;
      }
      case Kind::kTrafficLights:
        node.done = now >= node.end_time - 1e-9;
        break;
      default:
        break;  // flows, chases and noise run until the scenario ends
    }
    return node.done;
  }

  void Finish(bool by_timeout) {
    ended = true;
    timed_out = by_timeout;
    for (const CriterionDecl& criterion : scenario->criteria) {
      if (criterion.name == "scenario_timeout") {
        CriterionEvent event{"scenario_timeout", by_timeout, kScenarioPenalty,
                             by_timeout ? "the scenario timed out after " + Format(timeout) + " s"
                                        : "finished in time"};
        events.push_back(event);
      } else if (criterion.name == "yield_to_emergency_vehicle") {
        const int index = ActorIndex(criterion.actor);
        if (index < 0) continue;
        const ActorRuntime& ev = actors[static_cast<size_t>(index)];
        if (!ev.state.visible) continue;
        const bool ego_ahead =
            Dot(ev.state.pose.Forward(), ego.pose.position - ev.state.pose.position) > 0.0;
        events.push_back({"yield_to_emergency_vehicle", ego_ahead, kScenarioPenalty,
                          ego_ahead ? "the ego stayed ahead of the emergency vehicle"
                                    : "the ego let the emergency vehicle pass"});
      }
    }
    for (size_t i = 0; i < actors.size(); ++i) RemoveActor(static_cast<int>(i));
    drivers.clear();
    flows.clear();
    noise.clear();
    if (world) {
      world->ReleaseSignals();
      BackgroundHook reset;
      reset.name = "reset";
      world->Background(reset);
    }
    wrong_direction_test = true;
  }

  ScenarioTickResult Step(loopbench::Tick tick, const EgoState& ego_state,
                          const std::vector<ActorView>& views) {
    now = TickToSeconds(tick);
    tick_now = tick;
    ego = ego_state;
    world_views = views;
    if (last_ego_position) odometer += Distance(*last_ego_position, ego.pose.position);
    last_ego_position = ego.pose.position;
    ego_s = route.Project(ego.pose.position, &ego_index, 30);
    events.clear();
    ScenarioTickResult result;
    if (!triggered && !ended && ego_s >= trigger_s - kTriggerDistance) {
      triggered = true;
      trigger_time = now;
      for (size_t i = 0; i < actors.size(); ++i) {
        if (actors[i].decl && actors[i].decl->appear == "trigger") Appear(static_cast<int>(i));
      }
      if (scenario->end) end = MakeCondition(*scenario->end);
    }
    if (triggered && !ended) {
      bool behaviour_done = false;
      // A lane or point that cannot be resolved now refuses the route (InputError).
      Guard([&] { behaviour_done = TickNode(root); });
      StepControllers();
      const bool end_reached = end && Holds(*end);
      if (now - trigger_time >= timeout - 1e-9) {
        Finish(true);
      } else if (behaviour_done || end_reached) {
        Finish(false);
      }
    }
    for (const NoiseSource& source : noise) {
      for (size_t p = 0; p < source.points.size(); ++p) {
        if (Distance(ego.pose.position, source.points[p]) > source.radius) continue;
        result.throttle_noise +=
            Gaussian(source.signs[p] * source.throttle_mean, source.throttle_std);
        result.steer_noise += Gaussian(source.signs[p] * source.steer_mean, source.steer_std);
      }
    }
    result.triggered = triggered;
    result.ended = ended;
    result.suspend_agent_blocked = triggered && !ended && std::isfinite(timeout);
    result.wrong_direction_test = wrong_direction_test;
    result.events = events;
    SyncStates();
    return result;
  }
};

ScenarioEpisode::ScenarioEpisode(std::shared_ptr<const Scenario> scenario,
                                 const routes::RoadNetwork& network, const DenseRoute& route,
                                 std::uint64_t seed)
    : impl_(std::make_unique<Impl>(std::move(scenario), network, route, seed, nullptr)) {
  impl_->root = impl_->MakeNode(impl_->scenario->behaviour);
}

ScenarioEpisode::~ScenarioEpisode() = default;
ScenarioEpisode::ScenarioEpisode(ScenarioEpisode&&) noexcept = default;
ScenarioEpisode& ScenarioEpisode::operator=(ScenarioEpisode&&) noexcept = default;

std::vector<Diagnostic> ScenarioEpisode::Check(std::shared_ptr<const Scenario> scenario,
                                               const routes::RoadNetwork& network,
                                               const DenseRoute& route, std::uint64_t seed) {
  std::vector<Diagnostic> diagnostics;
  Impl impl(std::move(scenario), network, route, seed, &diagnostics);
  impl.CheckAll();
  return diagnostics;
}

std::optional<Pose2> ScenarioEpisode::ego_start() const { return impl_->ego_start; }

void ScenarioEpisode::Start(ScenarioWorld& world) {
  impl_->world = &world;
  for (size_t i = 0; i < impl_->actors.size(); ++i) {
    const ActorRuntime& actor = impl_->actors[i];
    if (actor.decl && actor.decl->appear == "start") impl_->Appear(static_cast<int>(i));
  }
  for (const Behaviour& hook : impl_->scenario->background) {
    world.Background(impl_->EvaluateHook(hook));
  }
  impl_->SyncStates();
}

ScenarioTickResult ScenarioEpisode::Tick(loopbench::Tick tick, const EgoState& ego,
                                         const std::vector<ActorView>& actors) {
  return impl_->Step(tick, ego, actors);
}

const std::vector<ContactEvent>& ScenarioWorld::NewContacts() const {
  static const std::vector<ContactEvent> kNone;
  return kNone;
}

const Scenario& ScenarioEpisode::scenario() const { return *impl_->scenario; }

double ScenarioEpisode::Parameter(const std::string& name) const {
  const auto& parameters = impl_->evaluator.parameters();
  const auto it = parameters.find(name);
  if (it == parameters.end() || it->second.is_word()) return std::nan("");
  return it->second.number;
}

std::string ScenarioEpisode::ParameterText(const std::string& name) const {
  const auto& parameters = impl_->evaluator.parameters();
  const auto it = parameters.find(name);
  if (it == parameters.end()) return "";
  if (it->second.is_word()) return it->second.word;
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", it->second.number);
  return buffer;
}

const Pose2& ScenarioEpisode::trigger_pose() const { return impl_->trigger_pose; }
double ScenarioEpisode::trigger_s() const { return impl_->trigger_s; }

std::optional<Pose2> ScenarioEpisode::Point(const std::string& name) const {
  const auto it = impl_->point_poses.find(name);
  if (it == impl_->point_poses.end()) return std::nullopt;
  return it->second;
}

const std::vector<ScenarioActorState>& ScenarioEpisode::actors() const { return impl_->states; }

const ScenarioActorState* ScenarioEpisode::FindActor(const std::string& name) const {
  for (const auto& state : impl_->states) {
    if (state.name == name) return &state;
  }
  return nullptr;
}

bool ScenarioEpisode::triggered() const { return impl_->triggered; }
bool ScenarioEpisode::ended() const { return impl_->ended; }

}  // namespace loopbench::scenarios
