// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include <numbers>

#include <gtest/gtest.h>

#include "loopbench/common/control.h"
#include "loopbench/common/pose2.h"
#include "loopbench/common/route.h"

namespace loopbench {
namespace {

TEST(WrapAngle, MapsIntoHalfOpenRange) {
  EXPECT_NEAR(WrapAngle(3.0 * std::numbers::pi), -std::numbers::pi, 1e-12);
  EXPECT_NEAR(WrapAngle(-3.5 * std::numbers::pi), 0.5 * std::numbers::pi, 1e-12);
  EXPECT_NEAR(WrapAngle(0.25), 0.25, 1e-15);
}

TEST(Pose2, LocalAndWorldFramesRoundTrip) {
  const Pose2 pose{{10.0, -4.0}, std::numbers::pi / 2.0};  // facing north
  const Vec2 ahead_and_left = pose.ToWorld({3.0, 1.0});
  EXPECT_NEAR(ahead_and_left.x, 9.0, 1e-12);  // left of north is west
  EXPECT_NEAR(ahead_and_left.y, -1.0, 1e-12);
  const Vec2 back = pose.ToLocal(ahead_and_left);
  EXPECT_NEAR(back.x, 3.0, 1e-12);
  EXPECT_NEAR(back.y, 1.0, 1e-12);
}

TEST(Segments, IntersectionAndProjection) {
  EXPECT_TRUE(SegmentsIntersect({0, 0}, {2, 2}, {0, 2}, {2, 0}));
  EXPECT_FALSE(SegmentsIntersect({0, 0}, {1, 0}, {0, 1}, {1, 1}));
  const auto projection = ProjectOntoSegment({5, 3}, {0, 0}, {10, 0});
  EXPECT_DOUBLE_EQ(projection.t, 0.5);
  EXPECT_DOUBLE_EQ(projection.point.y, 0.0);
}

TEST(DenseRoute, LengthIsSumOfSegments) {
  DenseRoute route;
  route.points = {{{{0, 0}, 0}}, {{{3, 4}, 0}}, {{{3, 10}, 0}}};
  EXPECT_DOUBLE_EQ(route.Length(), 11.0);
}

TEST(ValidateControl, RejectsNonFiniteAndOutOfRange) {
  EXPECT_NO_THROW(ValidateControl({0.5, 1.0, 0.0}));
  EXPECT_THROW(ValidateControl({std::nan(""), 0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(ValidateControl({1.5, 0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(ValidateControl({0.0, 0.0, -0.1}), std::invalid_argument);
}

}  // namespace
}  // namespace loopbench
