// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// DOS's route and event files (leaderboard 1.0 format) as a suite of DOS_01..DOS_04 scenarios
// on an imported CARLA Town05 (catalogue 3.2 to 3.6).
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "loopbench/common/error.h"
#include "loopbench/common/random.h"
#include "loopbench/routes/road_network.h"
#include "loopbench/routes/route_file.h"
#include "loopbench/routes/route_planner.h"
#include "loopbench/scenarios/route_import.h"
#include "loopbench/scenarios/scenario_file.h"

#include "route_import_internal.h"

namespace loopbench::scenarios {

namespace {

constexpr double kDegrees = std::numbers::pi / 180.0;
// DOS's route <-> event matching (leaderboard 1.0 route_parser.py).
constexpr double kTriggerThreshold = 2.0;        // m
constexpr double kTriggerAngleThreshold = 10.0;  // deg
constexpr double kDos01WalkerS = 19.25;          // m from T (catalogue 3.3)
constexpr double kDos02WalkerS = 42.5;           // m from T (catalogue 3.4)
constexpr double kDos03CarGap = 15.0;            // m behind the truck (3.5)
constexpr double kDos04FirstTruckS = 12.0;       // m from T (catalogue 3.6)
constexpr double kDos04TruckSpacing = 7.5;       // m, centre to centre
constexpr int kDos04MaxTrucks = 4;               // the template's column
constexpr double kDos04JunctionMargin = 6.0;     // m of lane a truck needs before it
constexpr double kDos04BrakeDistance = 7.0;      // m before the runner's line (3.6)

/// A pose of the event JSON (CARLA frame, yaw in degrees clockwise) in the net frame.
struct EventPose {
  Vec2 position;
  double heading{0.0};  ///< rad, net frame (counter-clockwise).
};

struct Event {
  std::string type;
  int index{0};
  EventPose trigger;
  std::vector<EventPose> front, left;  ///< other_actors
};

/// The dense route with arc lengths.
struct Route {
  DenseRoute dense;
  std::vector<double> s;

  explicit Route(DenseRoute route) : dense(std::move(route)) {
    double total = 0.0;
    for (std::size_t i = 0; i < dense.points.size(); ++i) {
      if (i > 0)
        total += Distance(dense.points[i - 1].pose.position, dense.points[i].pose.position);
      s.push_back(total);
    }
  }
  /// The point at arc length `at` (clamped to the ends).
  Pose2 At(double at) const {
    for (std::size_t i = 1; i < s.size(); ++i) {
      if (s[i] >= at) {
        const double f = s[i] > s[i - 1] ? (at - s[i - 1]) / (s[i] - s[i - 1]) : 0.0;
        const Vec2 a = dense.points[i - 1].pose.position, b = dense.points[i].pose.position;
        return {a + (b - a) * std::max(0.0, f), dense.points[i].pose.heading};
      }
    }
    return dense.points.back().pose;
  }
};

double Number(const std::filesystem::path& file, const YAML::Node& node, const char* what) {
  try {
    if (node && node.IsScalar()) return node.as<double>();
  } catch (const YAML::Exception&) {
  }
  throw InputError(file.string(),
                   "line " + std::to_string(node.Mark().line + 1) + ": " + std::string(what),
                   "missing or not a number");
}

EventPose ReadPose(const std::filesystem::path& file, const YAML::Node& node, Vec2 offset) {
  const Vec2 carla{Number(file, node["x"], "x"), Number(file, node["y"], "y")};
  return {routes::CarlaToNet(carla, offset),
          WrapAngle(-Number(file, node["yaw"], "yaw") * kDegrees)};
}

/// Every event of a DOS event JSON (JSON is YAML), in file order, for `town`.
std::vector<Event> ReadEvents(const std::filesystem::path& file, const std::string& town,
                              Vec2 offset) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& error) {
    throw InputError(file.string(), "", std::string("not a DOS event file: ") + error.what());
  }
  std::vector<Event> events;
  const YAML::Node scenarios = root["available_scenarios"];
  if (!scenarios || !scenarios.IsSequence()) {
    throw InputError(file.string(), "available_scenarios", "missing (not a DOS event file)");
  }
  for (const auto& by_town : scenarios) {
    const YAML::Node list = by_town[town];
    if (!list) continue;
    for (const auto& group : list) {
      const std::string type = group["scenario_type"] ? group["scenario_type"].Scalar() : "";
      int index = 0;
      for (const auto& configuration : group["available_event_configurations"]) {
        Event event;
        event.type = type;
        event.index = index++;
        event.trigger = ReadPose(file, configuration["transform"], offset);
        if (const YAML::Node others = configuration["other_actors"]) {
          for (const auto& p : others["front"]) event.front.push_back(ReadPose(file, p, offset));
          for (const auto& p : others["left"]) event.left.push_back(ReadPose(file, p, offset));
        }
        events.push_back(std::move(event));
      }
    }
  }
  return events;
}

