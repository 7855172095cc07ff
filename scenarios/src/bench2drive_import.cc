// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Bench2Drive / leaderboard 2.0 route files as suites on imported CARLA towns, the town lookup,
// and the suite YAML kind naming third-party route files.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "loopbench/common/error.h"
#include "loopbench/common/random.h"
#include "loopbench/routes/import_town.h"
#include "loopbench/routes/road_network.h"
#include "loopbench/routes/route_file.h"
#include "loopbench/routes/route_scenarios.h"
#include "loopbench/scenarios/route_import.h"
#include "loopbench/scenarios/scenario_file.h"

#include "route_import_internal.h"
#include "value.h"

namespace loopbench::scenarios {

namespace {

std::string ReadText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// `"net_offset": [x, y]` of a transform.json written by ImportOpenDrive.
Vec2 ReadNetOffset(const std::filesystem::path& transform) {
  const std::string text = ReadText(transform);
  const std::size_t key = text.find("\"net_offset\"");
  Vec2 offset;
  if (key == std::string::npos || std::sscanf(text.c_str() + key, "\"net_offset\" : [ %lf , %lf ]",
                                              &offset.x, &offset.y) != 2) {
    throw InputError(transform.string(), "net_offset", "missing or not [x, y]");
  }
  return offset;
}

/// Imports a town into `dir` through a private folder, so that a reader never sees a half
/// written net: the transform is moved in first, the net last.
void ImportInto(const std::filesystem::path& xodr, const std::filesystem::path& dir) {
  const std::filesystem::path staging =
      dir / (".import-" + xodr.stem().string() + "-" + std::to_string(::getpid()));
  const routes::ImportedTown town = routes::ImportOpenDrive(xodr, staging);
  std::error_code error;
  for (const auto& file : {town.log_file, town.transform_file, town.net_file}) {
    std::filesystem::rename(file, dir / file.filename(), error);
    if (error) {
      throw InputError((dir / file.filename()).string(), "", "cannot write: " + error.message());
    }
  }
  std::filesystem::remove_all(staging, error);
}

/// The one of Bench2Drive's 23 weathers a route's `<weather>` equals (or is nearest to).
int MatchWeather(const std::map<std::string, double>& weather) {
  if (weather.empty()) return -1;
  const auto get = [&](const char* key) {
    const auto found = weather.find(key);
    return found == weather.end() ? 0.0 : found->second;
  };
  int best = -1;
  double best_difference = 1e300;
  for (const Weather& w : Bench2DriveWeathers()) {
    const double difference = std::abs(w.cloudiness - get("cloudiness")) +
                              std::abs(w.precipitation - get("precipitation")) +
                              std::abs(w.precipitation_deposits - get("precipitation_deposits")) +
                              std::abs(w.wetness - get("wetness")) +
                              std::abs(w.wind_intensity - get("wind_intensity")) +
                              std::abs(w.sun_azimuth_angle - get("sun_azimuth_angle")) +
                              std::abs(w.sun_altitude_angle - get("sun_altitude_angle")) +
                              std::abs(w.fog_density - get("fog_density"));
    if (difference < best_difference) {
      best_difference = difference;
      best = w.id;
    }
  }
  return best;
}

void AddReason(EpisodeSpec* episode, const std::string& reason) {
  if (!episode->refused.empty()) episode->refused += "; ";
  episode->refused += reason;
}

}  // namespace

namespace internal {

Placement AbsolutePlacement(Vec2 position, const SourceMark& mark) {
  Placement placement;
  placement.anchor = Anchor::kAbsolute;
  placement.x = NumberValue(position.x);
  placement.y = NumberValue(position.y);
  placement.mark = mark;
  return placement;
}

}  // namespace internal

CarlaTown FindCarlaTown(const CarlaTowns& towns, const std::string& town) {
  CarlaTown found;
  const std::filesystem::path net = towns.dir / (town + ".net.xml");
  const std::filesystem::path transform = towns.dir / (town + ".transform.json");
  std::error_code error;
  if (!std::filesystem::is_regular_file(net, error)) {
    const std::filesystem::path xodr = towns.xodr_dir / (town + ".xodr");
    if (!towns.xodr_dir.empty() && std::filesystem::is_regular_file(xodr, error)) {
      std::filesystem::create_directories(towns.dir, error);
      ImportInto(xodr, towns.dir);
    } else {
      found.missing = "town " + town + " is not available: no " + net.string() +
                      (towns.xodr_dir.empty() ? "" : " and no " + xodr.string()) +
                      " (import its OpenDRIVE map with loopbench import-town --xodr " + town +
                      ".xodr --out " + towns.dir.string() + ")";
      return found;
    }
  }
  found.net = net;
  // A net given without a transform (e.g. CARLA's own co-simulation nets) records it itself.
  found.net_offset = std::filesystem::is_regular_file(transform, error)
                         ? ReadNetOffset(transform)
                         : routes::RoadNetwork::Load(net).net_offset();
  return found;
}

Suite LoadBench2DriveRoutes(const std::filesystem::path& route_file,
                            const RouteImportOptions& options) {
  const std::vector<routes::RouteSpec> specs = routes::LoadRouteFile(route_file);
  const std::vector<routes::RouteScenarios> scenario_lists = routes::LoadRouteScenarios(route_file);
  LOOPBENCH_DEMAND(specs.size() == scenario_lists.size());
  const std::vector<std::string> type_names = ScenarioTypeNames();
  const std::set<std::string> types(type_names.begin(), type_names.end());

  Suite suite;
  suite.name = options.name;
  suite.file = route_file;
  suite.seed = options.seed;
  std::map<std::string, CarlaTown> towns;
  std::set<std::string> ids;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const routes::RouteSpec& spec = specs[i];
    const routes::RouteScenarios& listed = scenario_lists[i];
    EpisodeSpec episode;
    episode.route_id = spec.id;
    if (!ids.insert(spec.id).second) {
      throw InputError(route_file.string(), "route id=\"" + spec.id + "\"", "duplicate route id");
    }
    episode.criteria_profile = options.criteria_profile;
    episode.index = static_cast<int>(i);
    episode.town_name = spec.town;
    episode.source = route_file.string() + ":" + std::to_string(listed.line);
    episode.background_vehicles = options.background_vehicles;
    episode.background_mode = options.background_mode;
    episode.background_pedestrians = options.background_pedestrians;
    episode.seed = MixSeed(options.seed, episode.route_id);
    episode.weather = MatchWeather(listed.weather);

    if (!towns.contains(spec.town)) towns[spec.town] = FindCarlaTown(options.towns, spec.town);
    const CarlaTown& town = towns[spec.town];
    if (!town.missing.empty()) {
      AddReason(&episode, town.missing);
      // No net, so no transform: the record keeps the file's keypoints, y flipped.
      for (const Vec2 p : spec.keypoints) episode.keypoints.push_back(routes::CarlaToNet(p, {}));
      if (!listed.scenarios.empty()) {
        // Only names the type in the record; a refused route's scenario never runs.
        auto named = std::make_shared<Scenario>();
        named->name = listed.scenarios.front().name;
        named->type = listed.scenarios.front().type;
        episode.scenario = std::move(named);
      }
      suite.episodes.push_back(std::move(episode));
      continue;
    }
    episode.town = town.net;
    for (const Vec2 p : spec.keypoints) {
      episode.keypoints.push_back(spec.carla_frame ? routes::CarlaToNet(p, town.net_offset) : p);
    }
    if (listed.scenarios.size() > 1) {
      AddReason(&episode, "the route has " + std::to_string(listed.scenarios.size()) +
                              " scenarios; loopbench runs one scenario per route");
    }
    if (listed.scenarios.size() == 1) {
      const routes::RouteScenarioSpec& xml = listed.scenarios.front();
      const SourceMark mark{route_file.string(), xml.line, 0};
      if (!types.contains(xml.type)) {
        AddReason(&episode, mark.ToString() + ": scenario type '" + xml.type +
                                "' is not one of loopbench's types (scenarios/types)");
      } else {
        std::vector<XmlParameter> children;
        for (const auto& parameter : xml.parameters) {
          children.push_back({parameter.tag, parameter.attributes});
        }
        std::vector<std::string> ignored;
        const ParameterOverrides overrides =
            MapBench2DriveParameters(xml.type, children, town.net_offset, &ignored);
        std::vector<Diagnostic> diagnostics;
        auto scenario = std::make_shared<Scenario>(
            ParseScenarioFile(ScenarioTypeFile(xml.type), &diagnostics, overrides));
        scenario->name = xml.name.empty() ? spec.id : xml.name;
        scenario->type = xml.type;
        scenario->town = town.net.string();
        scenario->keypoints = episode.keypoints;
        scenario->weather = episode.weather;
        if (xml.trigger_point) {
          scenario->trigger = internal::AbsolutePlacement(
              routes::CarlaToNet(*xml.trigger_point, town.net_offset), mark);
        }
        std::string note = "Bench2Drive route " + spec.id + " (" + xml.name + ")";
        if (!ignored.empty()) {
          note += "; tags Bench2Drive's " + xml.type + " ignores:";
          for (const auto& tag : ignored) note += " " + tag;
        }
        scenario->description = note + ". " + scenario->description;
        for (const Diagnostic& diagnostic : diagnostics) {
          AddReason(&episode, diagnostic.ToString() + " (mapping " + mark.ToString() + ")");
        }
        episode.scenario = std::move(scenario);
      }
    }
    suite.episodes.push_back(std::move(episode));
  }
  return suite;
}

