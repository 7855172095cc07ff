// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "sumo_traffic.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <set>
#include <stdexcept>
#include <utility>

#include "loopbench/common/time.h"

#include "libsumo_headers.h"

namespace loopbench::sim {
namespace {

// libsumo is one simulation per process; this is the process's claim on it.
bool g_sumo_in_use = false;

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr char kEgoId[] = "ego";
constexpr char kDefaultType[] = "DEFAULT_VEHTYPE";
// SUMO's follower keeps this gap to the ego (DESIGN.md, Traffic).
constexpr double kEgoMinGap = 2.5;
// Destinations tried before a background vehicle settles for its origin edge alone.
constexpr int kRouteAttempts = 10;
// A background car never appears this close to the ego: inserted at "max" speed just behind it,
// it would arrive before SUMO's car-following has the ego as its leader (DOS_01_18: rear-ended
// at tick 6).
constexpr double kEgoSpawnClearance = 40.0;  // m
constexpr int kSpawnAttempts = 10;
// KeepClearOfEgo: a background car moving at least kMovingGuard m/s stops kGuardGap m short of
// an ego straight ahead, braking at up to kGuardBraking m/s^2 (a tick's worth at a time).
constexpr double kMovingGuard = 0.5;
constexpr double kGuardBraking = 6.0;
constexpr double kGuardGap = 1.0;

// SUMO angle: degrees clockwise from north. Ours: radians counter-clockwise from east.
double ToSumoAngle(double heading) {
  double degrees = 90.0 - heading * kDegPerRad;
  degrees = std::fmod(degrees, 360.0);
  if (degrees < 0.0) degrees += 360.0;
  return degrees;
}
double FromSumoAngle(double degrees) { return WrapAngle((90.0 - degrees) / kDegPerRad); }

// SUMO places a vehicle by its front-bumper centre, we by the box centre.
Vec2 FrontOf(const Pose2& centre, double length) {
  return centre.position + centre.Forward() * (0.5 * length);
}

bool AllowsPassenger(const std::string& lane_id) {
  const std::vector<std::string> allowed = libsumo::Lane::getAllowed(lane_id);
  // An empty list means every class is allowed, or none (disallow="all", as on the shoulders
  // of imported CARLA towns): only the disallowed list tells the two apart.
  if (allowed.empty()) {
    const std::vector<std::string> disallowed = libsumo::Lane::getDisallowed(lane_id);
    return std::find(disallowed.begin(), disallowed.end(), "passenger") == disallowed.end();
  }
  return std::find(allowed.begin(), allowed.end(), "passenger") != allowed.end();
}

std::string LaneOf(const std::string& edge, int index) {
  return edge + "_" + std::to_string(index);
}

double MinDistanceToShape(const libsumo::TraCIPositionVector& shape, Vec2 point) {
  double best = INFINITY;
  for (std::size_t i = 0; i + 1 < shape.value.size(); ++i) {
    const Vec2 a{shape.value[i].x, shape.value[i].y};
    const Vec2 b{shape.value[i + 1].x, shape.value[i + 1].y};
    best = std::min(best, Distance(point, ProjectOntoSegment(point, a, b).point));
  }
  return best;
}

[[noreturn]] void RethrowAsRuntimeError(const std::exception& error) {
  throw std::runtime_error(std::string("SUMO: ") + error.what());
}

}  // namespace

SumoTraffic::SumoTraffic(const SumoTrafficParams& params, std::function<ActorId()> allocate_id)
    : allocate_id_(std::move(allocate_id)),
      random_(MixSeed(params.seed, std::string_view("sim.background"))),
      background_target_(params.density ? 0 : std::max(0, params.background_vehicles)),
      density_on_(params.density),
      pedestrian_target_(std::max(0, params.pedestrians)) {
  if (g_sumo_in_use) {
    throw std::runtime_error("a World already exists in this process (libsumo allows one)");
  }
  g_sumo_in_use = true;
  // SUMO finds its data (schemas, type maps) through SUMO_HOME.
  setenv("SUMO_HOME", "/usr/share/sumo", /*overwrite=*/0);
  const std::string step = std::to_string(kTickSeconds);
  std::vector<std::string> options{"sumo",
                                   "--net-file",
                                   params.net_file.string(),
                                   "--step-length",
                                   step,
                                   "--default.action-step-length",
                                   step,
                                   "--seed",
                                   std::to_string(params.seed % 2147483647u),
                                   "--no-step-log",
                                   "true",
                                   "--no-warnings",
                                   "true",
                                   "--duration-log.disable",
                                   "true",
                                   "--collision.action",
                                   "none",
                                   "--time-to-teleport",
                                   "-1",
                                   "--xml-validation",
                                   "never"};
  // The density mode spawns several cars on one edge at once: one refused must not hold up
  // the others.
  if (density_on_) options.insert(options.end(), {"--eager-insert", "true"});
  try {
    libsumo::Simulation::start(options);
  } catch (const std::exception& error) {
    g_sumo_in_use = false;
    RethrowAsRuntimeError(error);
  }
  try {
    // Edges background traffic may use, sorted so that choices depend only on the seed.
    for (const std::string& edge : libsumo::Edge::getIDList()) {
      if (edge.empty() || edge[0] == ':') continue;  // internal (junction) edges
      const int lanes = libsumo::Edge::getLaneNumber(edge);
      bool usable = false;
      for (int i = 0; i < lanes && !usable; ++i) usable = AllowsPassenger(LaneOf(edge, i));
      if (usable) edges_.push_back(edge);
    }
    std::sort(edges_.begin(), edges_.end());
    if (params.background_radius > 0.0) {
      for (const std::string& edge : edges_) {
        const double distance =
            MinDistanceToShape(libsumo::Lane::getShape(LaneOf(edge, 0)), params.ego_start.position);
        if (distance <= params.background_radius) origin_edges_.push_back(edge);
      }
    }
    if (origin_edges_.empty()) origin_edges_ = edges_;

    AddEgo(params);
    SpawnBackground();
    if (density_on_) StartDensity();
    if (pedestrian_target_ > 0) StartPedestrians();
  } catch (const std::exception& error) {
    libsumo::Simulation::close();
    g_sumo_in_use = false;
    RethrowAsRuntimeError(error);
  }
}

SumoTraffic::~SumoTraffic() {
  try {
    libsumo::Simulation::close();
  } catch (const std::exception&) {
    // Nothing sensible to do while tearing down; the next start reports real trouble.
  }
  g_sumo_in_use = false;
}

void SumoTraffic::AddEgo(const SumoTrafficParams& params) {
  const std::string type = "lb_ego_type";
  libsumo::VehicleType::copy(kDefaultType, type);
  libsumo::VehicleType::setLength(type, params.ego_length);
  libsumo::VehicleType::setWidth(type, params.ego_width);
  libsumo::VehicleType::setMinGap(type, kEgoMinGap);
  ego_.sumo_id = kEgoId;
  ego_.length = params.ego_length;
  ego_.width = params.ego_width;
  ego_.pose = params.ego_start;
  ego_.type = type;
  ego_.route_edges = EdgesAlong(params.ego_route);
  InsertMirrored(&ego_);
}

void SumoTraffic::InsertMirrored(Mirrored* mirrored) {
  // A one-edge route where it stands; moveToXY(keepRoute=2) moves it anywhere afterwards.
  const Vec2 front = FrontOf(mirrored->pose, mirrored->length);
  std::string edge = edges_.empty() ? std::string() : edges_.front();
  std::string lane = "best";
  std::string pos = "base";
  try {
    const libsumo::TraCIRoadPosition road =
        libsumo::Simulation::convertRoad(front.x, front.y, false, "passenger");
    edge = road.edgeID;
    lane = std::to_string(road.laneIndex);
    pos = std::to_string(std::max(0.0, road.pos));
  } catch (const libsumo::TraCIException&) {
    // Off the road: any route will do.
  }
  const std::string route =
      "lb_route_" + mirrored->sumo_id + "_" + std::to_string(next_sumo_index_++);
  // On its planned route, SUMO gets the rest of it: the ego then announces itself at the links
  // ahead, and traffic on minor roads yields to it.
  const auto on_route = std::find(mirrored->route_edges.begin(), mirrored->route_edges.end(), edge);
  mirrored->on_route = on_route != mirrored->route_edges.end();
  if (mirrored->on_route) {
    libsumo::Route::add(route, std::vector<std::string>(on_route, mirrored->route_edges.end()));
  } else {
    libsumo::Route::add(route, {edge});
  }
  libsumo::Vehicle::add(mirrored->sumo_id, route, mirrored->type, "now", lane, pos, "0");
  // SUMO must not drive it: no speed checks, no lane changes of its own.
  libsumo::Vehicle::setSpeedMode(mirrored->sumo_id, 0);
  libsumo::Vehicle::setLaneChangeMode(mirrored->sumo_id, 0);
}

void SumoTraffic::AddMirrored(ActorId id, ActorKind kind, const Pose2& pose, double length,
                              double width) {
  try {
    Mirrored mirrored;
    mirrored.sumo_id = "lb_scripted_" + std::to_string(id.value);
    mirrored.pose = pose;
    mirrored.length = length;
    const std::string type = mirrored.sumo_id + "_type";
    libsumo::VehicleType::copy(kDefaultType, type);
    libsumo::VehicleType::setLength(type, length);
    libsumo::VehicleType::setWidth(type, width);
    // Pedestrians and props mirrored as vehicles: traffic should still stop for them.
    if (kind != ActorKind::kVehicle) libsumo::VehicleType::setMinGap(type, 1.0);
    mirrored.type = type;
    InsertMirrored(&mirrored);
    mirrored_[id] = mirrored;
  } catch (const libsumo::TraCIException& error) {
    RethrowAsRuntimeError(error);
  }
}

void SumoTraffic::RemoveMirrored(ActorId id) {
  const auto it = mirrored_.find(id);
  if (it == mirrored_.end()) return;
  try {
    if (it->second.in_sumo) libsumo::Vehicle::remove(it->second.sumo_id);
  } catch (const libsumo::TraCIException&) {
    // Already gone from SUMO (e.g. it left the network): nothing to undo.
  }
  mirrored_.erase(it);
}

void SumoTraffic::SetMirroredPose(ActorId id, const Pose2& pose, double speed) {
  const auto it = mirrored_.find(id);
  if (it == mirrored_.end()) return;
  it->second.pose = pose;
  it->second.speed = speed;
}

void SumoTraffic::SetEgo(const Pose2& pose, double speed) {
  ego_.pose = pose;
  ego_.speed = speed;
}

std::vector<std::string> SumoTraffic::RandomRoute(const std::string& origin) {
  for (int attempt = 0; attempt < kRouteAttempts; ++attempt) {
    const auto index = random_.UniformInt(0, static_cast<std::int64_t>(edges_.size()) - 1);
    const std::string& destination = edges_[static_cast<std::size_t>(index)];
    if (destination == origin) continue;
    try {
      const libsumo::TraCIStage stage =
          libsumo::Simulation::findRoute(origin, destination, kDefaultType);
      if (!stage.edges.empty()) return stage.edges;
    } catch (const libsumo::TraCIException&) {
      // Unreachable destination: try another.
    }
  }
  return {origin};
}

ActorId SumoTraffic::AddTrafficVehicle(const Pose2& pose, double speed, const Vec2* destination) {
  try {
    const Vec2 front = FrontOf(pose, 5.0);
    const libsumo::TraCIRoadPosition road =
        libsumo::Simulation::convertRoad(front.x, front.y, false, "passenger");
    const std::string sumo_id = "lb_traffic_" + std::to_string(next_sumo_index_++);
    const std::string route = "lb_route_" + sumo_id;
    if (destination != nullptr) {
      const libsumo::TraCIRoadPosition to =
          libsumo::Simulation::convertRoad(destination->x, destination->y, false, "passenger");
      const libsumo::TraCIStage stage =
          libsumo::Simulation::findRoute(road.edgeID, to.edgeID, kDefaultType);
      if (stage.edges.empty()) {
        throw std::runtime_error("no route from " + road.edgeID + " to " + to.edgeID);
      }
      libsumo::Route::add(route, stage.edges);
    } else {
      libsumo::Route::add(route, RandomRoute(road.edgeID));
    }
    libsumo::Vehicle::add(sumo_id, route, kDefaultType, "now", std::to_string(road.laneIndex),
                          std::to_string(std::max(0.0, road.pos)),
                          std::to_string(std::max(0.0, speed)));
    const ActorId id = allocate_id_();
    driven_[id] = Driven{sumo_id, ActorKind::kVehicle, /*replace_on_arrival=*/false};
    return id;
  } catch (const libsumo::TraCIException& error) {
    RethrowAsRuntimeError(error);
  }
}

void SumoTraffic::SpawnBackground() {
  if (edges_.empty()) return;
  int alive = 0;
  for (const auto& [id, driven] : driven_) alive += driven.replace_on_arrival ? 1 : 0;
  for (; alive < background_target_; ++alive) {
    if (!SpawnOneBackground()) break;  // all spots near the ego: try again next tick
  }
}

bool SumoTraffic::SpawnOneBackground() {
  for (int attempt = 0; attempt < kSpawnAttempts; ++attempt) {
    const auto index = random_.UniformInt(0, static_cast<std::int64_t>(origin_edges_.size()) - 1);
    const std::string& origin = origin_edges_[static_cast<std::size_t>(index)];
    // Spread along the origin edge (insertion waits if the spot is taken).
    const double lane_length = libsumo::Lane::getLength(LaneOf(origin, 0));
    const double depart_pos = random_.Uniform(std::min(5.0, lane_length), lane_length);
    const libsumo::TraCIPosition at = libsumo::Simulation::convert2D(origin, depart_pos, 0);
    if (Distance(Vec2{at.x, at.y}, ego_.pose.position) < kEgoSpawnClearance) continue;
    const std::string sumo_id = "lb_bg_" + std::to_string(next_sumo_index_++);
    const std::string route = "lb_route_" + sumo_id;
    libsumo::Route::add(route, RandomRoute(origin));
    // "max": the fastest safe speed at that spot (a fixed speed may be refused near junctions).
    libsumo::Vehicle::add(sumo_id, route, kDefaultType, "now", "best", std::to_string(depart_pos),
                          "max");
    driven_[allocate_id_()] = Driven{sumo_id, ActorKind::kVehicle, /*replace_on_arrival=*/true};
    return true;
  }
  return false;
}

std::vector<std::string> SumoTraffic::EdgesAlong(const std::vector<Vec2>& points) const {
  constexpr double kSpacing = 5.0;  // m between the points mapped to edges
  std::vector<std::string> edges;
  Vec2 last{INFINITY, INFINITY};
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2 p = points[i];
    if (i + 1 < points.size() && Distance(p, last) < kSpacing) continue;
    last = p;
    std::string edge;
    try {
      edge = libsumo::Simulation::convertRoad(p.x, p.y, false, "passenger").edgeID;
    } catch (const libsumo::TraCIException&) {
      continue;
    }
    if (edge.empty() || edge[0] == ':' || (!edges.empty() && edges.back() == edge)) continue;
    if (edges.empty()) {
      edges.push_back(edge);
      continue;
    }
    // Fill any edge skipped between two samples with SUMO's own route between them.
    try {
      const libsumo::TraCIStage stage =
          libsumo::Simulation::findRoute(edges.back(), edge, kDefaultType);
      if (stage.edges.size() < 2) break;
      edges.insert(edges.end(), stage.edges.begin() + 1, stage.edges.end());
    } catch (const libsumo::TraCIException&) {
      break;  // not connected: keep the part that is
    }
  }
  return edges;
}

