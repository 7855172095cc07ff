// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Cameras in the closed loop: OSMesa images reach a camera-only planner on every tick, and
// `run --video` writes a video and infraction stills without changing the scores.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "loopbench/agents/planner.h"
#include "loopbench/runner/closed_loop.h"
#include "loopbench/runner/episode.h"
#include "loopbench/runner/suite_runner.h"
#include "loopbench/scenarios/suite.h"

namespace loopbench::runner {
namespace {

constexpr int kWidth = 320;  // small images keep the test to seconds
constexpr int kHeight = 180;

std::filesystem::path WriteSuite(const std::string& name, const std::string& routes_yaml) {
  const auto file = std::filesystem::temp_directory_path() / ("loopbench_" + name + ".yaml");
  std::ofstream(file) << "name: " << name
                      << "\ntown: town01_grid\nseed: 5\nbackground_vehicles: 0\nroutes:\n"
                      << routes_yaml;
  return file;
}

/// The built-in camera-lane planner with its CAM_FRONT at a small size. Throws (so the route
/// ends "Failed - Agent crashed") on a tick without a CAM_FRONT image of that size, or with
/// one of a single flat colour rather than a picture.
class SmallCameraLane : public agents::Planner {
 public:
  SmallCameraLane() : inner_(agents::MakePlanner("camera-lane")) {}
  bool privileged() const override { return false; }
  SensorRequest sensors() const override {
    SensorRequest request = inner_->sensors();
    for (CameraSpec& camera : request.cameras) {
      camera.width = kWidth;
      camera.height = kHeight;
    }
    return request;
  }
  void Reset(std::uint64_t seed) override { inner_->Reset(seed); }
  VehicleControl Step(const agents::Observation& observation) override {
    if (observation.cameras.size() != 1 || observation.cameras[0] == nullptr) {
      throw std::runtime_error("no CAM_FRONT image");
    }
    const CameraImage& image = *observation.cameras[0];
    if (image.id != "CAM_FRONT" || image.width != kWidth || image.height != kHeight ||
        image.bgra.size() != static_cast<std::size_t>(kWidth) * kHeight * 4) {
      throw std::runtime_error("CAM_FRONT image of the wrong size");
    }
    const auto [low, high] = std::minmax_element(image.bgra.begin(), image.bgra.end());
    if (*high - *low < 50) throw std::runtime_error("CAM_FRONT image is flat");
    return inner_->Step(observation);
  }

 private:
  std::unique_ptr<agents::Planner> inner_;
};

// Through RunSuite, so the GL context lives in a forked worker: a process that has created an
// OSMesa context (llvmpipe threads) must not fork workers afterwards.
TEST(CameraLoop, CameraLaneDrivesAStraightRouteOnRenderedImages) {
  const auto base = std::filesystem::temp_directory_path() / "loopbench_camera_lane";
  std::filesystem::remove_all(base);
  RunOptions options;
  options.suite =
      WriteSuite("camera_straight", "  - id: straight\n    keypoints: [[20, 197], [120, 197]]\n")
          .string();
  options.agent = "camera-lane";
  options.workers = 1;
  options.out_dir = base;
  options.make_planner = [](const std::string&) { return std::make_unique<SmallCameraLane>(); };
  std::string reasons;
  const RunSummary run = RunSuite(options, [&](const std::string& line) { reasons += line; });

  ASSERT_EQ(run.records.size(), 1u);
  const metrics::RouteRecord& record = run.records[0];
  EXPECT_EQ(record.status.rfind("Failed", 0), std::string::npos) << record.status << reasons;
  EXPECT_GT(record.score_route, 80.0) << reasons;
}

TEST(CameraLoop, VideoRunWritesAviAndInfractionStillsAndKeepsTheScores) {
  // lane-follow is blind: it drives into a car parked on its lane's centre 50 m on.
  const std::string route = "  - id: blocked\n    keypoints: [[20, 197], [90, 197]]\n";
  const auto plain = PrepareSuite(scenarios::LoadSuite(WriteSuite("camera_video", route)));
  ASSERT_EQ(plain.size(), 1u);
  Pose2 parked = plain[0].header.route.points.front().pose;
  for (const RoutePoint& point : plain[0].header.route.points) {
    if (std::abs(point.pose.position.x - 70.0) < std::abs(parked.position.x - 70.0))
      parked = point.pose;
  }
  const auto suite =
      WriteSuite("camera_video",
                 route + "    actors:\n      - {kind: vehicle, pose: [" +
                     std::to_string(parked.position.x) + ", " + std::to_string(parked.position.y) +
                     ", " + std::to_string(parked.heading * 180.0 / 3.14159265358979) + "]}\n");
  const auto base = std::filesystem::temp_directory_path() / "loopbench_camera_video";
  std::filesystem::remove_all(base);
  RunOptions options;
  options.suite = suite.string();
  options.agent = "lane-follow";
  options.workers = 1;
  options.out_dir = base / "plain";
  RunSuite(options);
  options.video = true;
  options.out_dir = base / "video";
  RunSuite(options);

  const auto routes = base / "video" / "routes";
  const auto avi = routes / "blocked.avi";
  ASSERT_TRUE(std::filesystem::exists(avi));
  EXPECT_GT(std::filesystem::file_size(avi), 10000u);
  std::ifstream in(avi, std::ios::binary);
  std::string magic(4, '\0');
  in.read(magic.data(), 4);
  EXPECT_EQ(magic, "RIFF");
  // Stills only for real infractions (named <route>_infraction_<tick>_<key>.png): the
  // collision with the parked car has one, the periodic min-speed entries none.
  int collision_stills = 0;
  for (const auto& file : std::filesystem::directory_iterator(routes)) {
    const std::string name = file.path().filename().string();
    if (file.path().extension() != ".png") continue;
    EXPECT_EQ(name.rfind("blocked_infraction_", 0), 0u) << name;
    EXPECT_EQ(name.find("min_speed"), std::string::npos) << name;
    if (name.find("_collisions_vehicle.png") != std::string::npos) ++collision_stills;
  }
  EXPECT_GE(collision_stills, 1);
  EXPECT_FALSE(std::filesystem::exists(base / "plain" / "routes" / "blocked.avi"));

  const auto read = [](const std::filesystem::path& file) {
    std::ifstream text(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(text), {});
  };
  const std::string plain_record = read(base / "plain" / "routes" / "blocked.json");
  ASSERT_FALSE(plain_record.empty());
  EXPECT_NE(plain_record.find("collisions_vehicle"), std::string::npos);
  EXPECT_EQ(read(routes / "blocked.json"), plain_record);
  EXPECT_EQ(read(base / "video" / "merged.json"), read(base / "plain" / "merged.json"));
}

}  // namespace
}  // namespace loopbench::runner