/// Arc length of the route point nearest to the trigger among those within 2 m and 10 degrees
/// of it, if any.
std::optional<double> MatchTrigger(const Route& route, const EventPose& trigger) {
  std::optional<double> s;
  double best = kTriggerThreshold;
  for (std::size_t i = 0; i < route.dense.points.size(); ++i) {
    const Pose2& p = route.dense.points[i].pose;
    const double distance = Distance(p.position, trigger.position);
    if (distance < best &&
        std::abs(WrapAngle(p.heading - trigger.heading)) < kTriggerAngleThreshold * kDegrees) {
      best = distance;
      s = route.s[i];
    }
  }
  return s;
}

/// The driving lane the route point is on (the one best aligned with it), -1 when none.
int LaneAt(const routes::RoadNetwork& net, const Pose2& pose) {
  int best = -1;
  double best_difference = 1e300;
  for (const auto& position : net.LanesWithin(pose, 1.0)) {
    if (net.lanes()[position.lane].internal) continue;
    if (std::abs(position.heading_difference) < best_difference) {
      best_difference = std::abs(position.heading_difference);
      best = position.lane;
    }
  }
  return best;
}

/// Distance from `pose` to the centre line of `lane`.
double DistanceToLane(const routes::RoadNetwork& net, const Pose2& pose, int lane) {
  const routes::LaneType type = net.lanes()[lane].type;
  for (const auto& position : net.LanesWithin(pose, 30.0, type)) {
    if (position.lane == lane) return position.distance;
  }
  return std::nan("");
}

std::string Format(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", value);
  return text;
}

/// Leaves the named actors out of `scenario`, with the behaviours that act on them alone.
void DropActors(const std::set<std::string>& names, Scenario* scenario) {
  std::erase_if(scenario->actors,
                [&](const ActorDecl& actor) { return names.contains(actor.name); });
  const auto prune = [&](auto& self, Behaviour& node) -> bool {  // true: drop the node
    if (!node.actors.empty()) {
      std::erase_if(node.actors, [&](const std::string& actor) { return names.contains(actor); });
      if (node.actors.empty()) return true;
    }
    if (node.children.empty()) return false;
    std::vector<Behaviour> kept;
    for (Behaviour& child : node.children) {
      if (!self(self, child)) kept.push_back(std::move(child));
    }
    node.children = std::move(kept);
    return node.children.empty();
  };
  prune(prune, scenario->behaviour);
}