bool SumoTraffic::InPassengerLane(const Pose2& pose) const {
  try {
    const libsumo::TraCIRoadPosition road =
        libsumo::Simulation::convertRoad(pose.position.x, pose.position.y, false, "passenger");
    const libsumo::TraCIPosition centre =
        libsumo::Simulation::convert2D(road.edgeID, road.pos, road.laneIndex);
    const double width =
        libsumo::Lane::getWidth(road.edgeID + "_" + std::to_string(road.laneIndex));
    return Distance(Vec2{centre.x, centre.y}, pose.position) <= width / 2.0;
  } catch (const libsumo::TraCIException&) {
    return false;  // no lane near
  }
}

void SumoTraffic::PushMirrored(Mirrored& mirrored) {
  if (&mirrored != &ego_) {
    // moveToXY would put an actor beside the lanes into the nearest one, where traffic would
    // queue behind a cyclist still waiting on the sidewalk (and the ego behind the queue).
    const bool in_lane = InPassengerLane(mirrored.pose);
    if (!in_lane && mirrored.in_sumo) {
      libsumo::Vehicle::remove(mirrored.sumo_id);
      mirrored.in_sumo = false;
    }
    if (!in_lane) return;
    if (!mirrored.in_sumo) {
      InsertMirrored(&mirrored);
      mirrored.in_sumo = true;
    }
  }
  const Vec2 front = FrontOf(mirrored.pose, mirrored.length);
  if (mirrored.on_route) {
    libsumo::Vehicle::moveToXY(mirrored.sumo_id, "", -1, front.x, front.y,
                               ToSumoAngle(mirrored.pose.heading), /*keepRoute=*/1);
    const libsumo::TraCIPosition placed = libsumo::Vehicle::getPosition(mirrored.sumo_id);
    // Off its route (it left the planned path): anywhere, and SUMO forgets the route.
    mirrored.on_route = Distance(Vec2{placed.x, placed.y}, front) < 1.0;
  }
  if (!mirrored.on_route) {
    libsumo::Vehicle::moveToXY(mirrored.sumo_id, "", -1, front.x, front.y,
                               ToSumoAngle(mirrored.pose.heading), /*keepRoute=*/2);
  }
  // SUMO has no reverse: a reversing actor is a standing one to the traffic.
  libsumo::Vehicle::setSpeed(mirrored.sumo_id, std::max(0.0, mirrored.speed));
}

