// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/sim/controllers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "loopbench/common/random.h"

namespace loopbench::sim {

// ---------------------------------------------------------------------------------------------
// Path

Path::Path(std::vector<Vec2> points) {
  for (const Vec2 p : points) {
    if (!points_.empty() && Distance(points_.back(), p) < 1e-9) continue;
    points_.push_back(p);
  }
  if (points_.size() < 2) throw std::invalid_argument("a path needs two distinct points");
  arc_.reserve(points_.size());
  arc_.push_back(0.0);
  for (std::size_t i = 1; i < points_.size(); ++i) {
    arc_.push_back(arc_.back() + Distance(points_[i - 1], points_[i]));
  }
}

Path Path::FromPoses(const std::vector<Pose2>& poses) {
  std::vector<Vec2> points;
  points.reserve(poses.size());
  for (const Pose2& pose : poses) points.push_back(pose.position);
  return Path(std::move(points));
}

Path Path::FromRoute(const std::vector<RoutePoint>& route) {
  std::vector<Vec2> points;
  points.reserve(route.size());
  for (const RoutePoint& point : route) points.push_back(point.pose.position);
  return Path(std::move(points));
}

std::size_t Path::SegmentAt(double s) const {
  // The segment [i, i + 1] holding s; the last segment past the end.
  const auto it = std::upper_bound(arc_.begin(), arc_.end(), s);
  const auto index = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - arc_.begin()));
  return std::min(index, points_.size() - 1) - 1;
}

Pose2 Path::PoseAt(double s, double lateral) const {
  const double clamped = std::clamp(s, 0.0, length());
  const std::size_t i = SegmentAt(clamped);
  const Vec2 a = points_[i];
  const Vec2 b = points_[i + 1];
  const double segment = arc_[i + 1] - arc_[i];
  const double t = segment > 0.0 ? (clamped - arc_[i]) / segment : 0.0;
  Pose2 pose;
  pose.heading = std::atan2(b.y - a.y, b.x - a.x);
  pose.position = a + (b - a) * t + pose.Left() * lateral;
  return pose;
}

Path::Projection Path::Project(Vec2 point, double from, double to) const {
  Projection best;
  double best_distance = std::numeric_limits<double>::infinity();
  const std::size_t first = SegmentAt(std::max(0.0, from));
  const std::size_t last = SegmentAt(std::min(to, length()));
  for (std::size_t i = first; i <= last; ++i) {
    const SegmentProjection p = ProjectOntoSegment(point, points_[i], points_[i + 1]);
    const double distance = Distance(point, p.point);
    if (distance < best_distance) {
      best_distance = distance;
      best.s = arc_[i] + p.t * (arc_[i + 1] - arc_[i]);
      const Vec2 direction = points_[i + 1] - points_[i];
      best.lateral = Cross(direction, point - p.point) >= 0.0 ? distance : -distance;
    }
  }
  return best;
}

// ---------------------------------------------------------------------------------------------
// Shared pieces

void Controller::Start(ControllerContext& /*context*/, std::uint64_t /*seed*/) {}
void Controller::Stop(ControllerContext& /*context*/) {}

