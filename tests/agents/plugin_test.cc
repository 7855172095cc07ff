// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Shared-library plugins through MakePlanner: the example, the template, and the ways a
// plugin can be wrong.
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "loopbench/agents/planner.h"
#include "loopbench/agents/trajectory.h"
#include "loopbench/common/error.h"

namespace loopbench::agents {
namespace {

/// A straight global plan east along y = 0 and an ego on it.
class PluginTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (int i = 0; i <= 4; ++i) {
      RoutePoint p;
      p.pose = {{50.0 * i, 0.0}, 0.0};
      plan_.push_back(p);
    }
    observation_.global_plan = &plan_;
    observation_.target_point = {50.0, 0.0};
    SetEgo({10.0, 0.0}, 0.0);
  }
  void SetEgo(Vec2 position, double speed) {
    observation_.ego.pose = {position, 0.0};
    observation_.ego.velocity = {speed, 0.0};
    FillEgoSensors(observation_);
  }
  /// The message of the InputError MakePlanner throws for `spec`.
  static std::string LoadError(const std::string& spec) {
    try {
      MakePlanner(spec);
    } catch (const InputError& error) {
      return error.what();
    }
    return "(no error)";
  }

  std::vector<RoutePoint> plan_;
  Observation observation_;
};

TEST_F(PluginTest, ExamplePluginFollowsThePlanAndSteersBackToIt) {
  auto planner = MakePlanner(EXAMPLE_PLUGIN);
  EXPECT_FALSE(planner->privileged());
  EXPECT_TRUE(planner->sensors().cameras.empty());
  planner->Reset(7);
  VehicleControl c = planner->Step(observation_);
  EXPECT_GT(c.throttle, 0.2);
  EXPECT_NEAR(c.steer, 0.0, 1e-9);
  SetEgo({10.0, 2.0}, 5.0);  // 2 m left of the plan: steer right (positive)
  c = planner->Step(observation_);
  EXPECT_GT(c.steer, 0.05);
  SetEgo({10.0, -2.0}, 5.0);
  EXPECT_LT(planner->Step(observation_).steer, -0.05);
}

TEST_F(PluginTest, ExamplePluginConfigIsPassedAndBadConfigIsReported) {
  // speed=1: at 3 m/s it brakes.
  auto slow = MakePlanner(std::string(EXAMPLE_PLUGIN) + ":speed=1");
  slow->Reset(0);
  SetEgo({10.0, 0.0}, 3.0);
  EXPECT_GT(slow->Step(observation_).brake, 0.0);
  const std::string message = LoadError(std::string(EXAMPLE_PLUGIN) + ":fast");
  EXPECT_NE(message.find("speed=<m/s>"), std::string::npos) << message;
}

TEST_F(PluginTest, TemplatePluginBuildsAndDrivesByTrajectory) {
  auto planner = MakePlanner(TEMPLATE_PLUGIN);
  planner->Reset(1);
  // Its trajectory heads for the target point at 5 m/s; the PID controller accelerates.
  const VehicleControl c = planner->Step(observation_);
  EXPECT_DOUBLE_EQ(c.throttle, 0.75);
  EXPECT_NEAR(c.steer, 0.0, 1e-9);
}

TEST_F(PluginTest, TrajectoryActionGoesThroughBench2DrivesPid) {
  auto planner = MakePlanner(std::string(TEST_PLUGIN) + ":trajectory");
  planner->Reset(0);
  SetEgo({10.0, 0.0}, 4.9);
  // Waypoints 2.5 m apart: desired 5 m/s; error 0.1: 0.5 + 0.5 * 0.1 / 40 + 0.1 = 0.60125.
  EXPECT_NEAR(planner->Step(observation_).throttle, 0.60125, 1e-12);
}

TEST_F(PluginTest, MissingFileSaysSo) {
  const std::string message = LoadError("/nonexistent/planner.so");
  EXPECT_NE(message.find("no such plugin file"), std::string::npos) << message;
}

TEST_F(PluginTest, MissingEntrySymbolNamesTheSymbol) {
  const std::string message = LoadError(TEST_PLUGIN_NOENTRY);
  EXPECT_NE(message.find("loopbench_agent_entry"), std::string::npos) << message;
  EXPECT_NE(message.find("plugin_template"), std::string::npos) << message;
}

TEST_F(PluginTest, PluginBuiltAgainstAnOlderHeaderIsRefused) {
  const std::string message = LoadError(TEST_PLUGIN_OLD);
  EXPECT_NE(message.find("ABI version 0"), std::string::npos) << message;
  EXPECT_NE(message.find("rebuild"), std::string::npos) << message;
}

TEST_F(PluginTest, NotASharedLibraryIsReported) {
  const std::string message = LoadError(std::string(LOOPBENCH_SOURCE_DIR) + "/README.so");
  EXPECT_NE(message.find("no such plugin file"), std::string::npos) << message;
  // A file that exists but is no library.
  const std::string fake = ::testing::TempDir() + "loopbench_not_a_library.so";
  std::ofstream(fake) << "not ELF\n";
  const std::string not_elf = LoadError(fake);
  EXPECT_NE(not_elf.find("cannot load the plugin"), std::string::npos) << not_elf;
}

TEST_F(PluginTest, StepErrorBecomesAnExceptionWithThePluginsMessage) {
  auto planner = MakePlanner(std::string(TEST_PLUGIN) + ":fail_step=3");
  planner->Reset(0);
  planner->Step(observation_);
  planner->Step(observation_);
  try {
    planner->Step(observation_);
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("deliberate step failure at step 3"),
              std::string::npos)
        << error.what();
  }
  // Reset starts the plugin's route over: it runs again.
  planner->Reset(0);
  EXPECT_NO_THROW(planner->Step(observation_));
}

TEST_F(PluginTest, ResetErrorAndCameraRequestReachTheHarness) {
  auto failing = MakePlanner(std::string(TEST_PLUGIN) + ":fail_reset");
  EXPECT_THROW(failing->Reset(0), std::runtime_error);
  auto camera = MakePlanner(std::string(TEST_PLUGIN) + ":one_camera");
  ASSERT_EQ(camera->sensors().cameras.size(), 1u);
  EXPECT_EQ(camera->sensors().cameras[0].id, "CAM_FRONT");
  camera->Reset(0);
  EXPECT_THROW(camera->Step(observation_), std::runtime_error);  // no image given
  CameraImage image;
  image.id = "CAM_FRONT";
  image.width = 16;
  image.height = 9;
  image.bgra.assign(16 * 9 * 4, 100);
  observation_.cameras = {&image};
  EXPECT_NO_THROW(camera->Step(observation_));
}

}  // namespace
}  // namespace loopbench::agents
