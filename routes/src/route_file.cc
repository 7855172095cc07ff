// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/routes/route_file.h"

#include <string_view>

#include "loopbench/common/error.h"

#include "xml_input.h"

namespace loopbench::routes {

namespace {

using internal::XmlInput;

std::string RoutePlace(const XmlInput& input, const pugi::xml_node& route, int route_index) {
  std::string place = "route ";
  if (const pugi::xml_attribute id = route.attribute("id")) {
    place += "id=\"" + std::string(id.value()) + "\"";
  } else {
    // Appended piecewise: GCC 12 at -O3 warns falsely (-Wrestrict) on "#" + std::to_string().
    place += '#';
    place += std::to_string(route_index);
  }
  return place + " (line " + std::to_string(input.LineOf(route.offset_debug())) + ")";
}

}  // namespace

std::vector<RouteSpec> LoadRouteFile(const std::filesystem::path& route_file) {
  const XmlInput input(route_file);
  const pugi::xml_node root = input.document().child("routes");
  if (!root) throw InputError(input.file_name(), "root element", "not a route file (no <routes>)");
  const std::string_view frame = root.attribute("frame").value();
  if (!frame.empty() && frame != "net" && frame != "carla") {
    input.Fail(root, "attribute frame",
               "must be \"net\" or \"carla\", not \"" + std::string(frame) + "\"");
  }

  std::vector<RouteSpec> routes;
  int route_index = 0;
  for (const pugi::xml_node route : root.children("route")) {
    const std::string place = RoutePlace(input, route, route_index);
    RouteSpec spec;
    if (!route.attribute("id")) throw InputError(input.file_name(), place, "has no id");
    spec.id = route.attribute("id").value();
    spec.town = route.attribute("town").value();
    if (spec.town.empty()) throw InputError(input.file_name(), place, "has no town");

    // The keypoint elements decide the format: <waypoints><position>, <waypoint> or <keypoint>.
    const char* element = nullptr;
    pugi::xml_node parent = route;
    if (const pugi::xml_node waypoints = route.child("waypoints")) {
      parent = waypoints;
      element = "position";
      spec.carla_frame = frame != "net";
    } else if (route.child("waypoint")) {
      element = "waypoint";
      spec.carla_frame = frame != "net";
    } else {
      element = "keypoint";
      spec.carla_frame = frame == "carla";
    }
    int keypoint_index = 0;
    for (const pugi::xml_node point : parent.children(element)) {
      const auto coordinate = [&](const char* name) {
        const std::optional<double> value = internal::ParseNumber(point.attribute(name).value());
        if (!value) {
          throw InputError(input.file_name(),
                           place + " keypoint " + std::to_string(keypoint_index) + " (line " +
                               std::to_string(input.LineOf(point.offset_debug())) + ")",
                           point.attribute(name)
                               ? std::string("attribute ") + name + " \"" +
                                     point.attribute(name).value() + "\" is not a number"
                               : std::string("attribute ") + name + " missing");
        }
        return *value;
      };
      spec.keypoints.push_back({coordinate("x"), coordinate("y")});
      ++keypoint_index;
    }
    if (spec.keypoints.size() < 2) {
      throw InputError(input.file_name(), place,
                       "has " + std::to_string(spec.keypoints.size()) +
                           " keypoints; a route needs at least two (<waypoints><position>, "
                           "<waypoint> or <keypoint> elements)");
    }
    // Bench2Drive nests it in <scenarios>; our own format may give it directly.
    pugi::xml_node scenario = route.child("scenarios").child("scenario");
    if (!scenario) scenario = route.child("scenario");
    spec.scenario_type = scenario.attribute("type").value();
    routes.push_back(std::move(spec));
    ++route_index;
  }
  if (routes.empty()) throw InputError(input.file_name(), "<routes>", "has no <route> elements");
  return routes;
}

Vec2 CarlaToNet(Vec2 carla, Vec2 net_offset) {
  return {carla.x + net_offset.x, -carla.y + net_offset.y};
}

}  // namespace loopbench::routes