namespace {

const ActorView* FindActor(const ControllerContext& context, ActorId id) {
  const std::vector<ActorView>& actors = context.actors();
  const auto it = std::lower_bound(actors.begin(), actors.end(), id,
                                   [](const ActorView& a, ActorId b) { return a.id < b; });
  return it != actors.end() && it->id == id ? &*it : nullptr;
}

bool TouchedEgo(const ControllerContext& context, ActorId id) {
  for (const ContactEvent& contact : context.new_contacts()) {
    if (contact.other == id) return true;
  }
  return false;
}

/// Something to brake for ahead on the path: the free gap to it and its speed along the path.
struct Hazard {
  bool found{false};
  double gap{std::numeric_limits<double>::infinity()};  ///< m, bumper to bumper.
  double speed{0.0};                                    ///< m/s.
  bool light{false};
};

/// A vehicle of the path-following kind: where it is on its path and how fast it goes.
struct PathDriver {
  ActorId id;
  double s{0.0};
  double speed{0.0};
  double length{4.5};
  double width{1.9};
};

Hazard FindHazard(const ControllerContext& context, const Path& path, const PathDriver& driver,
                  double lateral, const Detection& detection, const std::vector<PathStop>& stops) {
  Hazard hazard;
  const double range =
      detection.base_vehicle_threshold + detection.detection_speed_ratio * driver.speed;
  const double front = driver.s + 0.5 * driver.length;
  const Vec2 here = path.PoseAt(driver.s, lateral).position;
  auto consider = [&](ActorId id, const Pose2& pose, Vec2 velocity, double length, double width) {
    if (id == driver.id) return;
    if (Distance(pose.position, here) > range + driver.length + length + 5.0) return;
    const Path::Projection p = path.Project(pose.position, driver.s, front + range + length);
    if (p.s <= driver.s) return;
    // In its way: the footprints overlap sideways and the other's centre is in its lane (CARLA's
    // agents test lane membership: a car in the next lane is passed, even by an actor shifted
    // towards it, as InvadingActorFlow's are).
    if (std::abs(p.lateral - lateral) > 0.5 * (driver.width + width) + 0.2) return;
    if (std::abs(p.lateral) > detection.lane_half_width) return;
    const double gap = p.s - 0.5 * length - front;
    if (gap > range || gap >= hazard.gap) return;
    hazard.found = true;
    hazard.gap = std::max(0.0, gap);
    hazard.speed = Dot(velocity, path.PoseAt(p.s).Forward());
    hazard.light = false;
  };
  if (!detection.ignore_vehicles) {
    const EgoState& ego = context.ego();
    consider(ActorId{}, ego.pose, ego.velocity, ego.length, ego.width);
    for (const ActorView& actor : context.actors()) {
      // CARLA's agents look at vehicles only (a parked car is one); walkers and props they
      // ignore, so that InvadingActorFlow's cars pass the cones that push them over.
      if (actor.kind != ActorKind::kVehicle && actor.subtype != ActorSubtype::kParkedCar) continue;
      consider(actor.id, actor.pose, actor.velocity, actor.length, actor.width);
    }
  }
  if (!detection.ignore_lights) {
    for (const PathStop& stop : stops) {
      const double gap = stop.s - front;
      // Already over the line: carry on, as a driver in the junction does.
      if (gap < -0.5 || gap > range || gap >= hazard.gap) continue;
      const SignalState state = context.Signal(stop.signal_id, stop.link_index);
      if (state != SignalState::kRed && state != SignalState::kYellow) continue;
      hazard.found = true;
      hazard.gap = std::max(0.0, gap);
      hazard.speed = 0.0;
      hazard.light = true;
    }
  }
  return hazard;
}

Vec2 VelocityAlong(const Pose2& pose, double speed) { return pose.Forward() * speed; }

// ---------------------------------------------------------------------------------------------
// BasicAgent, ConstantVelocityAgent, WaypointFollower

class BasicAgent final : public Controller {
 public:
  explicit BasicAgent(BasicAgentParams params) : params_(std::move(params)) {}

  void Start(ControllerContext& context, std::uint64_t /*seed*/) override {
    driver_.id = params_.actor;
    if (const ActorView* view = FindActor(context, params_.actor)) {
      driver_.s = params_.path.Project(view->pose.position).s;
      driver_.speed = Norm(view->velocity);
      driver_.length = view->length;
      driver_.width = view->width;
    }
    start_s_ = driver_.s;
  }

  void Step(ControllerContext& context, double dt) override {
    if (FindActor(context, params_.actor) == nullptr) return;  // removed by someone else
    elapsed_ += dt;
    if (params_.duration > 0.0 && elapsed_ >= params_.duration - 1e-9) finished_ = true;
    if (finished_) {  // stands where it stopped
      driver_.speed = 0.0;
      context.SetPose(params_.actor, PoseAt(driver_.s), {});
      return;
    }
    if (TouchedEgo(context, params_.actor)) collided_ = true;
    const bool forced = params_.force_speed && !collided_;
    const double target = params_.speed_over_ego
                              ? std::max(0.0, context.ego().speed() + *params_.speed_over_ego)
                              : params_.target_speed;
    // A forced speed is its speed from this tick on: it sets the detection range at once.
    PathDriver looking = driver_;
    if (forced) looking.speed = std::max(looking.speed, target);
    const Hazard hazard = FindHazard(context, params_.path, looking, Lateral(driver_.s),
                                     params_.detection, params_.stops);
    double speed = driver_.speed;
    if (hazard.found && params_.match_leader_speed && forced && !hazard.light) {
      // Matching a leader's speed one tick late never closes the last metres: it stops there.
      speed = hazard.gap < kStandOffGap ? 0.0 : std::clamp(hazard.speed, 0.0, target);
    } else if (hazard.found) {
      speed = forced ? 0.0 : std::max(0.0, speed - params_.deceleration * dt);
    } else if (forced) {
      speed = target;
    } else {
      speed = std::min(target, speed + params_.acceleration * dt);
    }
    driver_.s += speed * dt;
    if (driver_.s >= params_.path.length()) {
      driver_.s = params_.path.length();
      speed = 0.0;
      finished_ = true;
    }
    driver_.speed = speed;
    const Pose2 pose = PoseAt(driver_.s);
    context.SetPose(params_.actor, pose, VelocityAlong(pose, speed));
  }

