// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include <functional>
#include <map>

#include "loopbench/agents/planner.h"
#include "loopbench/common/error.h"

#include "baseline_planners.h"
#include "expert_planner.h"

namespace loopbench::agents {

namespace {
using Factory = std::function<std::unique_ptr<Planner>()>;

const std::map<std::string, Factory, std::less<>>& Registry() {
  static const std::map<std::string, Factory, std::less<>> registry = {
      {"expert", [] { return std::make_unique<ExpertPlanner>(); }},
      {"lane-follow", [] { return std::make_unique<LaneFollowPlanner>(); }},
      {"stop", [] { return std::make_unique<StopPlanner>(); }},
  };
  return registry;
}
}  // namespace

std::vector<std::string> BuiltInPlannerNames() {
  std::vector<std::string> names;
  for (const auto& [name, factory] : Registry()) names.push_back(name);
  return names;
}

std::unique_ptr<Planner> MakePlanner(std::string_view name) {
  const auto found = Registry().find(name);
  if (found == Registry().end()) {
    std::string known;
    for (const auto& known_name : BuiltInPlannerNames())
      known += (known.empty() ? "" : ", ") + known_name;
    throw InputError("--agent", std::string(name),
                     "unknown planner; built-in planners are: " + known);
  }
  return found->second();
}

}  // namespace loopbench::agents