namespace internal {

namespace {

[[noreturn]] void Fail(const std::filesystem::path& file, const YAML::Node& node,
                       const std::string& reason) {
  const YAML::Mark mark = node.Mark();
  throw InputError(file.string(),
                   mark.line >= 0 ? "line " + std::to_string(mark.line + 1) + ":" +
                                        std::to_string(mark.column + 1)
                                  : "",
                   reason);
}

std::string Text(const std::filesystem::path& file, const YAML::Node& node,
                 const std::string& what) {
  if (!node.IsScalar()) Fail(file, node, what + " must be a string");
  return node.Scalar();
}

double Number(const std::filesystem::path& file, const YAML::Node& node, const std::string& what) {
  try {
    const double value = node.as<double>();
    if (std::isfinite(value)) return value;
  } catch (const YAML::Exception&) {
  }
  Fail(file, node, what + " must be a number");
}

void RequireKeys(const std::filesystem::path& file, const YAML::Node& map,
                 const std::set<std::string>& allowed, const std::string& what) {
  if (!map.IsMap()) Fail(file, map, what + " must be a mapping");
  for (const auto& entry : map) {
    if (!allowed.contains(entry.first.Scalar())) {
      std::string list;
      for (const auto& key : allowed) list += (list.empty() ? "" : ", ") + key;
      Fail(file, entry.first,
           "unknown key '" + entry.first.Scalar() + "' in " + what + " (allowed: " + list + ")");
    }
  }
}

}  // namespace

bool IsImportedRouteSuite(const YAML::Node& root) {
  return root.IsMap() && (root["bench2drive_routes"] || root["dos_routes"]);
}

Suite LoadImportedRouteSuite(const std::filesystem::path& file, const YAML::Node& root) {
  RequireKeys(file, root,
              {"name", "seed", "background_vehicles", "background", "background_pedestrians",
               "criteria", "carla_towns", "carla_xodr", "bench2drive_routes", "dos_routes"},
              "a suite of route files");
  const auto relative = [&](const YAML::Node& node, const std::string& what) {
    const std::filesystem::path path = Text(file, node, what);
    return path.is_absolute() ? path : (file.parent_path() / path).lexically_normal();
  };
  if (!root["name"]) Fail(file, root, "the suite is missing the key 'name'");
  if (!root["carla_towns"]) {
    Fail(file, root,
         "a suite of route files needs 'carla_towns': the folder of imported CARLA towns");
  }
  if (root["bench2drive_routes"] && root["dos_routes"]) {
    Fail(file, root["dos_routes"], "give bench2drive_routes or dos_routes, not both");
  }
  RouteImportOptions options;
  options.name = Text(file, root["name"], "name");
  if (root["seed"]) options.seed = static_cast<std::uint64_t>(Number(file, root["seed"], "seed"));
  if (root["background_vehicles"]) {
    options.background_vehicles =
        static_cast<int>(Number(file, root["background_vehicles"], "background_vehicles"));
  }
  if (root["criteria"]) {
    options.criteria_profile = Text(file, root["criteria"], "criteria");
    if (options.criteria_profile != "bench2drive" && options.criteria_profile != "dos") {
      Fail(file, root["criteria"],
           "unknown criteria profile '" + options.criteria_profile + "' (bench2drive, dos)");
    }
  } else if (root["dos_routes"]) {
    options.criteria_profile = "dos";
  }
  options.towns.dir = relative(root["carla_towns"], "carla_towns");
  if (root["carla_xodr"]) options.towns.xodr_dir = relative(root["carla_xodr"], "carla_xodr");

  // Bench2Drive's routes get its BackgroundActivity, as bench2drive220; DOS's as dos100.
  if (root["bench2drive_routes"]) options.background_mode = "bench2drive";
  if (root["background"]) {
    options.background_mode = Text(file, root["background"], "background");
    if (options.background_mode != "random" && options.background_mode != "bench2drive") {
      Fail(file, root["background"],
           "unknown background '" + options.background_mode + "' (random, bench2drive)");
    }
  }
  if (root["background_pedestrians"]) {
    options.background_pedestrians =
        static_cast<int>(Number(file, root["background_pedestrians"], "background_pedestrians"));
  }
  Suite suite;
  if (root["bench2drive_routes"]) {
    suite =
        LoadBench2DriveRoutes(relative(root["bench2drive_routes"], "bench2drive_routes"), options);
  } else {
    const YAML::Node list = root["dos_routes"];
    if (!list.IsSequence() || list.size() == 0) {
      Fail(file, list, "dos_routes must be a non-empty list of {routes: FILE, events: FILE}");
    }
    std::vector<DosFiles> files;
    for (const auto& item : list) {
      RequireKeys(file, item, {"routes", "events"}, "a dos_routes entry");
      if (!item["routes"] || !item["events"]) {
        Fail(file, item, "a dos_routes entry needs routes: and events:");
      }
      files.push_back({relative(item["routes"], "routes"), relative(item["events"], "events")});
    }
    suite = LoadDosRoutes(files, options);
  }
  suite.file = file;
  for (EpisodeSpec& episode : suite.episodes) {
    episode.background_mode = options.background_mode;
    episode.background_pedestrians = options.background_pedestrians;
  }
  return suite;
}

Suite LoadRouteFileSuite(const std::filesystem::path& route_file) {
  const char* towns = std::getenv("LOOPBENCH_CARLA_TOWNS");
  if (towns == nullptr || *towns == '\0') {
    throw InputError(route_file.string(), "",
                     "a route file runs on imported CARLA towns: pass --carla-towns DIR (or set "
                     "LOOPBENCH_CARLA_TOWNS), or write a suite YAML with carla_towns: "
                     "(docs/real_data.md)");
  }
  RouteImportOptions options;
  options.name = route_file.stem().string();
  options.seed = 2026;
  options.towns.dir = towns;
  if (const char* xodr = std::getenv("LOOPBENCH_CARLA_XODR")) options.towns.xodr_dir = xodr;
  std::filesystem::path events = route_file;
  events.replace_extension(".json");
  if (std::filesystem::is_regular_file(events)) {
    // DOS's own settings: its criteria profile; background as in dos100.
    options.criteria_profile = "dos";
    options.background_vehicles = 20;
    Suite suite = LoadDosRoutes({{route_file, events}}, options);
    suite.file = route_file;
    return suite;
  }
  options.background_mode = "bench2drive";  // as bench2drive220
  return LoadBench2DriveRoutes(route_file, options);
}

}  // namespace internal

}  // namespace loopbench::scenarios
