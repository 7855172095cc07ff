// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/agents/sensors.h"

#include <numbers>

#include <gtest/gtest.h>

#include "loopbench/agents/observation.h"
#include "loopbench/agents/route_navigator.h"

namespace loopbench::agents {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Gnss, OriginIsTheGeoReferenceAndEastIsLongitude) {
  const GnssReading origin = ToGnss({0.0, 0.0});
  EXPECT_DOUBLE_EQ(origin.latitude, 0.0);
  EXPECT_DOUBLE_EQ(origin.longitude, 0.0);
  // CARLA at reference (0, 0): lon = x * 180 / (pi * 6378137).
  const GnssReading east = ToGnss({1000.0, 0.0});
  EXPECT_NEAR(east.longitude, 1000.0 * 180.0 / (kPi * 6378137.0), 1e-12);
  EXPECT_NEAR(east.latitude, 0.0, 1e-12);
  // North (our +y, CARLA's -y) is positive latitude.
  EXPECT_GT(ToGnss({0.0, 1000.0}).latitude, 0.0089);
}

TEST(Gnss, RoundTripsThroughAnOffsetReference) {
  const GeoReference reference{49.0, 8.4};
  const Vec2 p{-321.5, 1234.25};
  const Vec2 back = FromGnss(ToGnss(p, reference), reference);
  EXPECT_NEAR(back.x, p.x, 1e-6);
  EXPECT_NEAR(back.y, p.y, 1e-6);
}

TEST(Imu, CompassIsClockwiseFromNorthAndGyroClockwisePositive) {
  EgoState ego;
  ego.pose.heading = 0.0;  // east
  EXPECT_NEAR(ToImu(ego).compass, kPi / 2.0, 1e-12);
  ego.pose.heading = kPi / 2.0;  // north
  EXPECT_NEAR(ToImu(ego).compass, 0.0, 1e-12);
  ego.pose.heading = kPi;  // west
  EXPECT_NEAR(ToImu(ego).compass, 3.0 * kPi / 2.0, 1e-12);
  ego.yaw_rate = 0.1;  // turning left
  EXPECT_DOUBLE_EQ(ToImu(ego).gyroscope[2], -0.1);
  // Facing north, accelerating north and to the west (left): x +2, y (right) -1.
  ego.pose.heading = kPi / 2.0;
  ego.acceleration = {-1.0, 2.0};
  const ImuReading imu = ToImu(ego);
  EXPECT_NEAR(imu.accelerometer[0], 2.0, 1e-12);
  EXPECT_NEAR(imu.accelerometer[1], -1.0, 1e-12);
  EXPECT_DOUBLE_EQ(imu.accelerometer[2], 9.81);
}

TEST(Observation, TargetPointInTheEgoFrameIsXRightYForward) {
  Observation observation;
  observation.ego.pose = {{10.0, 0.0}, kPi / 2.0};  // facing north
  observation.target_point = {10.0, 20.0};
  Vec2 local = TargetPointInEgoFrame(observation);
  EXPECT_NEAR(local.x, 0.0, 1e-12);
  EXPECT_NEAR(local.y, 20.0, 1e-12);
  observation.target_point = {15.0, 0.0};  // east = right when facing north
  local = TargetPointInEgoFrame(observation);
  EXPECT_NEAR(local.x, 5.0, 1e-12);
  EXPECT_NEAR(local.y, 0.0, 1e-12);
}

TEST(Observation, CommandIndexIsBench2DriveZoosOneHotIndex) {
  EXPECT_EQ(CommandIndex(RoadOption::kLeft), 0);
  EXPECT_EQ(CommandIndex(RoadOption::kRight), 1);
  EXPECT_EQ(CommandIndex(RoadOption::kStraight), 2);
  EXPECT_EQ(CommandIndex(RoadOption::kLaneFollow), 3);
  EXPECT_EQ(CommandIndex(RoadOption::kVoid), 3);
  EXPECT_EQ(CommandIndex(RoadOption::kChangeLaneLeft), 4);
  EXPECT_EQ(CommandIndex(RoadOption::kChangeLaneRight), 5);
}