void SumoTraffic::Step() {
  try {
    PushMirrored(ego_);
    for (auto& [id, mirrored] : mirrored_) PushMirrored(mirrored);
    libsumo::Simulation::step();
    ReadActors();
    KeepClearOfEgo();
    RemoveFromClosedLanes();
    if (spawning_) SpawnBackground();
    if (density_on_) StepDensity();
    if (pedestrian_target_ > 0) StepPedestrians();
    ++step_count_;
  } catch (const libsumo::TraCIException& error) {
    RethrowAsRuntimeError(error);
  } catch (const libsumo::FatalTraCIError& error) {
    RethrowAsRuntimeError(error);
  }
}

void SumoTraffic::KeepClearOfEgo() {
  for (const ActorView& car : actors_) {
    const double speed = Norm(car.velocity);
    if (speed < kMovingGuard) continue;
    // The ego's half extents across and along the car's heading (its box turned by the
    // relative heading): it is ahead when it overlaps the car's corridor straight ahead.
    const double across_share = std::abs(std::sin(ego_.pose.heading - car.pose.heading));
    const double along_share = std::abs(std::cos(ego_.pose.heading - car.pose.heading));
    const double ego_across = across_share * ego_.length / 2.0 + along_share * ego_.width / 2.0;
    const double ego_along = along_share * ego_.length / 2.0 + across_share * ego_.width / 2.0;
    const Vec2 local = car.pose.ToLocal(ego_.pose.position);
    if (std::abs(local.y) > car.width / 2.0 + ego_across) continue;
    // m between the car's front and the ego; a little below 0 still counts (already touching).
    const double gap = local.x - car.length / 2.0 - ego_along;
    const double stopping = speed * speed / (2.0 * kGuardBraking) + kGuardGap;
    if (gap < -0.5 || gap > stopping) continue;
    const double safe = std::sqrt(2.0 * kGuardBraking * std::max(gap - kGuardGap, 0.0));
    if (safe >= speed) continue;
    const auto driven = driven_.find(car.id);
    if (driven == driven_.end()) continue;
    libsumo::Vehicle::slowDown(driven->second.sumo_id, safe, kTickSeconds);
  }
}

