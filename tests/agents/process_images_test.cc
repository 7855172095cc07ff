// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Camera images to an external planner with no copy: the renderer reads back straight into the
// planner's shared memory (CameraRenderer::RenderInto over Planner::ImageBuffers), and the
// Python planner reads exactly the bytes the renderer makes.
#include <array>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "loopbench/agents/process_planner.h"
#include "loopbench/render/camera_renderer.h"
#include "loopbench/routes/road_network.h"
#include "loopbench/routes/towns.h"

namespace loopbench::agents {
namespace {

std::string ChecksumPlanner() {
  return std::string(TEST_PYTHON) + " " + std::string(LOOPBENCH_SOURCE_DIR) +
         "/tests/agents/process_image_planner.py";
}

/// zlib's CRC-32 (what the planner computes with zlib.crc32), bit by bit from its definition.
std::uint32_t Crc32(const std::uint8_t* data, std::size_t size) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1u) != 0 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) c = table[(c ^ data[i]) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

/// "ID:CRC:BYTES" per camera, as the planner reports and as we expect from `images`.
std::string Expected(const std::vector<CameraImage>& images) {
  std::ostringstream out;
  for (const CameraImage& image : images) {
    if (out.tellp() > 0) out << ' ';
    out << image.id << ':' << Crc32(image.bgra.data(), image.bgra.size()) << ':'
        << image.bgra.size();
  }
  return out.str();
}

render::SceneSnapshot Northbound(double y) {
  render::SceneSnapshot snapshot;
  snapshot.ego.pose = {{205.25, y}, 0.5 * std::numbers::pi};  // s_c_1 of town01_grid
  return snapshot;
}

TEST(ProcessImages, SixRenderedCamerasReachThePythonPlannerByteForByteWithNoCopy) {
  const routes::RoadNetwork town = routes::RoadNetwork::Load(routes::ResolveTown("town01_grid"));
  render::CameraRenderer renderer(town, {});
  auto planner = MakeProcessPlanner(ChecksumPlanner());
  const std::vector<CameraSpec> rig = planner->sensors().cameras;
  ASSERT_EQ(rig.size(), 6u);
  EXPECT_EQ(rig[0].width, 1600);
  EXPECT_EQ(rig[0].height, 900);
  planner->Reset(0);
  const std::vector<std::span<std::byte>> buffers = planner->ImageBuffers();
  ASSERT_EQ(buffers.size(), rig.size());

  std::vector<RoutePoint> plan(2);
  plan[1].pose.position = {205.25, 150.0};
  Observation observation;
  observation.global_plan = &plan;
  std::vector<CameraImage> lent;
  // Two frames: the planner must read each tick's pixels, not the first ones again.
  for (const double y : {100.0, 60.0}) {
    const render::SceneSnapshot snapshot = Northbound(y);
    renderer.RenderInto(snapshot, rig, buffers, lent);
    ASSERT_EQ(lent.size(), rig.size());
    observation.cameras.clear();
    for (const CameraImage& image : lent) {
      EXPECT_TRUE(image.bgra.empty()) << image.id << ": the pixels belong in the planner's memory";
      observation.cameras.push_back(&image);
    }
    observation.ego = snapshot.ego;
    FillEgoSensors(observation);
    planner->Step(observation);
    // The same snapshot rendered the usual way, into the images' own vectors.
    const std::vector<CameraImage> reference = renderer.Render(snapshot, rig);
    EXPECT_EQ(ProcessPlannerDebug(*planner), Expected(reference)) << "frame at y = " << y;
  }
}

TEST(ProcessImages, ImagesThatComeWithPixelsAreStillCopiedIn) {
  // The path of harnesses that do not lend (unit tests, other callers): same bytes arrive.
  auto planner = MakeProcessPlanner("PLANNER_CAMERA_SIZE=8x4 " + ChecksumPlanner());
  const std::vector<CameraSpec> rig = planner->sensors().cameras;
  ASSERT_EQ(rig.size(), 6u);
  planner->Reset(0);
  std::vector<CameraImage> images(rig.size());
  Observation observation;
  for (std::size_t c = 0; c < rig.size(); ++c) {
    images[c].id = rig[c].id;
    images[c].width = 8;
    images[c].height = 4;
    for (int i = 0; i < 8 * 4 * 4; ++i) {
      images[c].bgra.push_back(static_cast<std::uint8_t>(i * 7 + static_cast<int>(c) * 31));
    }
    observation.cameras.push_back(&images[c]);
  }
  planner->Step(observation);
  EXPECT_EQ(ProcessPlannerDebug(*planner), Expected(images));
}

/// Writes a frame into the lent buffers as RenderInto would, and points the observation at
/// pixel-less images of the rig.
void LendFrame(const std::vector<CameraSpec>& rig, const std::vector<std::span<std::byte>>& buffers,
               int frame, std::vector<CameraImage>& images, Observation& observation) {
  images.assign(rig.size(), {});
  observation.cameras.clear();
  for (std::size_t c = 0; c < rig.size(); ++c) {
    images[c].id = rig[c].id;
    images[c].width = rig[c].width;
    images[c].height = rig[c].height;
    for (std::size_t i = 0; i < buffers[c].size(); ++i) {
      buffers[c][i] = static_cast<std::byte>(i * 13 + c * 7 + static_cast<std::size_t>(frame));
    }
    observation.cameras.push_back(&images[c]);
  }
}

/// As Expected, from the lent buffers.
std::string ExpectedLent(const std::vector<CameraSpec>& rig,
                         const std::vector<std::span<std::byte>>& buffers) {
  std::vector<CameraImage> copies(rig.size());
  for (std::size_t c = 0; c < rig.size(); ++c) {
    copies[c].id = rig[c].id;
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(buffers[c].data());
    copies[c].bgra.assign(bytes, bytes + buffers[c].size());
  }
  return Expected(copies);
}

TEST(ProcessImages, APlannerThatFailsWithLentImagesGivesItsStatusAndTheNextRouteSeesThemAgain) {
  ProcessPlannerOptions options;
  options.setup_timeout = 20.0;
  options.step_timeout = 1.0;
  struct Case {
    const char* mode;
    const char* says;
  };
  for (const Case& c : {Case{"exit", "exited with status 3"}, Case{"hang", "did not answer step 2"},
                        Case{"garbage", "malformed message"}}) {
    auto planner = MakeProcessPlanner(
        std::string("PLANNER_CAMERA_SIZE=16x8 PLANNER_FAIL=") + c.mode + " " + ChecksumPlanner(),
        options);
    const std::vector<CameraSpec> rig = planner->sensors().cameras;
    planner->Reset(0);
    const std::vector<std::span<std::byte>> buffers = planner->ImageBuffers();
    ASSERT_EQ(buffers.size(), rig.size()) << c.mode;
    std::vector<CameraImage> images;
    Observation observation;
    LendFrame(rig, buffers, 1, images, observation);
    planner->Step(observation);
    EXPECT_EQ(ProcessPlannerDebug(*planner), ExpectedLent(rig, buffers)) << c.mode;
    LendFrame(rig, buffers, 2, images, observation);
    std::string message = "(no error)";
    try {
      planner->Step(observation);
    } catch (const std::exception& error) {
      message = error.what();
    }
    EXPECT_NE(message.find(c.says), std::string::npos) << c.mode << ": " << message;
    // The next route starts the process again; the memory it lends is the same.
    planner->Reset(1);
    const std::vector<std::span<std::byte>> again = planner->ImageBuffers();
    ASSERT_EQ(again.size(), buffers.size()) << c.mode;
    for (std::size_t k = 0; k < again.size(); ++k) {
      EXPECT_EQ(again[k].data(), buffers[k].data()) << c.mode;
      EXPECT_EQ(again[k].size(), buffers[k].size()) << c.mode;
    }
    LendFrame(rig, buffers, 3, images, observation);
    planner->Step(observation);
    EXPECT_EQ(ProcessPlannerDebug(*planner), ExpectedLent(rig, buffers)) << c.mode;
  }
}

TEST(ProcessImages, ARigTheHarnessWillRefuseGetsNoBuffers) {
  EXPECT_TRUE(
      MakeProcessPlanner("PLANNER_CAMERA_SIZE=0x0 " + ChecksumPlanner())->ImageBuffers().empty());
}

}  // namespace
}  // namespace loopbench::agents
