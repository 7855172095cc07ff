// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// External-process planners: the protocol, images through shared memory, and every way the
// process can fail (each must end in an exception with a message, never a hang).
#include "loopbench/agents/process_planner.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "loopbench/common/error.h"

namespace loopbench::agents {
namespace {

std::string EchoCommand(const std::string& mode) {
  return std::string(TEST_PYTHON) + " " + std::string(LOOPBENCH_SOURCE_DIR) +
         "/tests/agents/echo_planner.py " + mode;
}

ProcessPlannerOptions Quick() {
  ProcessPlannerOptions options;
  options.setup_timeout = 10.0;
  options.step_timeout = 1.0;
  return options;
}

class ProcessPlannerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (int i = 0; i <= 2; ++i) {
      RoutePoint p;
      p.pose = {{50.0 * i, 0.0}, 0.0};
      plan_.push_back(p);
    }
    observation_.global_plan = &plan_;
    observation_.target_point = {50.0, 0.0};
    FillEgoSensors(observation_);
  }
  /// The message of what `body` throws, or "(no error)".
  template <typename Body>
  static std::string ErrorOf(Body&& body) {
    try {
      body();
    } catch (const std::exception& error) {
      return error.what();
    }
    return "(no error)";
  }

  std::vector<RoutePoint> plan_;
  Observation observation_;
};

TEST_F(ProcessPlannerTest, ControlsComeBackAndTheGlobalPlanIsSentOncePerRoute) {
  auto planner = MakeProcessPlanner(EchoCommand("echo"), Quick());
  EXPECT_FALSE(planner->privileged());
  EXPECT_TRUE(planner->sensors().cameras.empty());
  for (int route = 0; route < 2; ++route) {
    planner->Reset(static_cast<std::uint64_t>(route));
    observation_.tick = 250;
    VehicleControl c = planner->Step(observation_);
    EXPECT_DOUBLE_EQ(c.throttle, 0.25);  // tick / 1000: the observation arrived
    EXPECT_DOUBLE_EQ(c.brake, 1.0);      // it had the plan on the route's first step
    c = planner->Step(observation_);
    EXPECT_DOUBLE_EQ(c.brake, 0.0);
  }
}

TEST_F(ProcessPlannerTest, TrajectoryRepliesGoThroughBench2DrivesPid) {
  auto planner = MakeProcessPlanner(EchoCommand("traj"), Quick());
  planner->Reset(0);
  observation_.ego.velocity = {4.9, 0.0};
  FillEgoSensors(observation_);
  // As for plugins: desired 5 m/s, error 0.1: throttle 0.60125.
  EXPECT_NEAR(planner->Step(observation_).throttle, 0.60125, 1e-12);
}

TEST_F(ProcessPlannerTest, CameraImagesCrossThroughSharedMemory) {
  auto planner = MakeProcessPlanner(EchoCommand("cameras"), Quick());
  const SensorRequest request = planner->sensors();
  ASSERT_EQ(request.cameras.size(), 2u);
  EXPECT_EQ(request.cameras[0].id, "A");
  EXPECT_EQ(request.cameras[0].width, 8);
  EXPECT_EQ(request.cameras[1].height, 2);
  CameraImage a, b;
  a.id = "A";
  a.width = 8;
  a.height = 4;
  a.bgra.assign(8 * 4 * 4, 7);
  b.id = "B";
  b.width = 4;
  b.height = 2;
  b.bgra.assign(4 * 2 * 4, 0);
  b.bgra[0] = 204;  // pixel (0, 0) blue of the second image: steer = 204 / 255 - 0.5 = 0.3
  observation_.cameras = {&a, &b};
  planner->Reset(0);
  EXPECT_NEAR(planner->Step(observation_).steer, 0.3, 1e-12);
  b.bgra[0] = 51;  // the next frame's pixels, not the first one's: -0.3
  EXPECT_NEAR(planner->Step(observation_).steer, -0.3, 1e-12);
}