void SumoTraffic::RemoveFromClosedLanes() {
  if (closed_lanes_.empty()) return;
  std::vector<ActorId> doomed;
  for (const auto& [id, driven] : driven_) {
    if (!driven.seen) continue;
    if (closed_lanes_.count(libsumo::Vehicle::getLaneID(driven.sumo_id)) != 0) {
      doomed.push_back(id);
    }
  }
  for (const ActorId id : doomed) RemoveDriven(id);
}

void SumoTraffic::ReadActors() {
  const std::vector<std::string> arrived_list = libsumo::Simulation::getArrivedIDList();
  const std::set<std::string> arrived(arrived_list.begin(), arrived_list.end());
  const std::vector<std::string> on_net_list = libsumo::Vehicle::getIDList();
  const std::set<std::string> on_net(on_net_list.begin(), on_net_list.end());
  const std::vector<std::string> pending_list = libsumo::Simulation::getPendingVehicles();
  const std::set<std::string> pending(pending_list.begin(), pending_list.end());

  // A mirrored vehicle SUMO let arrive (e.g. at a dead end) is put back for the next push.
  if (arrived.count(ego_.sumo_id) != 0) InsertMirrored(&ego_);
  for (auto& [id, mirrored] : mirrored_) {
    if (mirrored.in_sumo && arrived.count(mirrored.sumo_id) != 0) InsertMirrored(&mirrored);
  }

  actors_.clear();
  for (auto it = driven_.begin(); it != driven_.end();) {
    Driven& driven = it->second;
    // Gone: arrived, or discarded by SUMO's insertion (neither running nor waiting to depart).
    const bool running = on_net.count(driven.sumo_id) != 0;
    if (arrived.count(driven.sumo_id) != 0 || (!running && pending.count(driven.sumo_id) == 0)) {
      held_.erase(it->first);
      it = driven_.erase(it);
      continue;
    }
    if (running) {
      if (!driven.seen) {
        driven.length = libsumo::Vehicle::getLength(driven.sumo_id);
        driven.width = libsumo::Vehicle::getWidth(driven.sumo_id);
        driven.seen = true;
        if (max_speed_ > 0.0) libsumo::Vehicle::setMaxSpeed(driven.sumo_id, max_speed_);
      }
      const libsumo::TraCIPosition front = libsumo::Vehicle::getPosition(driven.sumo_id);
      const double heading = FromSumoAngle(libsumo::Vehicle::getAngle(driven.sumo_id));
      const double speed = libsumo::Vehicle::getSpeed(driven.sumo_id);
      ActorView view;
      view.id = it->first;
      view.kind = driven.kind;
      view.pose.heading = heading;
      view.pose.position = Vec2{front.x, front.y} - view.pose.Forward() * (0.5 * driven.length);
      view.velocity = view.pose.Forward() * speed;
      view.length = driven.length;
      view.width = driven.width;
      view.background = true;
      actors_.push_back(view);
      driven.position = view.pose.position;
      if (density_on_ && driven.role != Role::kRandom) TrackDensity(driven, speed);
    }
    ++it;
  }

  // Pedestrians SUMO walks (nets with sidewalks and demand); ids in order of first sight.
  std::vector<std::string> persons = libsumo::Person::getIDList();
  std::sort(persons.begin(), persons.end());
  std::map<std::string, ActorId> still_here;
  for (const std::string& person : persons) {
    auto known = pedestrians_.find(person);
    const ActorId id = known != pedestrians_.end() ? known->second : allocate_id_();
    still_here[person] = id;
    ActorView view;
    view.id = id;
    view.kind = ActorKind::kPedestrian;
    view.subtype = ActorSubtype::kPedestrian;
    view.height = 1.8;
    view.length = libsumo::Person::getLength(person);
    view.width = libsumo::Person::getWidth(person);
    const libsumo::TraCIPosition front = libsumo::Person::getPosition(person);
    view.pose.heading = FromSumoAngle(libsumo::Person::getAngle(person));
    view.pose.position = Vec2{front.x, front.y} - view.pose.Forward() * (0.5 * view.length);
    view.velocity = view.pose.Forward() * libsumo::Person::getSpeed(person);
    view.background = true;
    actors_.push_back(view);
  }
  pedestrians_ = std::move(still_here);
  std::sort(actors_.begin(), actors_.end(),
            [](const ActorView& a, const ActorView& b) { return a.id < b.id; });
}

