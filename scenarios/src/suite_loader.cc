// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include <cmath>
#include <numbers>
#include <set>

#include <yaml-cpp/yaml.h>

#include "loopbench/common/error.h"
#include "loopbench/common/random.h"
#include "loopbench/routes/towns.h"
#include "loopbench/scenarios/scenario_file.h"
#include "loopbench/scenarios/suite.h"

#include "route_import_internal.h"

namespace loopbench::scenarios {

namespace {

/// Reads one YAML file with positions for every message.
class YamlReader {
 public:
  explicit YamlReader(std::filesystem::path file) : file_(std::move(file)) {}

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& reason) const {
    const YAML::Mark mark = node.Mark();
    std::string place;
    if (mark.line >= 0)
      place = "line " + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
    throw InputError(file_.string(), place, reason);
  }

  /// Every key of `map` must be one of `allowed`.
  void RequireKeys(const YAML::Node& map, const std::set<std::string>& allowed,
                   const std::string& what) const {
    if (!map.IsMap()) Fail(map, what + " must be a mapping");
    for (const auto& entry : map) {
      const auto key = entry.first.as<std::string>();
      if (!allowed.contains(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        Fail(entry.first, "unknown key '" + key + "' in " + what + " (allowed: " + list + ")");
      }
    }
  }

  const YAML::Node Required(const YAML::Node& map, const std::string& key,
                            const std::string& what) const {
    const YAML::Node node = map[key];
    if (!node) Fail(map, what + " is missing the key '" + key + "'");
    return node;
  }

  double Number(const YAML::Node& node, const std::string& what) const {
    try {
      const double value = node.as<double>();
      if (!std::isfinite(value)) Fail(node, what + " must be finite");
      return value;
    } catch (const YAML::Exception&) {
      Fail(node, what + " must be a number");
    }
  }

  std::string String(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) Fail(node, what + " must be a string");
    return node.as<std::string>();
  }

  std::vector<double> NumberList(const YAML::Node& node, size_t size,
                                 const std::string& what) const {
    if (!node.IsSequence() || node.size() != size) {
      Fail(node, what + " must be a list of " + std::to_string(size) + " numbers");
    }
    std::vector<double> values;
    for (const auto& item : node) values.push_back(Number(item, what));
    return values;
  }

  std::string Position(const YAML::Node& node) const {
    return file_.string() + ":" + std::to_string(node.Mark().line + 1);
  }