TEST_F(ProcessPlannerTest, HangPastTheStepTimeoutIsKilledAndTheNextRouteRestartsIt) {
  auto planner = MakeProcessPlanner(EchoCommand("hang"), Quick());
  planner->Reset(0);
  planner->Step(observation_);
  planner->Step(observation_);
  const std::string message = ErrorOf([&] { planner->Step(observation_); });
  EXPECT_NE(message.find("did not answer step 3"), std::string::npos) << message;
  EXPECT_NE(message.find("within 1 s"), std::string::npos) << message;
  // The next route gets a fresh process.
  planner->Reset(1);
  EXPECT_NO_THROW(planner->Step(observation_));
}

TEST_F(ProcessPlannerTest, ExceptionInThePlannerIsReportedWithItsTraceback) {
  auto planner = MakeProcessPlanner(EchoCommand("crash"), Quick());
  planner->Reset(0);
  planner->Step(observation_);
  planner->Step(observation_);
  const std::string message = ErrorOf([&] { planner->Step(observation_); });
  EXPECT_NE(message.find("deliberate crash"), std::string::npos) << message;
  // The process itself is fine: it goes on.
  EXPECT_NO_THROW(planner->Step(observation_));
}

TEST_F(ProcessPlannerTest, DyingMidProtocolGivesItsExitStatus) {
  auto planner = MakeProcessPlanner(EchoCommand("exit"), Quick());
  planner->Reset(0);
  planner->Step(observation_);
  planner->Step(observation_);
  const std::string message = ErrorOf([&] { planner->Step(observation_); });
  EXPECT_NE(message.find("exited with status 3"), std::string::npos) << message;
  EXPECT_NE(message.find("step 3"), std::string::npos) << message;
}

TEST_F(ProcessPlannerTest, NanIsRefusedWithAMessage) {
  auto planner = MakeProcessPlanner(EchoCommand("nan"), Quick());
  planner->Reset(0);
  planner->Step(observation_);
  planner->Step(observation_);
  const std::string message = ErrorOf([&] { planner->Step(observation_); });
  EXPECT_NE(message.find("non-finite"), std::string::npos) << message;
}

TEST_F(ProcessPlannerTest, MalformedMessageSaysSoAndPointsToTheProtocol) {
  auto planner = MakeProcessPlanner(EchoCommand("garbage"), Quick());
  planner->Reset(0);
  planner->Step(observation_);
  planner->Step(observation_);
  const std::string message = ErrorOf([&] { planner->Step(observation_); });
  EXPECT_NE(message.find("malformed message"), std::string::npos) << message;
  EXPECT_NE(message.find("planner_protocol.md"), std::string::npos) << message;
}

TEST_F(ProcessPlannerTest, CommandThatDoesNotStartIsBadInput) {
  const std::string message =
      ErrorOf([] { MakeProcessPlanner("definitely-not-a-loopbench-command", Quick()); });
  EXPECT_NE(message.find("did not start"), std::string::npos) << message;
  EXPECT_NE(message.find("127"), std::string::npos) << message;
  EXPECT_THROW(MakePlanner("cmd:definitely-not-a-loopbench-command"), InputError);
  EXPECT_THROW(MakePlanner("cmd:   "), InputError);
}

TEST_F(ProcessPlannerTest, SilentOrWrongProtocolProcessesAreRefusedWithoutAHang) {
  ProcessPlannerOptions options = Quick();
  options.setup_timeout = 1.0;
  const std::string silent = ErrorOf([&] { MakeProcessPlanner(EchoCommand("silent"), options); });
  EXPECT_NE(silent.find("did not answer the hello within 1 s"), std::string::npos) << silent;
  // A full set-up timeout here: under load, Python's start-up alone can take a second.
  const std::string old = ErrorOf([&] { MakeProcessPlanner(EchoCommand("oldproto"), Quick()); });
  EXPECT_NE(old.find("protocol version 99"), std::string::npos) << old;
}

}  // namespace
}  // namespace loopbench::agents
