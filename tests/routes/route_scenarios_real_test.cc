// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// routes::LoadRouteScenarios: the <scenario> elements of Bench2Drive route files, on a small
// file written here and on the real bench2drive220.xml of ../shared/data.
#include <map>

#include <gtest/gtest.h>

#include "loopbench/common/error.h"
#include "loopbench/routes/route_file.h"
#include "loopbench/routes/route_scenarios.h"

#include "test_util.h"

namespace loopbench::routes {
namespace {

using testing::SharedData;
using testing::WriteTempFile;

TEST(RouteScenarios, ChildrenKeepTheirAttributesAndTheTriggerPointIsSeparate) {
  // The first route on the <routes> line, as in bench2drive220.xml.
  const auto file = WriteTempFile("scenarios.xml", R"(<routes><route id="7" town="Town05">
  <waypoints><position x="1" y="2" z="0"/><position x="30" y="2" z="0"/></waypoints>
  <scenarios>
    <scenario name="AccidentTwoWays_3" type="AccidentTwoWays">
      <trigger_point x="10.5" y="-2.25" yaw="90.0" z="0.3"/>
      <distance value="44"/>
      <frequency from="62" to="109"/>
      <start_actor_flow x="-76.8" y="-84.5" z="0.0"/>
    </scenario>
  </scenarios>
  <weathers><weather route_percentage="0" cloudiness="5.0" fog_density="2.0"/></weathers>
</route>
<route id="8" town="Town01"><waypoints><position x="1" y="2" z="0"/>
<position x="9" y="2" z="0"/></waypoints></route></routes>
)");
  const std::vector<RouteScenarios> routes = LoadRouteScenarios(file);
  ASSERT_EQ(routes.size(), 2u);
  EXPECT_EQ(routes[0].route_id, "7");
  EXPECT_EQ(routes[0].town, "Town05");
  ASSERT_EQ(routes[0].scenarios.size(), 1u);
  const RouteScenarioSpec& s = routes[0].scenarios[0];
  EXPECT_EQ(s.name, "AccidentTwoWays_3");
  EXPECT_EQ(s.type, "AccidentTwoWays");
  ASSERT_TRUE(s.trigger_point);
  EXPECT_DOUBLE_EQ(s.trigger_point->x, 10.5);
  EXPECT_DOUBLE_EQ(s.trigger_point->y, -2.25);
  EXPECT_DOUBLE_EQ(s.trigger_yaw_deg, 90.0);
  EXPECT_DOUBLE_EQ(s.trigger_z, 0.3);
  ASSERT_EQ(s.parameters.size(), 3u);
  EXPECT_EQ(s.parameters[0].tag, "distance");
  EXPECT_EQ(s.parameters[0].attributes.at("value"), "44");
  EXPECT_EQ(s.parameters[1].attributes.at("from"), "62");
  EXPECT_EQ(s.parameters[1].attributes.at("to"), "109");
  EXPECT_EQ(s.parameters[2].attributes.at("x"), "-76.8");
  EXPECT_EQ(s.parameters[0].line, 6);
  EXPECT_DOUBLE_EQ(routes[0].weather.at("cloudiness"), 5.0);
  // A route without <scenarios> or <weathers> has neither.
  EXPECT_TRUE(routes[1].scenarios.empty());
  EXPECT_TRUE(routes[1].weather.empty());
}

TEST(RouteScenarios, AScenarioWithoutATypeOrABadTriggerPointIsAnError) {
  const auto no_type = WriteTempFile("no_type.xml", R"(<routes><route id="1" town="T">
  <scenarios><scenario name="x"/></scenarios></route></routes>)");
  EXPECT_THROW(LoadRouteScenarios(no_type), InputError);
  const auto bad = WriteTempFile("bad_trigger.xml", R"(<routes><route id="1" town="T">
  <scenarios><scenario name="x" type="Accident"><trigger_point x="a" y="2"/></scenario>
  </scenarios></route></routes>)");
  EXPECT_THROW(LoadRouteScenarios(bad), InputError);
}

TEST(RouteScenarios, Bench2Drive220HasOneScenarioPerRouteWithTheParametersTheDataReadmeCounts) {
  const std::filesystem::path b2d = SharedData("bench2drive/bench2drive220.xml");
  LOOPBENCH_REQUIRE_DATA(b2d);
  const std::vector<RouteScenarios> routes = LoadRouteScenarios(b2d);
  const std::vector<RouteSpec> specs = LoadRouteFile(b2d);
  ASSERT_EQ(routes.size(), 220u);
  ASSERT_EQ(specs.size(), routes.size());
  std::map<std::string, int> tags;
  int triggers = 0;
  for (std::size_t i = 0; i < routes.size(); ++i) {
    EXPECT_EQ(routes[i].route_id, specs[i].id);
    ASSERT_EQ(routes[i].scenarios.size(), 1u) << routes[i].route_id;
    EXPECT_EQ(routes[i].scenarios[0].type, specs[i].scenario_type);
    triggers += routes[i].scenarios[0].trigger_point ? 1 : 0;
    for (const auto& parameter : routes[i].scenarios[0].parameters) ++tags[parameter.tag];
  }
  // ../shared/data/README.md, note E: "Scenario parameter children seen".
  EXPECT_EQ(triggers, 220);
  EXPECT_EQ(tags["distance"], 70);
  EXPECT_EQ(tags["flow_speed"], 65);
  EXPECT_EQ(tags["source_dist_interval"], 65);
  EXPECT_EQ(tags["direction"], 55);
  EXPECT_EQ(tags["start_actor_flow"], 35);
  EXPECT_EQ(tags["end_actor_flow"], 35);
  EXPECT_EQ(tags["frequency"], 25);
  EXPECT_EQ(tags["speed"], 20);
  EXPECT_EQ(tags["crossing_angle"], 10);
  EXPECT_EQ(tags["blocker_model"], 5);
}

}  // namespace
}  // namespace loopbench::routes