  bool finished() const override { return finished_; }

 private:
  /// m to the left of the path at arc length s.
  double Lateral(double s) const {
    if (!params_.lateral_offset_end || params_.lateral_change_length <= 0.0) {
      return params_.lateral_offset;
    }
    const double t = std::clamp((s - start_s_) / params_.lateral_change_length, 0.0, 1.0);
    const double smooth = t * t * (3.0 - 2.0 * t);
    return params_.lateral_offset + (*params_.lateral_offset_end - params_.lateral_offset) * smooth;
  }
  /// The pose at arc length s, heading along the offset line while the offset changes.
  Pose2 PoseAt(double s) const {
    Pose2 pose = params_.path.PoseAt(s, Lateral(s));
    if (params_.lateral_offset_end && s > start_s_ &&
        s < start_s_ + params_.lateral_change_length) {
      const Vec2 ahead = params_.path.PoseAt(s + 0.5, Lateral(s + 0.5)).position;
      pose.heading = std::atan2(ahead.y - pose.position.y, ahead.x - pose.position.x);
    }
    return pose;
  }

  static constexpr double kStandOffGap = 2.0;  // m, bumper to bumper

  BasicAgentParams params_;
  PathDriver driver_;
  double start_s_{0.0};
  double elapsed_{0.0};
  bool collided_{false};
  bool finished_{false};
};

// ---------------------------------------------------------------------------------------------
// KeepVelocity and walkers

class KeepVelocity final : public Controller {
 public:
  explicit KeepVelocity(const KeepVelocityParams& params) : params_(params) {}

  void Start(ControllerContext& context, std::uint64_t /*seed*/) override {
    if (const ActorView* view = FindActor(context, params_.actor)) {
      start_ = view->pose;
      pose_ = view->pose;
      force_ = params_.force_speed || view->kind == ActorKind::kPedestrian;
      speed_ = Dot(view->velocity, view->pose.Forward());
    }
  }

  void Step(ControllerContext& context, double dt) override {
    if (FindActor(context, params_.actor) == nullptr) return;
    elapsed_ += dt;
    if (elapsed_ <= params_.idle || finished_) {
      context.SetPose(params_.actor, pose_, {});
      return;
    }
    speed_ = force_ ? params_.speed : std::min(params_.speed, speed_ + params_.acceleration * dt);
    travelled_ += speed_ * dt;
    const bool far_enough = params_.distance > 0.0 && travelled_ >= params_.distance;
    const bool long_enough = params_.duration > 0.0 && elapsed_ - params_.idle >= params_.duration;
    if (far_enough) travelled_ = params_.distance;
    pose_.position = start_.position + start_.Forward() * travelled_;
    if (far_enough || long_enough) {
      finished_ = true;
      speed_ = 0.0;
    }
    context.SetPose(params_.actor, pose_, VelocityAlong(pose_, speed_));
  }

  bool finished() const override { return finished_; }

 private:
  KeepVelocityParams params_;
  Pose2 start_;
  Pose2 pose_;
  bool force_{false};
  double speed_{0.0};
  double elapsed_{0.0};
  double travelled_{0.0};
  bool finished_{false};
};

// ---------------------------------------------------------------------------------------------
// SyncArrivalWithAgent

class SyncArrival final : public Controller {
 public:
  explicit SyncArrival(SyncArrivalParams params) : params_(std::move(params)) {}

  void Start(ControllerContext& context, std::uint64_t /*seed*/) override {
    if (const ActorView* view = FindActor(context, params_.actor)) {
      s_ = params_.path.Project(view->pose.position).s;
    }
  }

