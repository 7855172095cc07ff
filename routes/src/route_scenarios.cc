// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/routes/route_scenarios.h"

#include "loopbench/common/error.h"

#include "xml_input.h"

namespace loopbench::routes {

std::vector<RouteScenarios> LoadRouteScenarios(const std::filesystem::path& route_file) {
  const internal::XmlInput input(route_file);
  const pugi::xml_node root = input.document().child("routes");
  if (!root) throw InputError(input.file_name(), "root element", "not a route file (no <routes>)");
  std::vector<RouteScenarios> routes;
  for (const pugi::xml_node route : root.children("route")) {
    RouteScenarios entry;
    entry.route_id = route.attribute("id").value();
    entry.town = route.attribute("town").value();
    entry.line = input.LineOf(route.offset_debug());
    for (const pugi::xml_node scenario : route.child("scenarios").children("scenario")) {
      RouteScenarioSpec spec;
      spec.name = scenario.attribute("name").value();
      spec.type = input.RequiredText(scenario, "type");
      spec.line = input.LineOf(scenario.offset_debug());
      for (const pugi::xml_node child : scenario.children()) {
        if (child.type() != pugi::node_element) continue;
        if (std::string_view(child.name()) == "trigger_point") {
          spec.trigger_point =
              Vec2{input.RequiredNumber(child, "x"), input.RequiredNumber(child, "y")};
          spec.trigger_z = input.OptionalNumber(child, "z").value_or(0.0);
          spec.trigger_yaw_deg = input.OptionalNumber(child, "yaw").value_or(0.0);
          continue;
        }
        ScenarioParameterSpec parameter;
        parameter.tag = child.name();
        parameter.line = input.LineOf(child.offset_debug());
        for (const pugi::xml_attribute attribute : child.attributes()) {
          parameter.attributes[attribute.name()] = attribute.value();
        }
        spec.parameters.push_back(std::move(parameter));
      }
      entry.scenarios.push_back(std::move(spec));
    }
    if (const pugi::xml_node weather = route.child("weathers").child("weather")) {
      for (const pugi::xml_attribute attribute : weather.attributes()) {
        if (const auto value = internal::ParseNumber(attribute.value())) {
          entry.weather[attribute.name()] = *value;
        }
      }
    }
    routes.push_back(std::move(entry));
  }
  return routes;
}

}  // namespace loopbench::routes
