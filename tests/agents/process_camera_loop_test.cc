// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The example Python planner with a camera, through the real runner: ClosedLoop renders its
// CAM_FRONT straight into the planner's shared memory each tick (never a copy), the planner
// sees real pictures there, and it still drives the route with a turn to completion.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "loopbench/agents/process_planner.h"
#include "loopbench/runner/episode.h"
#include "loopbench/scenarios/suite.h"

namespace loopbench {
namespace {

/// Passes everything to the process planner and counts the steps whose image came in the lent
/// memory (no pixels of its own) and those whose image came with pixels (a copy).
class Counting final : public agents::Planner {
 public:
  explicit Counting(std::unique_ptr<agents::Planner> inner) : inner_(std::move(inner)) {}
  void Reset(std::uint64_t seed) override { inner_->Reset(seed); }
  VehicleControl Step(const agents::Observation& observation) override {
    for (const CameraImage* image : observation.cameras) ++(image->bgra.empty() ? lent : copied);
    return inner_->Step(observation);
  }
  bool privileged() const override { return inner_->privileged(); }
  SensorRequest sensors() const override { return inner_->sensors(); }
  std::vector<std::span<std::byte>> ImageBuffers() override { return inner_->ImageBuffers(); }
  const agents::Planner& inner() const { return *inner_; }

  int lent{0};
  int copied{0};

 private:
  std::unique_ptr<agents::Planner> inner_;
};

TEST(ProcessCameraLoop, ExamplePythonPlannerWithACameraDrivesARouteToCompletion) {
  const auto file = std::filesystem::temp_directory_path() / "loopbench_process_camera.yaml";
  std::ofstream(file) << "name: process_camera\ntown: town01_grid\nseed: 5\n"
                      << "background_vehicles: 0\nroutes:\n  - id: process_camera\n"
                      << "    keypoints: [[197, 170], [197, 40], [370, -3]]\n";
  const runner::PreparedEpisode episode = runner::PrepareSuite(scenarios::LoadSuite(file)).at(0);
  Counting planner(agents::MakeProcessPlanner(
      "PLANNER_CAMERAS=1 PLANNER_CAMERA_SIZE=160x90 " + std::string(TEST_PYTHON) + " " +
      std::string(LOOPBENCH_SOURCE_DIR) + "/examples/python_planner/planner.py"));
  ASSERT_EQ(planner.sensors().cameras.size(), 1u);
  const runner::EpisodeOutcome outcome = runner::RunEpisode(episode, planner);
  EXPECT_TRUE(outcome.failure_reason.empty()) << outcome.failure_reason;
  EXPECT_EQ(outcome.record.score_route, 100.0) << outcome.record.status;
  // Every tick's image was rendered into the planner's shared memory, none copied there.
  EXPECT_GT(planner.lent, 100);
  EXPECT_EQ(planner.copied, 0);

  // The last step's picture: a rendered town (sky, road, buildings), not the zeroed memory a
  // renderer that wrote elsewhere would have left.
  std::istringstream debug(agents::ProcessPlannerDebug(planner.inner()));
  std::string id;
  int darkest = -1, brightest = -1;
  debug >> id >> darkest >> brightest;
  EXPECT_EQ(id, "CAM_FRONT") << debug.str();
  EXPECT_GT(brightest - darkest, 60) << debug.str();
  EXPECT_GT(brightest, 100) << debug.str();
}

}  // namespace
}  // namespace loopbench
