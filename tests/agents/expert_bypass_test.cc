// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The expert's obstacle passing (agents/src/expert_bypass.cc): which side it passes on and
// when it gives a pass up.
#include <algorithm>
#include <numbers>

#include <gtest/gtest.h>

#include "expert_planner.h"
#include "expert_scene.h"

namespace loopbench::agents {
namespace {

class ExpertBypassTest : public ::testing::Test {
 protected:
  void SetUp() override {
    route_ = test_scene::StraightRoute(300);
    observation_.dense_route = &route_;
    observation_.actors = &actors_;
    observation_.stop_lines = &stop_lines_;
    observation_.signals = &signals_;
    observation_.ego.pose = {{15.0, 0.0}, 0.0};
  }

  static ActorView Still(std::uint32_t id, double x, double y, double length, double width) {
    ActorView actor;
    actor.id = ActorId{id};
    actor.pose = {{x, y}, 0.0};
    actor.length = length;
    actor.width = width;
    return actor;
  }

  /// Steps the standing ego for `ticks` ticks of 0.05 s from `*tick` on; the last control.
  VehicleControl Hold(ExpertPlanner& expert, int ticks, int* tick) {
    VehicleControl control;
    for (int k = 0; k < ticks; ++k, ++*tick) {
      observation_.time = 0.05 * *tick;
      control = expert.Step(observation_);
    }
    return control;
  }