/// The type's parameters that follow from the event and the map (catalogue 3.3 to 3.6).
/// Returns why they cannot be computed, empty when they were.
std::string DosParameters(const Event& event, const routes::RoadNetwork& net, const Route& route,
                          double trigger_s, ParameterOverrides* overrides, int* trucks) {
  auto& o = *overrides;
  if (event.type == "DOS_01") {
    // D: ego-lane centre at P to the sidewalk centre right of the truck lane; n: lane hops.
    const Pose2 p = route.At(trigger_s + kDos01WalkerS);
    const int ego = LaneAt(net, p);
    const int truck = ego >= 0 ? net.RightLane(ego) : -1;
    if (truck < 0) return "DOS_01: no lane right of the ego lane at the walker's s";
    int lane = truck;
    int hops = 0;
    while (lane >= 0 && net.lanes()[lane].type != routes::LaneType::kSidewalk) {
      lane = net.RightLane(lane);
      ++hops;
    }
    double d = 0.0;
    if (lane >= 0) {
      d = DistanceToLane(net, p, lane);
    } else {
      // DOS: 1.0 w right of the truck lane when there is no sidewalk.
      d = DistanceToLane(net, p, truck) + net.lanes()[truck].width;
      hops = 1;
    }
    if (!std::isfinite(d)) return "DOS_01: cannot measure the walker's crossing distance";
    o["crossing_distance"] = Format(d);
    o["lane_hops"] = std::to_string(hops);
  } else if (event.type == "DOS_02") {
    const Pose2 p = route.At(trigger_s + kDos02WalkerS);
    const int ego = LaneAt(net, p);
    const int right = ego >= 0 ? net.RightLane(ego) : -1;
    if (right < 0) return "DOS_02: no lane right of the ego lane at the walkers' s";
    o["crossing_distance"] = Format(1.75 * net.lanes()[right].width);
  } else if (event.type == "DOS_03") {
    if (event.front.empty() || event.left.empty()) return "DOS_03: the event lacks front/left";
    const EventPose& truck = event.front.front();
    const EventPose& target = event.left.front();
    // The car: 15 m behind the truck in the lane right of it; C: the ego's route point inside
    // the junction nearest to the car's start.
    const int truck_lane = LaneAt(net, {truck.position, truck.heading});
    const double width = truck_lane >= 0 ? net.lanes()[truck_lane].width : 3.5;
    const Vec2 right{std::sin(truck.heading), -std::cos(truck.heading)};
    const Vec2 car = truck.position - UnitVector(truck.heading) * kDos03CarGap + right * width;
    double best = 1e300;
    std::optional<Vec2> conflict;
    for (const bool junction_only : {true, false}) {
      for (std::size_t i = 0; i < route.dense.points.size(); ++i) {
        if (route.s[i] < trigger_s) continue;
        if (junction_only && !route.dense.points[i].in_junction) continue;
        const double d = Distance(route.dense.points[i].pose.position, car);
        if (d < best) {
          best = d;
          conflict = route.dense.points[i].pose.position;
        }
      }
      if (conflict) break;
    }
    if (!conflict) return "DOS_03: the route has no point after the trigger";
    o["truck_x"] = Format(truck.position.x);
    o["truck_y"] = Format(truck.position.y);
    o["target_x"] = Format(target.position.x);
    o["target_y"] = Format(target.position.y);
    o["conflict_x"] = Format(conflict->x);
    o["conflict_y"] = Format(conflict->y);
  } else if (event.type == "DOS_04") {
    if (event.left.empty()) return "DOS_04: the event lacks left (the runner's start)";
    const EventPose& runner = event.left.front();
    // C: where the ego's route crosses the runner's line.
    const Vec2 u = UnitVector(runner.heading);
    const auto side = [&](Vec2 p) { return Cross(u, p - runner.position); };
    std::optional<Vec2> conflict;
    double conflict_s = 0.0;
    for (std::size_t i = 1; i < route.dense.points.size() && !conflict; ++i) {
      if (route.s[i] < trigger_s) continue;
      const Vec2 a = route.dense.points[i - 1].pose.position,
                 b = route.dense.points[i].pose.position;
      const double sa = side(a), sb = side(b);
      if ((sa <= 0.0) != (sb <= 0.0)) {
        const double f = sa / (sa - sb);
        conflict = a + (b - a) * f;
        conflict_s = route.s[i - 1] + f * (route.s[i] - route.s[i - 1]);
      }
    }
    if (!conflict) return "DOS_04: the route never crosses the red-light runner's line";
    o["runner_x"] = Format(runner.position.x);
    o["runner_y"] = Format(runner.position.y);
    o["conflict_x"] = Format(conflict->x);
    o["conflict_y"] = Format(conflict->y);
    // DOS adds trucks while 6 m of lane remain before the junction, so a short approach has
    // a shorter column; here also only as many as can still brake 7 m before the runner's line.
    double junction_s = conflict_s;
    for (std::size_t i = 0; i < route.dense.points.size(); ++i) {
      if (route.s[i] > trigger_s && route.dense.points[i].in_junction) {
        junction_s = std::min(junction_s, route.s[i]);
        break;
      }
    }
    const auto front_s = [](int n) { return kDos04FirstTruckS + (n - 1) * kDos04TruckSpacing; };
    int n = kDos04MaxTrucks;
    while (n > 1 && (trigger_s + front_s(n) > junction_s - kDos04JunctionMargin ||
                     conflict_s - kDos04BrakeDistance - (trigger_s + front_s(n)) <= 0.0)) {
      --n;
    }
    // The column brakes when its front truck is 7 m from the runner's line.
    const double drive = conflict_s - kDos04BrakeDistance - (trigger_s + front_s(n));
    if (drive <= 0.0) {
      return "DOS_04: the runner's line is " + Format(conflict_s - trigger_s) +
             " m after T, too close for even one truck (at " + Format(kDos04FirstTruckS) +
             " m, braking 7 m before the line)";
    }
    o["truck_drive"] = Format(drive);
    *trucks = n;
  } else {
    return "unknown DOS type '" + event.type + "' (DOS_01 .. DOS_04)";
  }
  return "";
}

}  // namespace