  void Step(ControllerContext& context, double dt) override {
    if (FindActor(context, params_.actor) == nullptr) return;
    const Pose2 now = params_.path.PoseAt(s_);
    const double remaining = Distance(now.position, params_.actor_target);
    if (remaining <= params_.end_distance) finished_ = true;
    const EgoState& ego = context.ego();
    const double ego_speed = ego.speed();
    if (!finished_) {
      speed_ = 0.0;
      if (ego_speed > 0.0) {
        const double ego_time = Distance(ego.pose.position, params_.ego_target) / ego_speed;
        speed_ = ego_time > 0.0 ? std::min(params_.max_speed, remaining / ego_time) : 0.0;
      }
    }
    s_ = std::min(params_.path.length(), s_ + speed_ * dt);
    if (s_ >= params_.path.length()) speed_ = 0.0;
    const Pose2 pose = params_.path.PoseAt(s_);
    context.SetPose(params_.actor, pose, VelocityAlong(pose, speed_));
  }

  bool finished() const override { return finished_; }

 private:
  SyncArrivalParams params_;
  double s_{0.0};
  double speed_{0.0};  // m/s, the last synchronised speed once finished
  bool finished_{false};
};

// ---------------------------------------------------------------------------------------------
// CutIn

class CutIn final : public Controller {
 public:
  explicit CutIn(CutInParams params) : params_(std::move(params)) {}

  void Start(ControllerContext& context, std::uint64_t /*seed*/) override {
    const ActorView* view = FindActor(context, params_.actor);
    if (view == nullptr) return;
    speed_ = Norm(view->velocity);
    // At least 1 m/s, so that a cut-in beside a standing ego still completes.
    target_speed_ = std::max(
        kMinSpeed, params_.target_speed ? *params_.target_speed
                                        : 0.01 * params_.speed_percentage * context.ego().speed());
    const bool own_lane = params_.from_lane.points().size() >= 2;
    const Path& from = own_lane ? params_.from_lane : params_.to_lane;
    const Path::Projection start = from.Project(view->pose.position);
    const double from_lateral = own_lane ? 0.0 : start.lateral;
    const double from_s = start.s;
    const double same = std::max(kMinLeg, params_.same_lane_time * speed_);
    const double change =
        std::max({kMinLeg, params_.min_change_length, params_.change_time * speed_});
    const double other = std::max(kMinLeg, params_.other_lane_time * speed_);
    const double to_s = params_.to_lane.Project(from.PoseAt(from_s, from_lateral).position).s;
    // The manoeuvre as a polyline at 0.5 m steps: same lane, a smooth blend, the other lane.
    std::vector<Vec2> points;
    const double total = same + change + other;
    const int steps = std::max(2, static_cast<int>(std::ceil(total / 0.5)));
    for (int i = 0; i <= steps; ++i) {
      const double u = total * static_cast<double>(i) / static_cast<double>(steps);
      const Vec2 a = from.PoseAt(from_s + u, from_lateral).position;
      const Vec2 b = params_.to_lane.PoseAt(to_s + u).position;
      const double t = std::clamp((u - same) / change, 0.0, 1.0);
      const double blend = t * t * (3.0 - 2.0 * t);
      points.push_back(a + (b - a) * blend);
    }
    manoeuvre_ = Path(std::move(points));
    end_s_on_to_lane_ = to_s + total;
    started_ = true;
  }

  void Step(ControllerContext& context, double dt) override {
    if (!started_ || FindActor(context, params_.actor) == nullptr) return;
    const bool follow_up = s_ >= manoeuvre_.length() && params_.then_speed > 0.0;
    const double target = follow_up ? params_.then_speed : target_speed_;
    if (params_.acceleration <= 0.0) {
      speed_ = target;
    } else if (speed_ < target) {
      speed_ = std::min(target, speed_ + params_.acceleration * dt);
    } else {
      speed_ = std::max(target, speed_ - params_.acceleration * dt);
    }
    s_ += speed_ * dt;
    Pose2 pose;
    if (s_ < manoeuvre_.length()) {
      pose = manoeuvre_.PoseAt(s_);
    } else {
      const double on_lane = end_s_on_to_lane_ + (s_ - manoeuvre_.length());
      const double follow_up_length = params_.then_speed > 0.0 ? params_.then_distance : 0.0;
      if (s_ >= manoeuvre_.length() + follow_up_length) finished_ = true;
      if (on_lane >= params_.to_lane.length()) speed_ = 0.0;
      pose = params_.to_lane.PoseAt(on_lane);
    }
    context.SetPose(params_.actor, pose, VelocityAlong(pose, speed_));
  }