  DenseRoute route_;
  std::vector<ActorView> actors_;
  std::vector<StopLine> stop_lines_;
  std::vector<SignalState> signals_;
  Observation observation_;
};

// ConstructionObstacleTwoWays: a sign on the lane centre, cones along the left edge and across
// the lane. Right of them is no lane (the road's edge): the pass goes left, into the opposite
// lane, not off the road.
TEST_F(ExpertBypassTest, PassesAConstructionSiteOnTheLeftNotOffTheRoad) {
  actors_ = {Still(1, 25.0, 0.0, 0.6, 2.0),  // the warning sign, on the lane centre
             Still(2, 32.0, 0.0, 1.5, 1.5),  // debris
             Still(3, 32.0, 1.49, 0.4, 0.4), Still(4, 34.0, 1.49, 0.4, 0.4),
             Still(5, 36.0, 1.49, 0.4, 0.4), Still(6, 38.0, 1.49, 0.4, 0.4),
             Still(7, 38.0, 0.49, 0.4, 0.4), Still(8, 38.0, -0.51, 0.4, 0.4)};
  ExpertPlanner expert;
  expert.Reset(0);
  int tick = 0;
  const VehicleControl control = Hold(expert, 60, &tick);  // 3 s held up behind it
  EXPECT_LT(control.steer, -0.05);                         // CARLA: negative steer turns left
  EXPECT_GT(control.throttle, 0.0);
}

// AccidentTwoWays: the pass has begun when an oncoming car stops in the lane it uses, ahead of
// the obstacle. The expert moves back into its own lane behind the obstacle and waits, instead
// of ending up nose to nose with it.
TEST_F(ExpertBypassTest, GivesUpAPassWhenAnOncomingCarStopsInTheLaneItUses) {
  actors_ = {Still(1, 30.0, -1.0, 4.5, 1.9)};  // a crashed car, right of the lane centre
  ExpertPlanner expert;
  expert.Reset(0);
  int tick = 0;
  const VehicleControl pulling_out = Hold(expert, 60, &tick);
  ASSERT_LT(pulling_out.steer, -0.05);  // the pass has begun
  ActorView oncoming = Still(2, 45.0, 3.5, 4.5, 1.9);
  oncoming.pose.heading = std::numbers::pi;
  actors_.push_back(oncoming);
  const VehicleControl back = Hold(expert, 5, &tick);
  EXPECT_GT(back.steer, -0.01);  // no longer steering out
  EXPECT_GT(back.brake, 0.0);
  // It stays given up while the car stands there, and passes once the lane is clear again.
  EXPECT_GT(Hold(expert, 60, &tick).steer, -0.01);
  actors_.pop_back();
  EXPECT_LT(Hold(expert, 60, &tick).steer, -0.05);
}

// InvadingTurn: oncoming scenario cars drive over the centre line into the ego's lane. The
// expert keeps right inside its lane and drives on past them instead of stopping for each.
TEST_F(ExpertBypassTest, KeepsRightOfOncomingCarsOverTheCentreLine) {
  observation_.ego.velocity = {8.0, 0.0};
  ExpertPlanner expert;
  expert.Reset(0);
  int tick = 0;
  double min_steer = 1.0;
  double max_steer = -1.0;
  double max_brake = 0.0;
  for (int k = 0; k < 20; ++k, ++tick) {
    // The ego's lane centre is y = 0, the opposite lane's 3.5 m left; the car is 1.7 m left of
    // the ego's centre, so its right side is 0.75 m from it: over the ego's left side.
    ActorView oncoming = Still(2, 60.0 - 13.89 * 0.05 * k, 1.7, 4.5, 1.9);
    oncoming.pose.heading = std::numbers::pi;
    oncoming.velocity = {-13.89, 0.0};
    actors_ = {oncoming};
    observation_.time = 0.05 * tick;
    const VehicleControl control = expert.Step(observation_);
    min_steer = std::min(min_steer, control.steer);
    max_steer = std::max(max_steer, control.steer);
    max_brake = std::max(max_brake, control.brake);
  }
  EXPECT_GT(max_steer, 0.02);   // CARLA: positive steer turns right
  EXPECT_GT(min_steer, -0.01);  // never towards it
  EXPECT_EQ(max_brake, 0.0);    // no stopping for a car that will pass beside
}

// AccidentTwoWays: the gap check counts the ego's own time to get past the obstacle and back.
// An oncoming car that will not brake for it (background traffic) 90 m away would meet it
// beside the obstacle; one 250 m away leaves time enough.
TEST_F(ExpertBypassTest, PassesOnlyThroughAGapItCanDriveThrough) {
  for (const double distance : {90.0, 250.0}) {
    actors_ = {Still(1, 30.0, -1.0, 4.5, 1.9)};  // a crashed car, right of the lane centre
    ActorView oncoming = Still(2, 15.0 + distance, 3.5, 4.5, 1.9);
    oncoming.pose.heading = std::numbers::pi;
    oncoming.velocity = {-13.89, 0.0};
    oncoming.background = true;
    actors_.push_back(oncoming);
    ExpertPlanner expert;
    expert.Reset(0);
    int tick = 0;
    VehicleControl control;
    double min_steer = 1.0;
    for (int k = 0; k < 60; ++k, ++tick) {
      actors_[1].pose.position.x = 15.0 + distance - 13.89 * 0.05 * k;  // stopped at 3 s
      observation_.time = 0.05 * tick;
      control = expert.Step(observation_);
      min_steer = std::min(min_steer, control.steer);
    }
    if (distance < 100.0) {
      EXPECT_GT(min_steer, -0.01) << "pulled out in front of a car " << distance << " m away";
    } else {
      EXPECT_LT(control.steer, -0.05) << "no pass with the next car " << distance << " m away";
    }
  }
}

// Once it has pulled out, the pass is driven off briskly: it drives off harder than on a free
// lane at the same speed, so that it is back in its lane before the next oncoming car.
TEST_F(ExpertBypassTest, DrivesAPassBriskly) {
  actors_ = {Still(1, 30.0, -1.0, 4.5, 1.9)};
  ExpertPlanner expert;
  expert.Reset(0);
  int tick = 0;
  ASSERT_LT(Hold(expert, 60, &tick).steer, -0.05);  // the pass has begun
  // Moving along at 4 m/s, fully out, beside the obstacle (a kinematic jump is enough here).
  observation_.ego.pose = {{28.0, 3.0}, 0.0};
  observation_.ego.velocity = {4.0, 0.0};
  const VehicleControl passing = Hold(expert, 1, &tick);
  ExpertPlanner free_lane;
  free_lane.Reset(0);
  actors_.clear();
  observation_.ego.pose = {{28.0, 0.0}, 0.0};
  int free_tick = 0;
  const VehicleControl free = Hold(free_lane, 1, &free_tick);
  EXPECT_GT(passing.throttle, free.throttle + 0.05);
  EXPECT_EQ(passing.brake, 0.0);
}

}  // namespace
}  // namespace loopbench::agents