double SumoTraffic::DistanceOffLanes(Vec2 point) const {
  try {
    // "ignoring": the nearest lane of any vehicle class, sidewalks included.
    const libsumo::TraCIRoadPosition road =
        libsumo::Simulation::convertRoad(point.x, point.y, false, "ignoring");
    const std::string lane = LaneOf(road.edgeID, road.laneIndex);
    const double off = MinDistanceToShape(libsumo::Lane::getShape(lane), point) -
                       0.5 * libsumo::Lane::getWidth(lane);
    return std::max(0.0, off);
  } catch (const libsumo::TraCIException&) {
    return INFINITY;  // no lane at all
  }
}

void SumoTraffic::RemoveDriven(ActorId id) {
  const auto it = driven_.find(id);
  if (it == driven_.end()) return;
  try {
    libsumo::Vehicle::remove(it->second.sumo_id);
  } catch (const libsumo::TraCIException&) {
    // Already gone from SUMO.
  }
  driven_.erase(it);
  held_.erase(id);
  actors_.erase(std::remove_if(actors_.begin(), actors_.end(),
                               [id](const ActorView& view) { return view.id == id; }),
                actors_.end());
}

void SumoTraffic::HoldSpeed(ActorId id, bool hold) {
  const auto it = driven_.find(id);
  if (it == driven_.end() || !it->second.seen) return;
  try {
    // setSpeed holds until -1 hands the vehicle back to its car-following model.
    libsumo::Vehicle::setSpeed(it->second.sumo_id, hold ? 0.0 : -1.0);
    it->second.set_speed = -2.0;  // the density mode sets its speed afresh
  } catch (const libsumo::TraCIException& error) {
    RethrowAsRuntimeError(error);
  }
  if (hold) {
    held_.insert(id);
  } else {
    held_.erase(id);
  }
}

