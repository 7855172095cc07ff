// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The camera-only planner on synthetic CAM_FRONT frames (until the renderer lands): a grey
// two-lane road on grass, drawn by ground-plane geometry from the camera's height and FoV.
#include "camera_planner.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

namespace loopbench::agents {
namespace {

constexpr int kWidth = 1600, kHeight = 900;
constexpr double kHeightM = 1.6;

/// Road from `left` to `right` m (lateral, positive right of the camera); an optional dark red
/// box across the road from `obstacle` m on.
CameraImage Frame(double left, double right, double obstacle = 1e9) {
  CameraImage image;
  image.id = "CAM_FRONT";
  image.width = kWidth;
  image.height = kHeight;
  image.bgra.assign(static_cast<size_t>(kWidth) * kHeight * 4, 0);
  const double f = kWidth / 2.0 / std::tan(35.0 * std::numbers::pi / 180.0);
  const double cx = kWidth / 2.0, cy = kHeight / 2.0;
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u) {
      std::uint8_t* p = &image.bgra[(static_cast<size_t>(v) * kWidth + u) * 4];
      p[0] = 40, p[1] = 140, p[2] = 60, p[3] = 255;  // grass (and sky: no matter)
      if (v <= cy) continue;
      const double distance = kHeightM * f / (v - cy);
      const double lateral = (u - cx) * distance / f;
      if (lateral >= left && lateral <= right) p[0] = p[1] = p[2] = 90;  // asphalt
      const double obstacle_top = obstacle > 1e8 ? 0.0 : cy + kHeightM * f / obstacle - 150.0;
      if (distance >= obstacle && v >= obstacle_top && std::abs(lateral) < 1.5) {
        p[0] = 20, p[1] = 20, p[2] = 160;
      }
    }
  }
  return image;
}

Observation WithImage(const CameraImage& image, double speed) {
  Observation observation;
  observation.cameras = {&image};
  observation.ego.velocity = {speed, 0.0};
  observation.speed = speed;
  observation.target_point = {50.0, 0.0};
  return observation;
}

TEST(CameraLanePlanner, AsksForCamFrontOnlyAndIsNotPrivileged) {
  CameraLanePlanner planner;
  EXPECT_FALSE(planner.privileged());
  ASSERT_EQ(planner.sensors().cameras.size(), 1u);
  EXPECT_EQ(planner.sensors().cameras[0].id, "CAM_FRONT");
}

TEST(CameraLanePlanner, FindsTheRightLaneCentreFromTheRoadEdge) {
  // Ego centred in the right lane of a 7 m road: the edge is 1.75 m to the right.
  RoadEstimate road = CameraLanePlanner::Analyse(Frame(-5.25, 1.75), 1.6, 70.0);
  ASSERT_TRUE(road.found);
  EXPECT_NEAR(road.lateral_offset, 0.0, 0.15);
  EXPECT_GT(road.free_distance, 40.0);
  // Ego 1 m left of its lane's centre.
  road = CameraLanePlanner::Analyse(Frame(-4.25, 2.75), 1.6, 70.0);
  EXPECT_NEAR(road.lateral_offset, 1.0, 0.15);
}

TEST(CameraLanePlanner, SteersTowardsTheLaneAndDrivesOnAnEmptyRoad) {
  CameraLanePlanner planner;
  planner.Reset(0);
  const CameraImage centred = Frame(-5.25, 1.75);
  VehicleControl c = planner.Step(WithImage(centred, 3.0));
  EXPECT_GT(c.throttle, 0.2);
  EXPECT_NEAR(c.steer, 0.0, 0.03);
  planner.Reset(0);
  const CameraImage left_of_lane = Frame(-4.25, 2.75);
  // 1 m off at about 11 m from the rear axle: pure pursuit gives about 0.037, 0.026 after
  // the first frame's smoothing.
  EXPECT_GT(planner.Step(WithImage(left_of_lane, 3.0)).steer, 0.015);  // steer right
  planner.Reset(0);
  const CameraImage right_of_lane = Frame(-6.25, 0.75);
  EXPECT_LT(planner.Step(WithImage(right_of_lane, 3.0)).steer, -0.015);
}

TEST(CameraLanePlanner, BrakesForSomethingOnTheRoadAhead) {
  const RoadEstimate road = CameraLanePlanner::Analyse(Frame(-5.25, 1.75, 10.0), 1.6, 70.0);
  EXPECT_NEAR(road.free_distance, 10.0, 1.0);
  CameraLanePlanner planner;
  planner.Reset(0);
  const CameraImage blocked = Frame(-5.25, 1.75, 10.0);
  const VehicleControl c = planner.Step(WithImage(blocked, 8.0));
  EXPECT_EQ(c.throttle, 0.0);
  EXPECT_GT(c.brake, 0.3);
}

TEST(CameraLanePlanner, WithoutAnImageItFailsWithAMessage) {
  CameraLanePlanner planner;
  planner.Reset(0);
  EXPECT_THROW(planner.Step(Observation{}), std::runtime_error);
}

}  // namespace
}  // namespace loopbench::agents
