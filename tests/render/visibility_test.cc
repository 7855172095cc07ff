// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The instance render's visibility ground truth: an actor in plain view is seen whole, one
// behind a truck is not seen at all, one partly behind it in part, and one behind the camera
// is outside that camera's image but in the rear camera's.
#include "loopbench/render/visibility.h"

#include <cmath>

#include <gtest/gtest.h>

#include "loopbench/common/error.h"
#include "loopbench/routes/towns.h"

namespace loopbench::render {
namespace {

class VisibilityTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    network_ =
        new routes::RoadNetwork(routes::RoadNetwork::Load(routes::ResolveTown("town01_grid")));
    renderer_ = new VisibilityRenderer(*network_);
  }
  static void TearDownTestSuite() {
    delete renderer_;
    delete network_;
  }

  // The ego in the middle of the longest straight driving lane, looking along it.
  void SetUp() override {
    const routes::Lane* best = nullptr;
    for (const routes::Lane& lane : network_->lanes()) {
      if (lane.type != routes::LaneType::kDriving || lane.internal || lane.shape.size() != 2)
        continue;
      if (best == nullptr || lane.length > best->length) best = &lane;
    }
    ASSERT_NE(best, nullptr);
    ASSERT_GT(best->length, 60.0);
    const Vec2 a = best->shape.front(), b = best->shape.back();
    frame_ = {a + (b - a) * 0.3, std::atan2(b.y - a.y, b.x - a.x)};
    snapshot_.ego.pose = frame_;
    for (CameraSpec camera : Bench2DriveCameraRig()) {
      camera.width = 400;
      camera.height = 225;
      rig_.push_back(camera);
    }
  }

  // An actor `ahead` m in front of the ego and `left` m to its left, along the lane.
  ActorView Actor(std::uint32_t id, ActorKind kind, double ahead, double left) const {
    ActorView actor;
    actor.id = ActorId{id};
    actor.kind = kind;
    actor.pose = {frame_.ToWorld({ahead, left}), frame_.heading};
    if (kind == ActorKind::kPedestrian) {
      actor.length = actor.width = 0.5;
      actor.height = 1.8;
    } else if (id == kTruck) {
      actor.subtype = ActorSubtype::kTruck;
      actor.length = 5.2;
      actor.width = 2.6;
      actor.height = 2.5;
    }
    return actor;
  }

  const ActorVisibility& Of(const std::vector<CameraVisibility>& result, const std::string& camera,
                            std::uint32_t id) const {
    for (const CameraVisibility& view : result) {
      if (view.camera != camera) continue;
      for (const ActorVisibility& actor : view.actors) {
        if (actor.id.value == id) return actor;
      }
    }
    ADD_FAILURE() << "no entry for actor " << id << " in " << camera;
    static const ActorVisibility kNone;
    return kNone;
  }

  static constexpr std::uint32_t kWalker = 7;
  static constexpr std::uint32_t kTruck = 9;
  static routes::RoadNetwork* network_;
  static VisibilityRenderer* renderer_;
  Pose2 frame_;
  SceneSnapshot snapshot_;
  std::vector<CameraSpec> rig_;
};

routes::RoadNetwork* VisibilityTest::network_ = nullptr;
VisibilityRenderer* VisibilityTest::renderer_ = nullptr;

TEST_F(VisibilityTest, AWalkerInPlainViewIsSeenWhole) {
  snapshot_.actors = {Actor(kWalker, ActorKind::kPedestrian, 15.0, 0.0)};
  const auto result = renderer_->Measure(snapshot_, rig_, {ActorId{kWalker}});
  ASSERT_EQ(result.size(), rig_.size());
  const ActorVisibility& front = Of(result, "CAM_FRONT", kWalker);
  EXPECT_GT(front.total_pixels, 100);
  EXPECT_EQ(front.visible_pixels, front.total_pixels);
  EXPECT_DOUBLE_EQ(front.fraction, 1.0);
  // Straight ahead is outside the rear camera's view.
  EXPECT_EQ(Of(result, "CAM_BACK", kWalker).total_pixels, 0);
}

TEST_F(VisibilityTest, AWalkerBehindATruckIsHiddenAndHalfBehindItHalfSeen) {
  snapshot_.actors = {Actor(kWalker, ActorKind::kPedestrian, 15.0, 0.0),
                      Actor(kTruck, ActorKind::kVehicle, 9.0, 0.0)};
  auto result = renderer_->Measure(snapshot_, rig_, {ActorId{kWalker}, ActorId{kTruck}});
  const ActorVisibility& hidden = Of(result, "CAM_FRONT", kWalker);
  EXPECT_GT(hidden.total_pixels, 100);
  EXPECT_EQ(hidden.visible_pixels, 0);
  EXPECT_EQ(hidden.fraction, 0.0);
  EXPECT_DOUBLE_EQ(Of(result, "CAM_FRONT", kTruck).fraction, 1.0);

  // The truck's left side on the line from the camera to the walker's middle (both on the
  // image's centre column): about half of the walker shows.
  snapshot_.actors[1] = Actor(kTruck, ActorKind::kVehicle, 9.0, -1.3);
  result = renderer_->Measure(snapshot_, rig_, {ActorId{kWalker}});
  const ActorVisibility& half = Of(result, "CAM_FRONT", kWalker);
  EXPECT_GT(half.fraction, 0.2);
  EXPECT_LT(half.fraction, 0.8);
}

TEST_F(VisibilityTest, ActorsBehindTheEgoShowInTheRearCameraOnly) {
  snapshot_.actors = {Actor(kWalker, ActorKind::kPedestrian, -12.0, 0.0)};
  const auto result = renderer_->Measure(snapshot_, rig_, {ActorId{kWalker}, ActorId{99}});
  EXPECT_EQ(Of(result, "CAM_FRONT", kWalker).total_pixels, 0);
  EXPECT_GT(Of(result, "CAM_BACK", kWalker).total_pixels, 50);
  EXPECT_DOUBLE_EQ(Of(result, "CAM_BACK", kWalker).fraction, 1.0);
  // An id that is not in the snapshot is left out.
  EXPECT_EQ(result.front().actors.size(), 1u);
}

TEST_F(VisibilityTest, ABadRigIsRefused) {
  std::vector<CameraSpec> bad = rig_;
  bad.front().width = 0;
  EXPECT_THROW(renderer_->Measure(snapshot_, bad, {}), InputError);
}

}  // namespace
}  // namespace loopbench::render