Suite LoadDosRoutes(const std::vector<DosFiles>& files, const RouteImportOptions& options) {
  Suite suite;
  suite.name = options.name;
  suite.seed = options.seed;
  if (!files.empty()) suite.file = files.front().routes;
  std::map<std::string, CarlaTown> towns;
  std::map<std::filesystem::path, std::shared_ptr<const routes::RoadNetwork>> networks;
  std::set<std::string> ids;
  for (const DosFiles& pair : files) {
    const std::vector<routes::RouteSpec> specs = routes::LoadRouteFile(pair.routes);
    std::map<std::string, std::vector<Event>> events;  // by town
    for (const routes::RouteSpec& spec : specs) {
      EpisodeSpec episode;
      episode.criteria_profile = options.criteria_profile;
      episode.index = static_cast<int>(suite.episodes.size());
      episode.town_name = spec.town;
      episode.source = pair.routes.string() + ": route id=\"" + spec.id + "\"";
      episode.background_vehicles = options.background_vehicles;
      const auto finish = [&](const std::string& type) {
        episode.route_id = (type.empty() ? pair.routes.stem().string() : type) + "_" + spec.id;
        if (!ids.insert(episode.route_id).second) {
          throw InputError(pair.routes.string(), "route id=\"" + spec.id + "\"",
                           "duplicate route id " + episode.route_id);
        }
        episode.seed = MixSeed(options.seed, episode.route_id);
        suite.episodes.push_back(std::move(episode));
      };

      if (!towns.contains(spec.town)) towns[spec.town] = FindCarlaTown(options.towns, spec.town);
      const CarlaTown& town = towns[spec.town];
      if (!events.contains(spec.town)) {
        events[spec.town] = ReadEvents(pair.events, spec.town, town.net_offset);
      }
      const std::vector<Event>& candidates = events[spec.town];
      const std::string file_type = candidates.empty() ? "" : candidates.front().type;
      if (!town.missing.empty()) {
        episode.refused = town.missing;
        // No net, so no transform: the record keeps the file's keypoints, y flipped.
        for (const Vec2 p : spec.keypoints) episode.keypoints.push_back(routes::CarlaToNet(p, {}));
        finish(file_type);
        continue;
      }
      episode.town = town.net;
      for (const Vec2 p : spec.keypoints) {
        episode.keypoints.push_back(spec.carla_frame ? routes::CarlaToNet(p, town.net_offset) : p);
      }
      auto& network = networks[town.net];
      if (!network) {
        network = std::make_shared<const routes::RoadNetwork>(routes::RoadNetwork::Load(town.net));
      }
      std::optional<Route> route;
      try {
        route.emplace(routes::PlanRoute(*network, episode.keypoints, episode.source));
      } catch (const InputError& error) {
        episode.refused = error.what();
        finish(file_type);
        continue;
      }
      // The first event whose trigger lies on the route (DOS's matching).
      const Event* event = nullptr;
      double trigger_s = 0.0;
      for (const Event& candidate : candidates) {
        if (const auto s = MatchTrigger(*route, candidate.trigger)) {
          event = &candidate;
          trigger_s = *s;
          break;
        }
      }
      if (!event) {
        episode.refused = "no event of " + pair.events.string() +
                          " has its trigger within 2 m and 10 degrees of the route";
        finish(file_type);
        continue;
      }
      const std::string note = "DOS " + pair.routes.filename().string() + " route " + spec.id +
                               ", event " + std::to_string(event->index) + " of " +
                               pair.events.filename().string() + ". ";
      ParameterOverrides overrides;
      int trucks = kDos04MaxTrucks;
      const std::string problem =
          DosParameters(*event, *network, *route, trigger_s, &overrides, &trucks);
      if (!problem.empty()) {
        episode.refused = problem + " (event " + std::to_string(event->index) + ")";
        // Only names the type and event in the record; a refused route's scenario never runs.
        auto named = std::make_shared<Scenario>();
        named->name = event->type + "_" + spec.id;
        named->type = event->type;
        named->description = note;
        episode.scenario = std::move(named);
        finish(event->type);
        continue;
      }
      std::vector<Diagnostic> diagnostics;
      std::filesystem::path type_file;
      try {
        type_file = ScenarioTypeFile(event->type);
      } catch (const InputError& error) {
        episode.refused = error.what();
        finish(event->type);
        continue;
      }
      auto scenario =
          std::make_shared<Scenario>(ParseScenarioFile(type_file, &diagnostics, overrides));
      scenario->name = event->type + "_" + spec.id;
      scenario->type = event->type;
      scenario->town = town.net.string();
      scenario->keypoints = episode.keypoints;
      scenario->trigger =
          internal::AbsolutePlacement(event->trigger.position, {pair.events.string(), 0, 0});
      scenario->description = note + scenario->description;
      if (event->type == "DOS_04" && trucks < kDos04MaxTrucks) {
        // truck1 is the column's rear: drop the front ones that do not fit.
        std::set<std::string> dropped;
        for (int k = trucks + 1; k <= kDos04MaxTrucks; ++k)
          dropped.insert("truck" + std::to_string(k));
        DropActors(dropped, scenario.get());
        scenario->description += " " + std::to_string(trucks) + " trucks (short approach).";
      }
      for (const Diagnostic& diagnostic : diagnostics) {
        if (!episode.refused.empty()) episode.refused += "; ";
        episode.refused += diagnostic.ToString();
      }
      episode.scenario = std::move(scenario);
      finish(event->type);
    }
  }
  return suite;
}

}  // namespace loopbench::scenarios
