// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include <functional>
#include <map>

#include "loopbench/agents/planner.h"
#include "loopbench/agents/process_planner.h"
#include "loopbench/common/error.h"

#include "baseline_planners.h"
#include "camera_planner.h"
#include "expert_planner.h"
#include "plugin_planner.h"

namespace loopbench::agents {

namespace {
using Factory = std::function<std::unique_ptr<Planner>()>;

const std::map<std::string, Factory, std::less<>>& Registry() {
  static const std::map<std::string, Factory, std::less<>> registry = {
      {"camera-lane", [] { return std::make_unique<CameraLanePlanner>(); }},
      {"constant-velocity", [] { return std::make_unique<ConstantVelocityPlanner>(); }},
      {"expert", [] { return std::make_unique<ExpertPlanner>(); }},
      {"lane-follow", [] { return std::make_unique<LaneFollowPlanner>(); }},
      {"stop", [] { return std::make_unique<StopPlanner>(); }},
  };
  return registry;
}

constexpr std::string_view kCommandPrefix = "cmd:";
}  // namespace

std::vector<std::string> BuiltInPlannerNames() {
  std::vector<std::string> names;
  for (const auto& [name, factory] : Registry()) names.push_back(name);
  return names;
}

std::unique_ptr<Planner> MakePlanner(std::string_view name) {
  if (name.starts_with(kCommandPrefix)) {
    return MakeProcessPlanner(std::string(name.substr(kCommandPrefix.size())),
                              ProcessPlannerOptionsFromEnvironment());
  }
  // A plugin: "path.so" or "path.so:CONFIG".
  const size_t so = name.find(".so");
  if (so != std::string_view::npos &&
      (so + 3 == name.size() || name[so + 3] == ':' || name[so + 3] == '.')) {
    const size_t colon = name.find(':', so);
    const std::string path(name.substr(0, colon));
    const std::string config =
        colon == std::string_view::npos ? std::string() : std::string(name.substr(colon + 1));
    return LoadPluginPlanner(path, config);
  }
  const auto found = Registry().find(name);
  if (found == Registry().end()) {
    std::string known;
    for (const auto& known_name : BuiltInPlannerNames())
      known += (known.empty() ? "" : ", ") + known_name;
    throw InputError("--agent", std::string(name),
                     "unknown planner; built-in planners are: " + known +
                         "; a plugin is a path ending in .so, an external process is "
                         "\"cmd:COMMAND\"");
  }
  return found->second();
}

}  // namespace loopbench::agents