  bool finished() const override { return finished_; }

 private:
  static constexpr double kMinLeg = 0.1;    // m, CARLA's shortest lane-change leg
  static constexpr double kMinSpeed = 1.0;  // m/s

  CutInParams params_;
  Path manoeuvre_;
  double end_s_on_to_lane_{0.0};
  double speed_{0.0};
  double target_speed_{0.0};
  double s_{0.0};
  bool started_{false};
  bool finished_{false};
};

// ---------------------------------------------------------------------------------------------
// Flows

class Flow final : public Controller {
 public:
  explicit Flow(FlowParams params) : params_(std::move(params)), random_(0) {}

  void Start(ControllerContext& context, std::uint64_t seed) override {
    random_ = RandomStream(seed);
    next_gap_ = SampleGap();
    if (params_.initial_actors) {
      // Fill the path from its far end back to the source, as CARLA's initial_actors does.
      std::vector<double> positions;
      for (double s = 0.0; s < params_.path.length() - params_.sink_distance; s += SampleGap()) {
        positions.push_back(s);
      }
      for (auto it = positions.rbegin(); it != positions.rend(); ++it) SpawnAt(context, *it);
    }
  }

  void Step(ControllerContext& context, double dt) override {
    // Any contact of one of ours with the ego: from now on all respect vehicles.
    for (const PathDriver& car : cars_) {
      if (TouchedEgo(context, car.id)) respecting_ = true;
    }
    const bool constant = params_.constant_until_contact && !respecting_;
    Detection detection = params_.detection;
    if (params_.constant_until_contact && respecting_) {
      detection.ignore_vehicles = false;
      detection.ignore_lights = true;
    }
    for (auto it = cars_.begin(); it != cars_.end();) {
      PathDriver& car = *it;
      if (FindActor(context, car.id) == nullptr) {  // removed by someone else
        it = cars_.erase(it);
        continue;
      }
      double speed = params_.speed;
      if (!constant) {
        const Hazard hazard =
            FindHazard(context, params_.path, car, params_.lateral_offset, detection, {});
        speed = hazard.found ? std::max(0.0, car.speed - kDeceleration * dt)
                             : std::min(params_.speed, car.speed + kAcceleration * dt);
      }
      car.speed = speed;
      car.s += speed * dt;
      if (car.s >= params_.path.length() - params_.sink_distance) {
        context.Remove(car.id);
        it = cars_.erase(it);
        continue;
      }
      const Pose2 pose = params_.path.PoseAt(car.s, params_.lateral_offset);
      context.SetPose(car.id, pose, VelocityAlong(pose, speed));
      ++it;
    }
    // The spawn rule: the newest car is more than the sampled gap from the source.
    const double newest = cars_.empty() ? std::numeric_limits<double>::infinity() : cars_.back().s;
    if (newest > next_gap_ && SpawnAt(context, 0.0)) next_gap_ = SampleGap();
  }

  void Stop(ControllerContext& context) override {
    for (const PathDriver& car : cars_) context.Remove(car.id);
    cars_.clear();
  }

 private:
  static constexpr double kAcceleration = 3.0;  // m/s^2
  static constexpr double kDeceleration = 4.0;  // m/s^2, BasicAgent's emergency brake

  double SampleGap() { return random_.Uniform(params_.gap_min, params_.gap_max); }

  bool SpawnAt(ControllerContext& context, double s) {
    if (params_.max_actors > 0 && spawned_ >= params_.max_actors) return false;
    ActorSpec spec = ActorSpec::Of(params_.subtype, params_.path.PoseAt(s, params_.lateral_offset),
                                   params_.name + "/" + std::to_string(spawned_));
    const ActorId id = context.TrySpawn(spec);
    if (id.is_null()) return false;
    ++spawned_;
    PathDriver car;
    car.id = id;
    car.s = s;
    car.speed = params_.speed;  // flows start at their speed
    car.length = spec.length;
    car.width = spec.width;
    cars_.push_back(car);
    context.SetPose(id, spec.pose, VelocityAlong(spec.pose, car.speed));
    return true;
  }

  FlowParams params_;
  RandomStream random_;
  std::vector<PathDriver> cars_;  // oldest (furthest along) first
  double next_gap_{0.0};
  int spawned_{0};
  bool respecting_{false};
};

}  // namespace

std::unique_ptr<Controller> MakeBasicAgent(BasicAgentParams params) {
  return std::make_unique<BasicAgent>(std::move(params));
}

