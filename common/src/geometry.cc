// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include <algorithm>
#include <numbers>

#include "loopbench/common/route.h"
#include "loopbench/common/vec2.h"

namespace loopbench {

double WrapAngle(double angle) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double wrapped = std::fmod(angle + std::numbers::pi, kTwoPi);
  if (wrapped < 0.0) wrapped += kTwoPi;
  return wrapped - std::numbers::pi;
}

SegmentProjection ProjectOntoSegment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double length_squared = Dot(ab, ab);
  if (length_squared <= 0.0) return {a, 0.0};
  const double t = std::clamp(Dot(p - a, ab) / length_squared, 0.0, 1.0);
  return {a + ab * t, t};
}

namespace {
int Orientation(Vec2 a, Vec2 b, Vec2 c) {
  const double cross = Cross(b - a, c - a);
  return (cross > 0.0) - (cross < 0.0);
}
bool OnSegment(Vec2 a, Vec2 b, Vec2 p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}
}  // namespace

bool SegmentsIntersect(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
  const int o1 = Orientation(a0, a1, b0);
  const int o2 = Orientation(a0, a1, b1);
  const int o3 = Orientation(b0, b1, a0);
  const int o4 = Orientation(b0, b1, a1);
  if (o1 != o2 && o3 != o4) return true;
  return (o1 == 0 && OnSegment(a0, a1, b0)) || (o2 == 0 && OnSegment(a0, a1, b1)) ||
         (o3 == 0 && OnSegment(b0, b1, a0)) || (o4 == 0 && OnSegment(b0, b1, a1));
}

double DenseRoute::Length() const {
  double length = 0.0;
  for (size_t i = 1; i < points.size(); ++i) {
    length += Distance(points[i - 1].pose.position, points[i].pose.position);
  }
  return length;
}

}  // namespace loopbench