 private:
  std::filesystem::path file_;
};

ActorKind ParseKind(const YamlReader& reader, const YAML::Node& node) {
  const std::string kind = reader.String(node, "actor kind");
  if (kind == "vehicle") return ActorKind::kVehicle;
  if (kind == "pedestrian") return ActorKind::kPedestrian;
  if (kind == "static") return ActorKind::kStatic;
  reader.Fail(node, "unknown actor kind '" + kind + "' (vehicle, pedestrian, static)");
}

ScriptedActorSpec ParseActor(const YamlReader& reader, const YAML::Node& node) {
  reader.RequireKeys(node, {"kind", "pose", "size", "speed", "trigger_distance"}, "an actor");
  ScriptedActorSpec actor;
  actor.kind = ParseKind(reader, reader.Required(node, "kind", "an actor"));
  const auto pose = reader.NumberList(reader.Required(node, "pose", "an actor"), 3,
                                      "actor pose [x, y, heading_deg]");
  actor.pose = {{pose[0], pose[1]}, pose[2] * std::numbers::pi / 180.0};
  if (node["size"]) {
    const auto size = reader.NumberList(node["size"], 2, "actor size [length, width]");
    if (size[0] <= 0.0 || size[1] <= 0.0) reader.Fail(node["size"], "actor size must be positive");
    actor.length = size[0];
    actor.width = size[1];
  }
  if (node["speed"]) actor.speed = reader.Number(node["speed"], "actor speed");
  if (node["trigger_distance"]) {
    actor.trigger_distance = reader.Number(node["trigger_distance"], "actor trigger_distance");
  }
  if (actor.speed < 0.0) reader.Fail(node["speed"], "actor speed must not be negative");
  return actor;
}

/// A route given by a scenario file (`scenario: path`, relative to the suite file).
EpisodeSpec ParseScenarioRoute(const YamlReader& reader, const YAML::Node& node, const Suite& suite,
                               int background_vehicles) {
  reader.RequireKeys(node, {"scenario", "background_vehicles"}, "a route");
  EpisodeSpec episode;
  episode.source = reader.Position(node);
  const std::string path = reader.String(node["scenario"], "route scenario");
  const std::filesystem::path file = suite.file.parent_path() / path;
  std::vector<Diagnostic> diagnostics;
  auto scenario = std::make_shared<Scenario>(ParseScenarioFile(file, &diagnostics));
  episode.route_id =
      scenario->name.empty() ? std::filesystem::path(path).stem().string() : scenario->name;
  episode.town_name = scenario->town;
  episode.keypoints = scenario->keypoints;
  episode.weather = scenario->weather;
  episode.background_vehicles =
      scenario->background_vehicles >= 0 ? scenario->background_vehicles : background_vehicles;
  if (node["background_vehicles"]) {
    episode.background_vehicles =
        static_cast<int>(reader.Number(node["background_vehicles"], "background_vehicles"));
  }
  if (diagnostics.empty()) {
    if (scenario->town.empty() || scenario->keypoints.size() < 2) {
      // Named, not a braced temporary: GCC 12 at -O3 warns falsely (-Wmaybe-uninitialized).
      Diagnostic missing;
      missing.where.file = file.string();
      missing.message = "a route's scenario needs a town and keypoints";
      diagnostics.push_back(std::move(missing));
    } else {
      try {
        const std::filesystem::path relative = file.parent_path() / scenario->town;
        episode.town = routes::ResolveTown(
            std::filesystem::is_regular_file(relative) ? relative.string() : scenario->town);
      } catch (const InputError& error) {
        diagnostics.push_back({scenario->key_marks["town"], error.reason()});
      }
    }
  }
  for (const Diagnostic& diagnostic : diagnostics) {
    // Piecewise: GCC 12 at -O3 warns falsely (-Wrestrict) on "..." + std::string.
    if (!episode.refused.empty()) episode.refused += '\n';
    episode.refused += diagnostic.ToString();
  }
  episode.scenario = std::move(scenario);
  episode.seed = MixSeed(suite.seed, episode.route_id);
  return episode;
}

EpisodeSpec ParseRoute(const YamlReader& reader, const YAML::Node& node, const Suite& suite,
                       const std::filesystem::path& town, const std::string& town_name,
                       int background_vehicles) {
  if (node.IsMap() && node["scenario"]) {
    return ParseScenarioRoute(reader, node, suite, background_vehicles);
  }
  if (town_name.empty())
    reader.Fail(node, "a route without a scenario file needs the suite's town");
  reader.RequireKeys(node, {"id", "keypoints", "actors", "background_vehicles"}, "a route");
  EpisodeSpec episode;
  episode.route_id = reader.String(reader.Required(node, "id", "a route"), "route id");
  episode.town = town;
  episode.town_name = town_name;
  episode.source = reader.Position(node);
  const YAML::Node keypoints = reader.Required(node, "keypoints", "route " + episode.route_id);
  if (!keypoints.IsSequence() || keypoints.size() < 2) {
    reader.Fail(keypoints, "route " + episode.route_id + " needs at least two keypoints");
  }
  for (const auto& keypoint : keypoints) {
    const auto xy = reader.NumberList(keypoint, 2, "a keypoint [x, y]");
    episode.keypoints.push_back({xy[0], xy[1]});
  }
  if (node["actors"]) {
    if (!node["actors"].IsSequence()) reader.Fail(node["actors"], "actors must be a list");
    for (const auto& actor : node["actors"]) episode.actors.push_back(ParseActor(reader, actor));
  }
  episode.background_vehicles = background_vehicles;
  if (node["background_vehicles"]) {
    episode.background_vehicles =
        static_cast<int>(reader.Number(node["background_vehicles"], "background_vehicles"));
  }
  episode.seed = MixSeed(suite.seed, episode.route_id);
  return episode;
}

}  // namespace

