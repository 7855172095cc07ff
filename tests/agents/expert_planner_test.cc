// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "expert_planner.h"

#include <numbers>

#include <gtest/gtest.h>

#include "loopbench/agents/planner.h"
#include "loopbench/common/error.h"

#include "baseline_planners.h"
#include "expert_scene.h"

namespace loopbench::agents {
namespace {

class ExpertTest : public ::testing::Test {
 protected:
  void SetUp() override {
    route_ = test_scene::StraightRoute(300);
    observation_.dense_route = &route_;
    observation_.actors = &actors_;
    observation_.stop_lines = &stop_lines_;
    observation_.signals = &signals_;
  }

  void SetEgo(double x, double speed, double y = 0.0, double heading = 0.0) {
    observation_.ego.pose = {{x, y}, heading};
    observation_.ego.velocity = UnitVector(heading) * speed;
  }

  DenseRoute route_;
  std::vector<ActorView> actors_;
  std::vector<StopLine> stop_lines_;
  std::vector<SignalState> signals_;
  Observation observation_;
};

TEST_F(ExpertTest, AcceleratesOnAnEmptyRoad) {
  ExpertPlanner expert;
  expert.Reset(0);
  SetEgo(10.0, 5.0);
  const VehicleControl control = expert.Step(observation_);
  EXPECT_GT(control.throttle, 0.1);
  EXPECT_EQ(control.brake, 0.0);
  EXPECT_NEAR(control.steer, 0.0, 1e-9);
}

TEST_F(ExpertTest, BrakesForAStoppedCarAheadInItsLane) {
  ExpertPlanner expert;
  expert.Reset(0);
  SetEgo(10.0, 10.0);
  ActorView car;
  car.id = ActorId{1};
  car.pose = {{30.0, 0.0}, 0.0};
  actors_.push_back(car);
  const VehicleControl control = expert.Step(observation_);
  EXPECT_GT(control.brake, 0.3);
  EXPECT_EQ(control.throttle, 0.0);
}

TEST_F(ExpertTest, IgnoresACarInTheNextLaneAndACarBehind) {
  ExpertPlanner expert;
  expert.Reset(0);
  SetEgo(10.0, 10.0);
  ActorView beside;
  beside.id = ActorId{1};
  beside.pose = {{25.0, 3.5}, 0.0};  // the lane to the left
  ActorView behind;
  behind.id = ActorId{2};
  behind.pose = {{2.0, 0.0}, 0.0};
  actors_ = {beside, behind};
  EXPECT_EQ(expert.Step(observation_).brake, 0.0);
}

TEST_F(ExpertTest, StopsAtARedLightAndGoesOnGreen) {
  ExpertPlanner expert;
  expert.Reset(0);
  SetEgo(10.0, 8.0);
  stop_lines_.push_back({"tls", 0, "lane", {40.0, 1.75}, {40.0, -1.75}, 0.0});
  signals_ = {SignalState::kRed};
  EXPECT_GT(expert.Step(observation_).brake, 0.1);
  signals_ = {SignalState::kGreen};
  EXPECT_GT(expert.Step(observation_).throttle, 0.0);
}

TEST_F(ExpertTest, SteersLeftWhenRightOfTheRoute) {
  ExpertPlanner expert;
  expert.Reset(0);
  SetEgo(10.0, 5.0, -1.0);                          // one metre right of the centre line
  EXPECT_LT(expert.Step(observation_).steer, 0.0);  // CARLA: negative steer turns left
}

TEST_F(ExpertTest, LaneFollowDoesNotReactToACarAhead) {
  LaneFollowPlanner blind;
  blind.Reset(0);
  SetEgo(10.0, 5.0);
  ActorView car;
  car.id = ActorId{1};
  car.pose = {{20.0, 0.0}, 0.0};
  actors_.push_back(car);
  EXPECT_GT(blind.Step(observation_).throttle, 0.0);
}

// A parked car half in the ego lane on a two-way road: once held up behind it, the expert
// pulls out to the left when the oncoming lane is clear, and waits while a car comes.
TEST_F(ExpertTest, PassesAParkedCarOnlyWhenTheOncomingLaneIsClear) {
  ActorView parked;
  parked.id = ActorId{1};
  parked.pose = {{30.0, -1.0}, 0.0};
  parked.background = false;
  ActorView oncoming;
  oncoming.id = ActorId{2};
  oncoming.pose = {{70.0, 3.5}, std::numbers::pi};
  oncoming.velocity = {-13.89, 0.0};
  oncoming.background = true;

  const auto steer_after_holding = [&](const std::vector<ActorView>& actors) {
    ExpertPlanner expert;
    expert.Reset(0);
    actors_ = actors;
    SetEgo(15.0, 0.0);
    VehicleControl control;
    for (int tick = 0; tick < 60; ++tick) {  // 3 s stopped behind the car
      observation_.time = 0.05 * tick;
      control = expert.Step(observation_);
    }
    return control;
  };
  const VehicleControl clear = steer_after_holding({parked});
  EXPECT_LT(clear.steer, -0.05);  // CARLA: negative steer turns left
  EXPECT_GT(clear.throttle, 0.0);
  const VehicleControl busy = steer_after_holding({parked, oncoming});
  EXPECT_NEAR(busy.steer, 0.0, 1e-6);
  EXPECT_GT(busy.brake, 0.0);
}

TEST_F(ExpertTest, DoesNotSwerveAroundACarThatHasJustStopped) {
  ExpertPlanner expert;
  expert.Reset(0);
  ActorView stopped;
  stopped.id = ActorId{1};
  stopped.pose = {{25.0, 0.0}, 0.0};
  actors_ = {stopped};
  SetEgo(15.0, 0.0);
  observation_.time = 0.5;
  const VehicleControl control = expert.Step(observation_);
  EXPECT_NEAR(control.steer, 0.0, 1e-6);
  EXPECT_GT(control.brake, 0.0);
}

TEST_F(ExpertTest, StopsFullyAtAStopSignThenGoesOn) {
  std::vector<StopSign> signs{{"j/lane", {40.0, 0.0}, {1.5, 1.75}}};
  observation_.stop_signs = &signs;
  ExpertPlanner expert;
  expert.Reset(0);
  SetEgo(20.0, 8.0);
  EXPECT_GT(expert.Step(observation_).brake, 0.0);  // no leader, yet it slows for the sign
  // Standing at the sign: held for a moment, then released.
  observation_.time = 5.0;
  SetEgo(39.0, 0.0);
  EXPECT_EQ(expert.Step(observation_).throttle, 0.0);
  observation_.time = 6.0;
  const VehicleControl later = expert.Step(observation_);
  EXPECT_GT(later.throttle, 0.1);
  EXPECT_EQ(later.brake, 0.0);
}

TEST_F(ExpertTest, GivesWayToACarAboutToCrossItsPathButNotToOneThatHasCrossed) {
  ActorView car;
  car.id = ActorId{7};
  car.pose = {{45.0, -30.0}, std::numbers::pi / 2.0};  // coming from the right, 3 s away
  car.velocity = {0.0, 10.0};
  actors_ = {car};
  ExpertPlanner expert;
  expert.Reset(0);
  SetEgo(20.0, 8.0);  // reaches x = 45 in about 3 s too
  const VehicleControl control = expert.Step(observation_);
  EXPECT_GT(control.brake, 0.1);
  EXPECT_EQ(control.throttle, 0.0);

  ExpertPlanner other;
  other.Reset(0);
  actors_[0].pose = {{45.0, 12.0}, std::numbers::pi / 2.0};  // already across, going away
  EXPECT_GT(other.Step(observation_).throttle, 0.1);
}

TEST_F(ExpertTest, DoesNotGiveWayToACrossingCarItWillHavePassedLongBefore) {
  ActorView car;
  car.id = ActorId{7};
  car.pose = {{45.0, -80.0}, std::numbers::pi / 2.0};  // 8 s away from the ego's path
  car.velocity = {0.0, 10.0};
  actors_ = {car};
  ExpertPlanner expert;
  expert.Reset(0);
  SetEgo(20.0, 10.0);
  EXPECT_EQ(expert.Step(observation_).brake, 0.0);
}

TEST_F(ExpertTest, PassesASlowCyclistAtTheEdgeOfItsLane) {
  ActorView bike;
  bike.id = ActorId{3};
  bike.subtype = ActorSubtype::kBicycle;
  bike.pose = {{30.0, -0.9}, 0.0};
  bike.velocity = {3.0, 0.0};
  bike.length = 1.8;
  bike.width = 0.7;
  actors_ = {bike};
  ExpertPlanner expert;
  expert.Reset(0);
  SetEgo(15.0, 5.0);
  // Steers left (CARLA sign: negative) to pass instead of following at walking pace.
  EXPECT_LT(expert.Step(observation_).steer, -0.01);
}

// An emergency vehicle with its lights on closing in from behind in the ego's lane: the expert
// moves over to the left lane (steers left), unless a car there leaves no gap, and not for
// one with its lights off.
TEST_F(ExpertTest, MovesOverForAnEmergencyVehicleFromBehindWhenTheNextLaneHasAGap) {
  ActorView ambulance;
  ambulance.id = ActorId{1};
  ambulance.subtype = ActorSubtype::kEmergency;
  ambulance.lights_on = true;
  ambulance.pose = {{1.0, 0.0}, 0.0};  // 17 m behind
  ambulance.velocity = {20.0, 0.0};
  const auto steer_with = [&](const std::vector<ActorView>& actors) {
    ExpertPlanner expert;
    expert.Reset(0);
    SetEgo(18.0, 10.0);
    actors_ = actors;
    return expert.Step(observation_).steer;
  };
  EXPECT_LT(steer_with({ambulance}), -0.02);  // CARLA sign: negative is left
  ActorView beside;
  beside.id = ActorId{2};
  beside.pose = {{15.0, 3.5}, 0.0};
  beside.velocity = {10.0, 0.0};
  EXPECT_NEAR(steer_with({ambulance, beside}), 0.0, 1e-3);
  ActorView quiet = ambulance;
  quiet.lights_on = false;
  EXPECT_NEAR(steer_with({quiet}), 0.0, 1e-3);
  EXPECT_NEAR(steer_with({}), 0.0, 1e-3);
}

// Standing in a parking slot beside the route lane: the expert pulls out only when no car in
// that lane is beside it or about to reach it from behind.
TEST_F(ExpertTest, PullsOutOfAParkingSlotOnlyWhenTheLaneBesideAndBehindIsClear) {
  const auto throttle_with = [&](const std::vector<ActorView>& actors) {
    ExpertPlanner expert;
    expert.Reset(0);
    SetEgo(18.0, 0.0, -2.8);
    actors_ = actors;
    const VehicleControl control = expert.Step(observation_);
    return control.brake > 0.5 ? -control.brake : control.throttle;
  };
  EXPECT_GT(throttle_with({}), 0.1);
  ActorView car;
  car.id = ActorId{1};
  car.pose = {{18.0, 0.0}, 0.0};  // beside, starting off
  car.velocity = {1.0, 0.0};
  EXPECT_LT(throttle_with({car}), -0.5);
  car.pose = {{1.0, 0.0}, 0.0};  // 17 m behind at 10 m/s: there in about 1 s
  car.velocity = {10.0, 0.0};
  EXPECT_LT(throttle_with({car}), -0.5);
  car.velocity = {0.0, 0.0};  // standing there: no hurry
  EXPECT_GT(throttle_with({car}), 0.1);
}

// A slow car ahead in the lane used for the pass does not stop it when the ego is back in its
// lane before catching it up; one it would catch up does.
TEST_F(ExpertTest, PassesACyclistAheadOfASlowCarInTheNextLaneOnlyIfItCanBeBackFirst) {
  ActorView bike;
  bike.id = ActorId{3};
  bike.subtype = ActorSubtype::kBicycle;
  bike.pose = {{30.0, -0.9}, 0.0};
  bike.velocity = {3.0, 0.0};
  bike.length = 1.8;
  bike.width = 0.7;
  ActorView car;
  car.id = ActorId{4};
  car.pose = {{60.0, 3.5}, 0.0};
  car.velocity = {3.0, 0.0};
  const auto steer_with = [&](double car_x) {
    car.pose.position.x = car_x;
    actors_ = {bike, car};
    ExpertPlanner expert;
    expert.Reset(0);
    SetEgo(15.0, 5.0);
    return expert.Step(observation_).steer;
  };
  EXPECT_LT(steer_with(60.0), -0.01);
  EXPECT_NEAR(steer_with(40.0), 0.0, 1e-3);
}

TEST(PlannerRegistry, KnowsTheBuiltInsAndNamesThemWhenAskedForAnUnknownOne) {
  EXPECT_NE(MakePlanner("expert"), nullptr);
  try {
    MakePlanner("uniad");
    FAIL() << "an unknown planner must be refused";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("expert"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("uniad"), std::string::npos);
  }
}

}  // namespace
}  // namespace loopbench::agents