std::unique_ptr<Controller> MakeConstantVelocity(ActorId actor, Path path, double speed,
                                                 Detection detection, std::vector<PathStop> stops) {
  BasicAgentParams params;
  params.actor = actor;
  params.path = std::move(path);
  params.target_speed = speed;
  params.detection = detection;
  params.detection.detection_speed_ratio = 1.0;  // base_vehicle_threshold + v
  params.stops = std::move(stops);
  params.force_speed = true;
  params.match_leader_speed = true;
  return MakeBasicAgent(std::move(params));
}

std::unique_ptr<Controller> MakeWaypointFollower(ActorId actor, Path path, double speed,
                                                 bool avoid_collision) {
  BasicAgentParams params;
  params.actor = actor;
  params.path = std::move(path);
  params.target_speed = speed;
  params.detection.ignore_lights = true;
  params.detection.ignore_vehicles = !avoid_collision;
  return MakeBasicAgent(std::move(params));
}

std::unique_ptr<Controller> MakeKeepVelocity(const KeepVelocityParams& params) {
  return std::make_unique<KeepVelocity>(params);
}

std::unique_ptr<Controller> MakeWalkerCross(ActorId walker, double distance, double speed,
                                            double idle) {
  KeepVelocityParams params;
  params.actor = walker;
  params.speed = speed;
  params.distance = distance;
  params.force_speed = true;
  params.idle = idle;
  return MakeKeepVelocity(params);
}

std::unique_ptr<Controller> MakeWalkerRun(ActorId walker, double distance, double speed) {
  return MakeWalkerCross(walker, distance, speed, 0.0);
}

std::unique_ptr<Controller> MakeSyncArrival(SyncArrivalParams params) {
  return std::make_unique<SyncArrival>(std::move(params));
}

std::unique_ptr<Controller> MakeCutIn(CutInParams params) {
  return std::make_unique<CutIn>(std::move(params));
}

std::unique_ptr<Controller> MakeFlow(FlowParams params) {
  return std::make_unique<Flow>(std::move(params));
}

std::unique_ptr<Controller> MakeActorFlow(std::string name, Path path, double gap_min,
                                          double gap_max, double speed, bool initial_actors) {
  FlowParams params;
  params.name = std::move(name);
  params.path = std::move(path);
  params.gap_min = gap_min;
  params.gap_max = gap_max;
  params.speed = speed;
  params.initial_actors = initial_actors;
  params.constant_until_contact = true;
  return MakeFlow(std::move(params));
}

double OppositeFlowHalfLength(double speed) { return 1.5 * (speed * 3.6) + 30.0; }

std::unique_ptr<Controller> MakeOppositeActorFlow(std::string name, Path path, double gap_min,
                                                  double gap_max, double speed) {
  FlowParams params;
  params.name = std::move(name);
  params.path = std::move(path);
  params.gap_min = gap_min;
  params.gap_max = gap_max;
  params.speed = speed;
  params.constant_until_contact = false;
  params.detection.base_vehicle_threshold = 10.0;
  params.detection.detection_speed_ratio = 1.6;
  return MakeFlow(std::move(params));
}

std::unique_ptr<Controller> MakeInvadingActorFlow(std::string name, Path path,
                                                  double spawn_distance, double speed,
                                                  double lateral_offset) {
  FlowParams params;
  params.name = std::move(name);
  params.path = std::move(path);
  params.gap_min = spawn_distance;
  params.gap_max = spawn_distance;
  params.speed = speed;
  params.constant_until_contact = false;
  params.detection.base_vehicle_threshold = 10.0;
  params.detection.detection_speed_ratio = 2.0;
  params.lateral_offset = lateral_offset;
  return MakeFlow(std::move(params));
}

std::unique_ptr<Controller> MakeBicycleFlow(std::string name, Path path, double gap_min,
                                            double gap_max, double speed, bool initial_actors) {
  FlowParams params;
  params.name = std::move(name);
  params.path = std::move(path);
  params.gap_min = gap_min;
  params.gap_max = gap_max;
  params.speed = speed;
  params.subtype = ActorSubtype::kBicycle;
  params.initial_actors = initial_actors;
  params.constant_until_contact = false;
  params.detection.ignore_lights = true;
  params.detection.ignore_vehicles = true;
  return MakeFlow(std::move(params));
}

}  // namespace loopbench::sim