Suite LoadSuite(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) {
    throw InputError(file.string(), "", "suite file not found");
  }
  // A third-party route file run as it is (docs/real_data.md).
  if (file.extension() == ".xml") return internal::LoadRouteFileSuite(file);
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::ParserException& error) {
    throw InputError(
        file.string(),
        "line " + std::to_string(error.mark.line + 1) + ":" + std::to_string(error.mark.column + 1),
        "malformed YAML: " + error.msg);
  }
  // A suite that names third-party route files (docs/real_data.md).
  if (internal::IsImportedRouteSuite(root)) return internal::LoadImportedRouteSuite(file, root);
  const YamlReader reader(file);
  reader.RequireKeys(root,
                     {"name", "town", "seed", "background_vehicles", "background",
                      "background_pedestrians", "criteria", "routes"},
                     "the suite");
  Suite suite;
  suite.file = file;
  suite.name = reader.String(reader.Required(root, "name", "the suite"), "suite name");
  suite.seed = root["seed"] ? static_cast<std::uint64_t>(reader.Number(root["seed"], "seed")) : 0;
  // The suite's town is for plain routes; routes given by scenario files name their own.
  const YAML::Node town_node = root["town"];
  const std::string town_name = town_node ? reader.String(town_node, "town") : "";
  std::filesystem::path town;
  if (town_node) try {
      // A relative town path is relative to the suite file.
      const std::filesystem::path candidate = file.parent_path() / town_name;
      town = routes::ResolveTown(std::filesystem::is_regular_file(candidate) ? candidate.string()
                                                                             : town_name);
    } catch (const InputError& error) {
      reader.Fail(town_node, "town '" + town_name + "': " + error.reason());
    }
  const int background_vehicles =
      root["background_vehicles"]
          ? static_cast<int>(reader.Number(root["background_vehicles"], "background_vehicles"))
          : 0;
  std::string background_mode = "random";
  if (const YAML::Node background = root["background"]) {
    background_mode = reader.String(background, "background");
    if (background_mode != "random" && background_mode != "bench2drive") {
      reader.Fail(background, "unknown background '" + background_mode + "' (random, bench2drive)");
    }
  }
  int background_pedestrians = 0;
  if (const YAML::Node pedestrians = root["background_pedestrians"]) {
    background_pedestrians = static_cast<int>(reader.Number(pedestrians, "background_pedestrians"));
  }
  std::string criteria_profile = "bench2drive";
  if (const YAML::Node criteria = root["criteria"]) {
    criteria_profile = reader.String(criteria, "criteria");
    if (criteria_profile != "bench2drive" && criteria_profile != "dos") {
      reader.Fail(criteria,
                  "unknown criteria profile '" + criteria_profile + "' (bench2drive, dos)");
    }
  }
  const YAML::Node routes = reader.Required(root, "routes", "the suite");
  if (!routes.IsSequence() || routes.size() == 0)
    reader.Fail(routes, "routes must be a non-empty list");
  std::set<std::string> ids;
  for (const auto& route : routes) {
    EpisodeSpec episode = ParseRoute(reader, route, suite, town, town_name, background_vehicles);
    if (!ids.insert(episode.route_id).second) {
      reader.Fail(route, "duplicate route id '" + episode.route_id + "'");
    }
    episode.criteria_profile = criteria_profile;
    episode.background_mode = background_mode;
    episode.background_pedestrians = background_pedestrians;
    episode.index = static_cast<int>(suite.episodes.size());
    suite.episodes.push_back(std::move(episode));
  }
  return suite;
}

std::filesystem::path ResolveSuite(const std::string& name_or_path) {
  if (std::filesystem::is_regular_file(name_or_path)) return name_or_path;
  const std::filesystem::path built_in =
      std::filesystem::path(LOOPBENCH_SUITES_DIR) / (name_or_path + ".yaml");
  if (std::filesystem::is_regular_file(built_in)) return built_in;
  std::string known;
  for (const auto& entry : std::filesystem::directory_iterator(LOOPBENCH_SUITES_DIR)) {
    if (entry.path().extension() == ".yaml")
      known += (known.empty() ? "" : ", ") + entry.path().stem().string();
  }
  throw InputError("--suite", name_or_path,
                   "neither a file nor a built-in suite (built-in: " + known + ")");
}

}  // namespace loopbench::scenarios