void SumoTraffic::SetMaxSpeed(double speed) {
  max_speed_ = std::max(0.0, speed);
  try {
    const double cap =
        max_speed_ > 0.0 ? max_speed_ : libsumo::VehicleType::getMaxSpeed(kDefaultType);
    for (const auto& [id, driven] : driven_) {
      if (driven.seen) libsumo::Vehicle::setMaxSpeed(driven.sumo_id, cap);
    }
  } catch (const libsumo::TraCIException& error) {
    RethrowAsRuntimeError(error);
  }
}

void SumoTraffic::CloseLane(const std::string& lane_id, bool closed) {
  if (closed) {
    closed_lanes_.insert(lane_id);
  } else {
    closed_lanes_.erase(lane_id);
  }
}

std::vector<std::string> SumoTraffic::SignalIds() const {
  std::vector<std::string> ids = libsumo::TrafficLight::getIDList();
  std::sort(ids.begin(), ids.end());
  return ids;
}

std::string SumoTraffic::SignalString(const std::string& signal_id) const {
  try {
    return libsumo::TrafficLight::getRedYellowGreenState(signal_id);
  } catch (const libsumo::TraCIException&) {
    throw std::invalid_argument("no traffic light '" + signal_id + "'");
  }
}

void SumoTraffic::HoldSignal(const std::string& signal_id, const std::string& state) {
  try {
    if (held_signals_.count(signal_id) == 0) {
      held_signals_[signal_id] = libsumo::TrafficLight::getProgram(signal_id);
    }
    // A state set by hand stays until the program is switched back.
    libsumo::TrafficLight::setRedYellowGreenState(signal_id, state);
  } catch (const libsumo::TraCIException& error) {
    RethrowAsRuntimeError(error);
  }
}

void SumoTraffic::ResumeSignal(const std::string& signal_id) {
  const auto it = held_signals_.find(signal_id);
  if (it == held_signals_.end()) return;
  try {
    libsumo::TrafficLight::setProgram(signal_id, it->second);
  } catch (const libsumo::TraCIException& error) {
    RethrowAsRuntimeError(error);
  }
  held_signals_.erase(it);
}

SignalState SumoTraffic::Signal(const std::string& signal_id, int link_index) const {
  std::string state;
  try {
    state = libsumo::TrafficLight::getRedYellowGreenState(signal_id);
  } catch (const libsumo::TraCIException&) {
    return SignalState::kOff;
  }
  if (link_index < 0 || static_cast<std::size_t>(link_index) >= state.size())
    return SignalState::kOff;
  switch (state[static_cast<std::size_t>(link_index)]) {
    case 'r':
    case 's':  // stop sign semantics: the ego must stop, as at red
    case 'u':  // red-yellow
      return SignalState::kRed;
    case 'y':
    case 'Y':
      return SignalState::kYellow;
    case 'g':
    case 'G':
      return SignalState::kGreen;
    default:  // 'o', 'O' (off) and anything unknown
      return SignalState::kOff;
  }
}

}  // namespace loopbench::sim
