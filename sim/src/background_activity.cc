// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
//
// SumoTraffic's density mode: Bench2Drive's BackgroundActivity near the ego
// (scenario-catalogue.md 1.4) on SUMO vehicles, and SUMO's pedestrians on the sidewalks.
// The ego's road is a chain of SUMO edges (its planned route); positions along it are
// "chain metres" of the front bumper.
#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <utility>

#include "loopbench/common/time.h"

#include "libsumo_headers.h"
#include "sumo_traffic.h"

namespace loopbench::sim {
namespace {

constexpr char kEgoId[] = "ego";
constexpr char kDefaultType[] = "DEFAULT_VEHTYPE";
constexpr char kPedestrianType[] = "DEFAULT_PEDTYPE";

// Decisions are taken every few ticks (0.2 s); SUMO keeps the speeds set in between.
constexpr std::int64_t kUpdateSteps = 4;
// A spawned car SUMO could not insert by then is given up.
constexpr std::int64_t kPendingSteps = 10;

// Road behaviour (BackgroundActivity defaults).
constexpr int kRoadFront = 2;            // cars ahead per lane
constexpr int kRoadBack = 2;             // cars behind per lane
constexpr double kRoadSpawnGap = 15.0;   // m between road cars spawned
constexpr double kRadiusMinBase = 30.0;  // m; r_min = 30 m + 1.7 s * v_ego
constexpr double kRadiusMaxBase = 45.0;  // m; r_max = 45 m + 1.7 s * v_ego
constexpr double kRadiusPerSpeed = 1.7;  // s
constexpr double kBehindSlack = 20.0;    // m behind r_max a lagging road car is removed
constexpr double kAheadSlack = 15.0;     // m beyond r_max no car is spawned ahead
constexpr double kSpeedCap = 25.0;       // m/s (90 km/h)
constexpr double kCatchUpFactor = 2.0;   // cars behind go up to 200 %
constexpr double kCatchUpStart = 10.0;   // m behind the ego where catching up starts
constexpr double kCatchUpFull = 30.0;    // m behind the ego where it is full
constexpr double kExcessBehind = 20.0;   // m; surplus cars behind go once this far back
// Strategic lane changes only (no overtaking: BackgroundActivity cars do not change lanes,
// but SUMO must let a car reach a lane its route continues on).
constexpr int kRoadLaneChangeMode = 0;

// Opposite lanes.
constexpr double kOppositeSource = 80.0;  // m ahead of the ego
constexpr double kOppositeGap = 40.0;     // m from the previous car before the next spawns
constexpr double kOppositeBehind = 80.0;  // m behind the ego they are removed
constexpr double kOppositeFar = 150.0;    // m; removed when further from the ego at all

// Junction entries.
constexpr double kJunctionDetectionBase = 30.0;  // m; 30 m + 1.5 s * v_ego
constexpr double kJunctionDetectionPerSpeed = 1.5;
constexpr double kEntryUpstream = 40.0;    // m before the junction
constexpr double kEntryMinLength = 15.0;   // m of lane needed for a source
constexpr double kEntryProbability = 0.8;  // a source is active with this probability
constexpr double kEntrySpawnGap = 15.0;    // m
constexpr int kEntryMaxAlive = 6;          // cars per source
constexpr int kJunctionMinIncoming = 3;    // edges in: a real junction, not a road joint
// Bench2Drive's Traffic-Manager cars take a junction without lights first come, first served.
// SUMO's cars on a minor approach wait for a gap in the priority flow, which the entry sources
// (a car every 15 m for as long as the ego approaches) and the opposite-lane sources beyond
// the junction never leave: a car that has stood at the end of an approach for this long
// pauses the sources that feed the other approaches.
constexpr double kEntryPatience = 4.0;   // s
constexpr double kEntryStopZone = 12.0;  // m before the end of its lane

constexpr double kFreeFar = 100.0;              // m; cars that left the ego's road go beyond it
constexpr double kSpawnClearance = 5.0;         // m of free gap around a spawned car in its lane
constexpr double kSpawnLateral = 2.0;           // m; actors nearer the lane centre block it
constexpr double kCarLength = 5.0;              // m, SUMO's default passenger car
constexpr double kInsertionDeceleration = 4.5;  // m/s^2, SUMO's default passenger decel

// Pedestrians.
constexpr std::int64_t kPedestrianUpdateSteps = 20;  // 1 s
constexpr double kPedestrianSpawnRadius = 120.0;     // m around the ego
constexpr double kPedestrianFar = 150.0;             // m; removed beyond

std::string LaneOf(const std::string& edge, int index) {
  return edge + "_" + std::to_string(index);
}

bool AllowsPassenger(const std::string& lane_id) {
  const std::vector<std::string> allowed = libsumo::Lane::getAllowed(lane_id);
  return allowed.empty() || std::find(allowed.begin(), allowed.end(), "passenger") != allowed.end();
}

bool IsInternal(const std::string& id) { return !id.empty() && id[0] == ':'; }

// ":J12_3_0" -> "J12": SUMO internal lanes are <junction>_<link>_<lane>.
std::string JunctionOfInternalLane(const std::string& lane) {
  std::string id = lane.substr(1);
  for (int i = 0; i < 2; ++i) {
    const std::size_t cut = id.rfind('_');
    if (cut == std::string::npos) return {};
    id.resize(cut);
  }
  return id;
}

Vec2 ToVec(const libsumo::TraCIPosition& p) { return Vec2{p.x, p.y}; }

}  // namespace

void SumoTraffic::StartDensity() {
  Density& d = density_;
  // Opposite edges (ends swapped) and the junction at each edge's end.
  struct Ends {
    Vec2 start;
    Vec2 end;
  };
  std::map<std::string, Ends> ends;
  for (const std::string& edge : edges_) {
    const int lanes = libsumo::Edge::getLaneNumber(edge);
    const libsumo::TraCIPositionVector shape = libsumo::Lane::getShape(LaneOf(edge, lanes - 1));
    if (shape.value.size() < 2) continue;
    ends[edge] = Ends{ToVec(shape.value.front()), ToVec(shape.value.back())};
    for (int i = 0; i < lanes; ++i) {
      for (const libsumo::TraCIConnection& link : libsumo::Lane::getLinks(LaneOf(edge, i))) {
        if (!IsInternal(link.approachedInternal)) continue;
        d.junction_of[edge] = JunctionOfInternalLane(link.approachedInternal);
        break;
      }
      if (d.junction_of.count(edge) != 0) break;
    }
  }
  constexpr double kOppositeMatch = 15.0;  // m between swapped ends
  for (const auto& [edge, e] : ends) {
    double best = 2.0 * kOppositeMatch;
    for (const auto& [other, o] : ends) {
      if (other == edge) continue;
      const double a = Distance(o.start, e.end);
      const double b = Distance(o.end, e.start);
      if (a < kOppositeMatch && b < kOppositeMatch && a + b < best) {
        best = a + b;
        d.opposite[edge] = other;
      }
    }
  }
  for (const auto& [edge, junction] : d.junction_of) d.incoming[junction].push_back(edge);
  std::vector<std::string> chain = ego_.route_edges;
  if (chain.empty()) {
    try {
      const Vec2 front = ego_.pose.position + ego_.pose.Forward() * (0.5 * ego_.length);
      chain.push_back(
          libsumo::Simulation::convertRoad(front.x, front.y, false, "passenger").edgeID);
    } catch (const libsumo::TraCIException&) {
      // No road under the ego: the road behaviour waits until it is on one.
    }
  }
  SetChain(std::move(chain));
}

void SumoTraffic::SetChain(std::vector<std::string> chain) {
  Density& d = density_;
  d.chain = std::move(chain);
  d.chain_start.assign(d.chain.size(), 0.0);
  d.chain_index.clear();
  double s = 0.0;
  for (std::size_t j = 0; j < d.chain.size(); ++j) {
    d.chain_start[j] = s;
    d.chain_index.emplace(d.chain[j], static_cast<int>(j));
    const std::string lane = LaneOf(d.chain[j], 0);
    s += libsumo::Lane::getLength(lane);
    if (j + 1 < d.chain.size()) {
      // The junction between two edges: the straight gap between their lane-0 ends.
      const libsumo::TraCIPositionVector a = libsumo::Lane::getShape(lane);
      const libsumo::TraCIPositionVector b = libsumo::Lane::getShape(LaneOf(d.chain[j + 1], 0));
      if (!a.value.empty() && !b.value.empty()) {
        s += Distance(ToVec(a.value.back()), ToVec(b.value.front()));
      }
    }
  }
  for (auto& [id, driven] : driven_) driven.on_chain = false;
}

void SumoTraffic::TrackDensity(Driven& driven, double speed) {
  driven.lane = libsumo::Vehicle::getLaneID(driven.sumo_id);
  driven.lane_pos = libsumo::Vehicle::getLanePosition(driven.sumo_id);
  if (driven.lane.empty()) return;
  if (IsInternal(driven.lane)) {
    if (driven.on_chain) driven.s += speed * kTickSeconds;  // through the junction
    return;
  }
  const std::size_t cut = driven.lane.rfind('_');
  driven.lane_index = std::stoi(driven.lane.substr(cut + 1));
  const auto it = density_.chain_index.find(driven.lane.substr(0, cut));
  driven.on_chain = it != density_.chain_index.end();
  if (driven.on_chain) {
    driven.s = density_.chain_start[static_cast<std::size_t>(it->second)] + driven.lane_pos;
  }
}

void SumoTraffic::TrackEgoOnChain() {
  Density& d = density_;
  d.ego_speed = std::max(0.0, ego_.speed);
  std::string lane;
  try {
    lane = libsumo::Vehicle::getLaneID(kEgoId);
  } catch (const libsumo::TraCIException&) {
    return;  // not inserted yet
  }
  if (lane.empty()) return;
  d.ego_internal = IsInternal(lane);
  if (d.ego_internal) {
    if (d.ego_on_chain) d.ego_s += d.ego_speed * kTickSeconds;
    return;
  }
  d.ego_lane = lane;
  d.ego_lane_pos = libsumo::Vehicle::getLanePosition(kEgoId);
  d.ego_edge = lane.substr(0, lane.rfind('_'));
  auto it = d.chain_index.find(d.ego_edge);
  if (it == d.chain_index.end() && ego_.route_edges.empty()) {
    // No planned route: the ego's road is the edge it is on.
    SetChain({d.ego_edge});
    it = d.chain_index.find(d.ego_edge);
  }
  d.ego_on_chain = it != d.chain_index.end();
  if (d.ego_on_chain)
    d.ego_s = d.chain_start[static_cast<std::size_t>(it->second)] + d.ego_lane_pos;
}

void SumoTraffic::StepDensity() {
  TrackEgoOnChain();
  if (step_count_ % kUpdateSteps != 0) return;
  DensityRemovals();
  DensityRoad();
  DensityOpposite();
  DensityJunction();
  DensitySpeeds();
}

void SumoTraffic::DensityRemovals() {
  const Density& d = density_;
  const double r_min = kRadiusMinBase + kRadiusPerSpeed * d.ego_speed + exit_space_;
  const double r_max = kRadiusMaxBase + kRadiusPerSpeed * d.ego_speed + exit_space_;
  const Vec2 ego = ego_.pose.position;
  const Vec2 forward = ego_.pose.Forward();
  std::vector<ActorId> doomed;
  std::map<int, std::vector<std::pair<double, ActorId>>> ahead, behind;  // by lane index
  for (auto& [id, driven] : driven_) {
    if (driven.role == Role::kRandom) continue;
    if (!driven.seen) {
      if (step_count_ - driven.spawn_step > kPendingSteps) doomed.push_back(id);
      continue;
    }
    if (driven.role == Role::kRoad && (!driven.on_chain || !d.ego_on_chain)) {
      driven.role = Role::kFree;  // it left the ego's road (or the ego did)
    }
    const Vec2 offset = driven.position - ego;
    const double distance = Norm(offset);
    switch (driven.role) {
      case Role::kRoad: {
        const double ds = driven.s - d.ego_s;
        if (ds < -(r_max - exit_space_ + kBehindSlack)) {  // extend_road_exit is for those ahead
          doomed.push_back(id);
        } else if (ds > 0.0) {
          ahead[driven.lane_index].emplace_back(ds, id);
        } else {
          behind[driven.lane_index].emplace_back(-ds, id);
        }
        break;
      }
      case Role::kOpposite:
        if (Dot(offset, forward) < -kOppositeBehind || distance > kOppositeFar)
          doomed.push_back(id);
        break;
      default:
        if (distance > kFreeFar) doomed.push_back(id);
        break;
    }
  }
  // Surplus road cars (e.g. after the ego passed one) go once out of the ego's way.
  for (auto& [lane, cars] : ahead) {
    std::sort(cars.begin(), cars.end());
    for (std::size_t k = kRoadFront; k < cars.size(); ++k) {
      if (cars[k].first > r_min) doomed.push_back(cars[k].second);
    }
  }
  for (auto& [lane, cars] : behind) {
    std::sort(cars.begin(), cars.end());
    for (std::size_t k = kRoadBack; k < cars.size(); ++k) {
      if (cars[k].first > kExcessBehind) doomed.push_back(cars[k].second);
    }
  }
  std::sort(doomed.begin(), doomed.end());
  doomed.erase(std::unique(doomed.begin(), doomed.end()), doomed.end());
  for (const ActorId id : doomed) RemoveDriven(id);
}

bool SumoTraffic::ChainToLane(double s, int lane_index, std::string* edge, double* pos) const {
  const Density& d = density_;
  if (s < 0.0 || d.chain.empty()) return false;
  const auto after = std::upper_bound(d.chain_start.begin(), d.chain_start.end(), s);
  if (after == d.chain_start.begin()) return false;
  const std::size_t j = static_cast<std::size_t>(after - d.chain_start.begin()) - 1;
  if (lane_index >= libsumo::Edge::getLaneNumber(d.chain[j])) return false;
  const std::string lane = LaneOf(d.chain[j], lane_index);
  if (!AllowsPassenger(lane) || closed_lanes_.count(lane) != 0) return false;
  const double along = s - d.chain_start[j];
  if (along < 1.0 || along > libsumo::Lane::getLength(lane) - 1.0) return false;  // in a junction
  *edge = d.chain[j];
  *pos = along;
  return true;
}

bool SumoTraffic::SpawnClear(const Pose2& spot, bool entry) const {
  for (const Zone& zone : density_.zones) {
    if ((!zone.entries_only || entry) && Distance(spot.position, zone.centre) <= zone.radius)
      return false;
  }
  // Blocked by anything in that lane (laterally within kSpawnLateral) too close along it.
  auto blocks = [&](Vec2 centre, double length) {
    const Vec2 local = spot.ToLocal(centre);
    return std::abs(local.y) < kSpawnLateral &&
           std::abs(local.x + 0.5 * kCarLength) < kSpawnClearance + 0.5 * (length + kCarLength);
  };
  if (blocks(ego_.pose.position, ego_.length)) return false;
  for (const auto& [id, mirrored] : mirrored_) {
    if (blocks(mirrored.pose.position, mirrored.length)) return false;
  }
  for (const ActorView& actor : actors_) {
    if (blocks(actor.pose.position, actor.length)) return false;
  }
  // Cars spawned but not on the network yet (their position is their front bumper).
  for (const auto& [id, driven] : driven_) {
    if (driven.seen || driven.role == Role::kRandom) continue;
    if (blocks(driven.position - spot.Forward() * (0.5 * kCarLength), kCarLength)) return false;
  }
  return true;
}

namespace {

/// The edge after `edge` in `route`, or "" at its end.
std::string NextEdge(const std::vector<std::string>& route, const std::string& edge) {
  const auto at = std::find(route.begin(), route.end(), edge);
  if (at == route.end() || std::next(at) == route.end()) return {};
  return *std::next(at);
}

/// True when `lane` has a link onto `next_edge` (or there is no next edge): a car given a fixed
/// departure speed in a lane that must change lanes first is refused by SUMO with an error.
bool LeadsTo(const std::string& lane, const std::string& next_edge) {
  if (next_edge.empty()) return true;
  for (const libsumo::TraCIConnection& link : libsumo::Lane::getLinks(lane)) {
    const std::string& to = link.approachedLane;  // "<edge>_<index>"
    if (to.substr(0, to.rfind('_')) == next_edge) return true;
  }
  return false;
}

}  // namespace

Pose2 SumoTraffic::LanePose(const std::string& edge, int lane_index, double pos) const {
  const double length = libsumo::Lane::getLength(LaneOf(edge, lane_index));
  const double a = std::clamp(pos - 0.5, 0.0, length);
  const double b = std::clamp(pos + 0.5, 0.0, length);
  const Vec2 pa = ToVec(libsumo::Simulation::convert2D(edge, a, lane_index));
  const Vec2 pb = ToVec(libsumo::Simulation::convert2D(edge, b, lane_index));
  const Vec2 at = ToVec(libsumo::Simulation::convert2D(edge, pos, lane_index));
  return Pose2{at, std::atan2(pb.y - pa.y, pb.x - pa.x)};
}

ActorId SumoTraffic::SpawnDensityCar(const std::string& edge, int lane_index, double pos, Role role,
                                     std::vector<std::string> route) {
  const std::string sumo_id = "lb_ba_" + std::to_string(next_sumo_index_++);
  const std::string route_id = "lb_route_" + sumo_id;
  try {
    libsumo::Route::add(route_id, route);
    // Road cars start at the ego's pace (a faster one behind would pass it before the next
    // update slows it); the others as fast as is safe there.
    std::string speed = "max";
    if (role == Role::kRoad) {
      // Unless it could not stop before the lane's end at that speed (SUMO refuses then).
      const double v = density_.ego_speed;
      const double room = libsumo::Lane::getLength(LaneOf(edge, lane_index)) - pos;
      if (room > v * v / (2.0 * kInsertionDeceleration) + kCarLength &&
          LeadsTo(LaneOf(edge, lane_index), NextEdge(route, edge))) {
        speed = std::to_string(v);
      }
    }
    libsumo::Vehicle::add(sumo_id, route_id, kDefaultType, "now", std::to_string(lane_index),
                          std::to_string(pos), speed);
    if (role == Role::kRoad) libsumo::Vehicle::setLaneChangeMode(sumo_id, kRoadLaneChangeMode);
  } catch (const libsumo::TraCIException&) {
    return ActorId{};  // SUMO refused the spot: the next update tries again
  }
  Driven driven{sumo_id, ActorKind::kVehicle, /*replace_on_arrival=*/false};
  driven.role = role;
  driven.spawn_step = step_count_;
  driven.lane = LaneOf(edge, lane_index);
  driven.lane_index = lane_index;
  driven.lane_pos = pos;
  driven.position = ToVec(libsumo::Simulation::convert2D(edge, pos, lane_index));
  const auto chained = density_.chain_index.find(edge);
  if (chained != density_.chain_index.end()) {
    driven.on_chain = true;
    driven.s = density_.chain_start[static_cast<std::size_t>(chained->second)] + pos;
  }
  const ActorId id = allocate_id_();
  driven_[id] = driven;
  return id;
}

void SumoTraffic::DensityRoad() {
  Density& d = density_;
  if (!spawning_ || !d.ego_on_chain || d.ego_edge.empty()) return;
  const double r_max = kRadiusMaxBase + kRadiusPerSpeed * d.ego_speed + exit_space_;
  const auto ego_index = d.chain_index.find(d.ego_edge);
  if (ego_index == d.chain_index.end()) return;
  const int lanes = libsumo::Edge::getLaneNumber(d.ego_edge);
  for (int lane = 0; lane < lanes; ++lane) {
    const std::string lane_id = LaneOf(d.ego_edge, lane);
    if (!AllowsPassenger(lane_id) || closed_lanes_.count(lane_id) != 0) continue;
    double farthest_ahead = d.ego_s;
    double farthest_behind = d.ego_s;
    int ahead = 0;
    int behind = 0;
    for (const auto& [id, driven] : driven_) {
      if (driven.role != Role::kRoad || !driven.on_chain || driven.lane_index != lane) continue;
      if (driven.s > d.ego_s) {
        ++ahead;
        farthest_ahead = std::max(farthest_ahead, driven.s);
      } else {
        ++behind;
        farthest_behind = std::min(farthest_behind, driven.s);
      }
    }
    const bool ego_lane = lane_id == d.ego_lane;
    auto spawn = [&](double s) {
      std::string edge;
      double pos = 0.0;
      if (!ChainToLane(s, lane, &edge, &pos)) return false;
      if (!SpawnClear(LanePose(edge, lane, pos), false)) return false;
      const std::size_t from = static_cast<std::size_t>(d.chain_index.at(edge));
      std::vector<std::string> route(d.chain.begin() + static_cast<std::ptrdiff_t>(from),
                                     d.chain.end());
      if (route.size() == 1) route = RandomRoute(edge);
      return !SpawnDensityCar(edge, lane, pos, Role::kRoad, std::move(route)).is_null();
    };
    // Ahead, the farthest first: SUMO checks a new car against the follower it gets.
    std::vector<double> wanted;
    for (double s = std::max(d.ego_s, farthest_ahead) + kRoadSpawnGap; ahead < kRoadFront;
         ++ahead, s += kRoadSpawnGap) {
      if (ego_lane) s = std::max(s, d.front_floor);
      if (s > d.ego_s + r_max + kAheadSlack) break;
      wanted.push_back(s);
    }
    for (auto it = wanted.rbegin(); it != wanted.rend(); ++it) spawn(*it);
    for (; behind < kRoadBack; ++behind) {
      const double s = std::min(d.ego_s, farthest_behind) - kRoadSpawnGap;
      if (d.ego_s - s > r_max + kBehindSlack || !spawn(s)) break;
      farthest_behind = s;
    }
  }
}

void SumoTraffic::DensityOpposite() {
  Density& d = density_;
  if (!opposite_on_ || !d.ego_on_chain) return;
  const double s = d.ego_s + kOppositeSource;
  const auto after = std::upper_bound(d.chain_start.begin(), d.chain_start.end(), s);
  if (after == d.chain_start.begin()) return;
  const std::size_t j = static_cast<std::size_t>(after - d.chain_start.begin()) - 1;
  const auto opposite = d.opposite.find(d.chain[j]);
  if (opposite == d.opposite.end()) return;
  const std::string& edge = opposite->second;
  // Its cars enter the ego's junction: they wait while a car there is starved (kEntryPatience).
  const auto end = d.junction_of.find(edge);
  if (end != d.junction_of.end() && !d.junction.empty() && end->second == d.junction) {
    const std::string starved = StarvedEntry();
    if (!starved.empty() && starved != edge) return;
  }
  const double along = s - d.chain_start[j];
  const int lanes = libsumo::Edge::getLaneNumber(edge);
  for (int lane = 0; lane < lanes; ++lane) {
    const std::string lane_id = LaneOf(edge, lane);
    if (!AllowsPassenger(lane_id) || closed_lanes_.count(lane_id) != 0) continue;
    const double length = libsumo::Lane::getLength(lane_id);
    if (along > length) continue;  // the source point is in the junction
    const double pos = std::clamp(length - along, 1.0, std::max(1.0, length - 1.0));
    const Pose2 spot = LanePose(edge, lane, pos);
    const Vec2 point = spot.position;
    bool near = false;
    for (const auto& [id, driven] : driven_) {
      if (driven.role == Role::kOpposite && Distance(driven.position, point) < kOppositeGap) {
        near = true;
        break;
      }
    }
    if (near || !SpawnClear(spot, false)) continue;
    SpawnDensityCar(edge, lane, pos, Role::kOpposite, RandomRoute(edge));
  }
}

void SumoTraffic::DensityJunction() {
  Density& d = density_;
  if (d.ego_edge.empty()) return;
  const bool in_junction = d.ego_internal;
  const auto next = d.junction_of.find(d.ego_edge);
  const std::string junction = next != d.junction_of.end() ? next->second : std::string();
  if (!in_junction && !d.junction.empty() && d.junction != junction) {
    // Past the junction: its sources stop, their cars become ordinary traffic.
    for (auto& [id, driven] : driven_) {
      if (driven.role == Role::kJunction) driven.role = Role::kFree;
    }
    d.entries.clear();
    d.junction.clear();
  }
  if (!in_junction && !junction.empty() && d.junction != junction) {
    const auto incoming = d.incoming.find(junction);
    const double to_end = libsumo::Lane::getLength(d.ego_lane) - d.ego_lane_pos;
    const double detection = kJunctionDetectionBase + kJunctionDetectionPerSpeed * d.ego_speed;
    if (incoming != d.incoming.end() &&
        static_cast<int>(incoming->second.size()) >= kJunctionMinIncoming && to_end < detection) {
      d.junction = junction;
      d.entries.clear();
      for (const std::string& edge : incoming->second) {
        if (edge == d.ego_edge) continue;
        const int lanes = libsumo::Edge::getLaneNumber(edge);
        for (int lane = 0; lane < lanes; ++lane) {
          const std::string lane_id = LaneOf(edge, lane);
          if (!AllowsPassenger(lane_id)) continue;
          const double length = libsumo::Lane::getLength(lane_id);
          if (length < kEntryMinLength) continue;
          EntrySource source;
          source.edge = edge;
          source.lane_index = lane;
          source.pos = std::max(1.0, length - kEntryUpstream);
          source.spot = LanePose(edge, lane, source.pos);
          source.active = random_.Uniform(0.0, 1.0) < kEntryProbability;
          d.entries.push_back(source);
        }
      }
    }
  }
  if (!spawning_) return;
  const std::string starved = StarvedEntry();
  for (std::size_t k = 0; k < d.entries.size(); ++k) {
    EntrySource& source = d.entries[k];
    const std::string lane_id = LaneOf(source.edge, source.lane_index);
    if (!source.active || closed_lanes_.count(lane_id) != 0) continue;
    if (!starved.empty() && source.edge != starved) continue;
    int alive = 0;
    for (const auto& [id, driven] : driven_) {
      alive += driven.role == Role::kJunction && driven.source == static_cast<int>(k) ? 1 : 0;
    }
    if (alive >= kEntryMaxAlive) continue;
    const auto last = driven_.find(source.last);
    if (last != driven_.end() &&
        (!last->second.seen ||
         (last->second.lane == lane_id && last->second.lane_pos - source.pos < kEntrySpawnGap)))
      continue;
    if (!SpawnClear(source.spot, true)) continue;
    const ActorId id = SpawnDensityCar(source.edge, source.lane_index, source.pos, Role::kJunction,
                                       RandomRoute(source.edge));
    if (id.is_null()) continue;
    driven_[id].source = static_cast<int>(k);
    source.last = id;
  }
}

std::string SumoTraffic::StarvedEntry() const {
  const Density& d = density_;
  if (d.junction.empty()) return {};
  const auto incoming = d.incoming.find(d.junction);
  if (incoming == d.incoming.end()) return {};
  const auto waiting_at_entry = [&](const std::string& sumo_id, const std::string& lane,
                                    double lane_pos) {
    if (lane.empty() || IsInternal(lane)) return false;
    const std::string edge = lane.substr(0, lane.rfind('_'));
    if (std::find(incoming->second.begin(), incoming->second.end(), edge) ==
        incoming->second.end()) {
      return false;
    }
    if (libsumo::Lane::getLength(lane) - lane_pos > kEntryStopZone) return false;
    if (libsumo::Vehicle::getWaitingTime(sumo_id) < kEntryPatience) return false;
    // Waiting for a light is no starving: the light gives it its turn.
    for (const libsumo::TraCINextTLSData& light : libsumo::Vehicle::getNextTLS(sumo_id)) {
      if (light.dist < kEntryStopZone) return false;
    }
    return true;
  };
  for (const auto& [id, driven] : driven_) {
    if (driven.kind != ActorKind::kVehicle || !driven.seen) continue;
    if (waiting_at_entry(driven.sumo_id, driven.lane, driven.lane_pos)) {
      return driven.lane.substr(0, driven.lane.rfind('_'));
    }
  }
  if (waiting_at_entry(kEgoId, d.ego_lane, d.ego_lane_pos)) return d.ego_edge;
  return {};
}

double SumoTraffic::EgoTargetSpeed() {
  Density& d = density_;
  double limit = kSpeedCap;
  if (!d.ego_lane.empty()) {
    auto it = d.lane_speed.find(d.ego_lane);
    if (it == d.lane_speed.end()) {
      it = d.lane_speed.emplace(d.ego_lane, libsumo::Lane::getMaxSpeed(d.ego_lane)).first;
    }
    limit = std::min(limit, it->second);
  }
  if (max_speed_ > 0.0) limit = std::min(limit, max_speed_);
  return limit;
}

void SumoTraffic::DensitySpeeds() {
  const Density& d = density_;
  const double r_min = kRadiusMinBase + kRadiusPerSpeed * d.ego_speed + exit_space_;
  const double r_max = kRadiusMaxBase + kRadiusPerSpeed * d.ego_speed + exit_space_;
  const double target = EgoTargetSpeed();
  for (auto& [id, driven] : driven_) {
    if (driven.role == Role::kRandom || !driven.seen || held_.count(id) != 0) continue;
    double speed = -1.0;  // SUMO's own car following
    if (driven.role == Role::kRoad) {
      const double ds = driven.s - d.ego_s;
      // Approaching a junction BackgroundActivity hands the road's cars to its junction mode,
      // which does not hold them for the ego: one held past the junction would fill its exit,
      // so that the cars between it and the ego can never leave and the ego never comes.
      const bool junction_mode = !d.junction.empty();
      if (ds > r_max && !junction_mode) {
        speed = 0.0;  // wait for the ego
      } else if (ds > r_min && !junction_mode) {
        speed = target * (r_max - ds) / (r_max - r_min);
      } else if (ds > 0.0) {
        speed = target;
      } else {
        // Behind: up to 200 % to catch up, then the ego's pace (in the other lanes too, so
        // that they stay behind it).
        const double catch_up =
            std::clamp((-ds - kCatchUpStart) / (kCatchUpFull - kCatchUpStart), 0.0, 1.0);
        speed = d.ego_speed + (kCatchUpFactor * target - d.ego_speed) * catch_up;
      }
    }
    if (std::abs(speed - driven.set_speed) < 0.1) continue;
    // setSpeed keeps SUMO's safe-speed checks: a car still brakes for whatever is ahead.
    libsumo::Vehicle::setSpeed(driven.sumo_id, speed);
    driven.set_speed = speed;
  }
}

void SumoTraffic::LeaveSpaceAhead(double space) {
  if (density_on_ && density_.ego_on_chain) {
    // The front bumper of a car spawned ahead is its chain metre; keep its rear `space` clear.
    density_.front_floor = density_.ego_s + space + kCarLength;
  }
}

void SumoTraffic::BlockSpawns(Vec2 centre, double radius, bool entries_only, bool blocked) {
  std::vector<Zone>& zones = density_.zones;
  zones.erase(std::remove_if(zones.begin(), zones.end(),
                             [&](const Zone& zone) {
                               return zone.entries_only == entries_only &&
                                      Distance(zone.centre, centre) < 1e-6 &&
                                      std::abs(zone.radius - radius) < 1e-6;
                             }),
              zones.end());
  if (blocked) zones.push_back(Zone{centre, radius, entries_only});
}

SumoTraffic::Role SumoTraffic::RoleOf(ActorId id) const {
  const auto it = driven_.find(id);
  return it == driven_.end() ? Role::kRandom : it->second.role;
}

// ---------------------------------------------------------------------------------------------
// Pedestrians

void SumoTraffic::StartPedestrians() {
  std::vector<std::string> all = libsumo::Edge::getIDList();
  std::sort(all.begin(), all.end());
  for (const std::string& edge : all) {
    if (edge.empty() || IsInternal(edge)) continue;
    const int lanes = libsumo::Edge::getLaneNumber(edge);
    for (int i = 0; i < lanes; ++i) {
      const std::string lane = LaneOf(edge, i);
      const std::vector<std::string> allowed = libsumo::Lane::getAllowed(lane);
      if (allowed.size() != 1 || allowed.front() != "pedestrian") continue;
      const libsumo::TraCIPositionVector shape = libsumo::Lane::getShape(lane);
      if (shape.value.empty()) continue;
      sidewalk_edges_.push_back(edge);
      sidewalk_middle_[edge] = (ToVec(shape.value.front()) + ToVec(shape.value.back())) * 0.5;
      break;
    }
  }
  StepPedestrians();
}

void SumoTraffic::StepPedestrians() {
  if (step_count_ % kPedestrianUpdateSteps != 0 || sidewalk_edges_.empty()) return;
  const Vec2 ego = ego_.pose.position;
  std::vector<std::string> alive_list = libsumo::Person::getIDList();
  const std::set<std::string> alive(alive_list.begin(), alive_list.end());
  for (auto it = our_persons_.begin(); it != our_persons_.end();) {
    if (alive.count(*it) == 0) {
      // Arrived, or not departed yet (added this second): keep the latter.
      if (step_count_ > 0) {
        it = our_persons_.erase(it);
        continue;
      }
    } else if (Distance(ToVec(libsumo::Person::getPosition(*it)), ego) > kPedestrianFar) {
      libsumo::Person::remove(*it);
      it = our_persons_.erase(it);
      continue;
    }
    ++it;
  }
  std::vector<std::string> near;
  for (const std::string& edge : sidewalk_edges_) {
    if (Distance(sidewalk_middle_.at(edge), ego) < kPedestrianSpawnRadius) near.push_back(edge);
  }
  if (near.size() < 2) return;
  const auto last = static_cast<std::int64_t>(near.size()) - 1;
  for (int attempt = 0; static_cast<int>(our_persons_.size()) < pedestrian_target_ &&
                        attempt < 2 * pedestrian_target_;
       ++attempt) {
    const std::string& from = near[static_cast<std::size_t>(random_.UniformInt(0, last))];
    const std::string& to = near[static_cast<std::size_t>(random_.UniformInt(0, last))];
    if (from == to) continue;
    const double from_length = libsumo::Lane::getLength(LaneOf(from, 0));
    const double to_length = libsumo::Lane::getLength(LaneOf(to, 0));
    const double depart = random_.Uniform(0.0, from_length);
    const double arrive = random_.Uniform(0.0, to_length);
    std::vector<std::string> walk;
    try {
      for (const libsumo::TraCIStage& stage : libsumo::Simulation::findIntermodalRoute(
               from, to, "", -1.0, 0, -1.0, -1.0, depart, arrive, 0.0, kPedestrianType)) {
        if (!stage.edges.empty()) {
          walk = stage.edges;
          break;
        }
      }
    } catch (const libsumo::TraCIException&) {
      continue;
    }
    if (walk.empty() || walk.front() != from) continue;
    const std::string id = "lb_ped_" + std::to_string(next_sumo_index_++);
    try {
      libsumo::Person::add(id, from, depart, libsumo::DEPARTFLAG_NOW, kPedestrianType);
      libsumo::Person::appendWalkingStage(id, walk, arrive);
    } catch (const libsumo::TraCIException&) {
      continue;
    }
    our_persons_.insert(id);
  }
}

}  // namespace loopbench::sim