// A known route: 100 m east, a left quarter turn of radius 10 m (LEFT), 100 m north.
DenseRoute LeftTurnRoute() {
  DenseRoute route;
  const auto add = [&](double x, double y, double heading, RoadOption option) {
    RoutePoint point;
    point.pose = {{x, y}, heading};
    point.option = option;
    route.points.push_back(point);
  };
  for (int i = 0; i <= 100; ++i) add(i, 0.0, 0.0, RoadOption::kLaneFollow);
  for (int k = 1; k < 15; ++k) {
    const double a = kPi / 2.0 * k / 15.0;
    add(100.0 + 10.0 * std::sin(a), 10.0 - 10.0 * std::cos(a), a, RoadOption::kLeft);
  }
  for (int j = 0; j <= 100; ++j) add(110.0, 10.0 + j, kPi / 2.0, RoadOption::kLaneFollow);
  return route;
}

TEST(RouteNavigator, CommandAndTargetPointSequenceOnAKnownRoute) {
  const DenseRoute route = LeftTurnRoute();
  RouteNavigator navigator(DownsampleRoute(route));
  // Drive the dense route and record each change of (target point, command).
  struct Step {
    Vec2 target;
    RoadOption command;
  };
  std::vector<Step> sequence;
  for (const RoutePoint& p : route.points) {
    const RoutePoint& target = navigator.Update(p.pose.position);
    if (sequence.empty() || !(sequence.back().target == target.pose.position)) {
      sequence.push_back({target.pose.position, target.option});
    }
  }
  // The plan keeps: (0,0); (51,0) after > 50 m; the turn's first point (option change);
  // the first northbound point (110,10) (option change); (110,61) after > 50 m; (110,110) end.
  // Each becomes the target once the ego passes within 4 m of the one before it.
  const double turn_x = 100.0 + 10.0 * std::sin(kPi / 30.0);
  const double turn_y = 10.0 - 10.0 * std::cos(kPi / 30.0);
  ASSERT_EQ(sequence.size(), 5u);
  EXPECT_EQ(sequence[0].target, (Vec2{51.0, 0.0}));
  EXPECT_EQ(sequence[0].command, RoadOption::kLaneFollow);
  EXPECT_NEAR(sequence[1].target.x, turn_x, 1e-9);
  EXPECT_NEAR(sequence[1].target.y, turn_y, 1e-9);
  EXPECT_EQ(sequence[1].command, RoadOption::kLeft);
  EXPECT_EQ(sequence[2].target, (Vec2{110.0, 10.0}));
  EXPECT_EQ(sequence[2].command, RoadOption::kLaneFollow);
  EXPECT_EQ(sequence[3].target, (Vec2{110.0, 61.0}));
  EXPECT_EQ(sequence[4].target, (Vec2{110.0, 110.0}));
}

TEST(SensorRequest, Bench2DriveRigIsValidAndBadRequestsAreRefusedByName) {
  SensorRequest request{Bench2DriveCameraRig()};
  EXPECT_NO_THROW(ValidateSensorRequest(request));
  request.cameras[2].fov = 0.0;
  try {
    ValidateSensorRequest(request);
    FAIL() << "a 0-degree camera was accepted";
  } catch (const SensorRequestError& error) {
    EXPECT_NE(std::string(error.what()).find("CAM_FRONT_RIGHT"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("field of view"), std::string::npos);
  }
  SensorRequest nine{Bench2DriveCameraRig()};
  for (int i = 0; i < 3; ++i) {
    nine.cameras.push_back(nine.cameras[0]);
    nine.cameras.back().id = "EXTRA_" + std::to_string(i);
  }
  EXPECT_THROW(ValidateSensorRequest(nine), SensorRequestError);
  SensorRequest twice{{Bench2DriveCameraRig()[0], Bench2DriveCameraRig()[0]}};
  EXPECT_THROW(ValidateSensorRequest(twice), SensorRequestError);
}

}  // namespace
}  // namespace loopbench::agents
