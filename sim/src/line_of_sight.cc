// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/sim/line_of_sight.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "loopbench/common/error.h"

namespace loopbench::sim {

Footprint FootprintOf(const ActorView& actor) { return {actor.pose, actor.length, actor.width}; }

bool SegmentMeetsFootprint(Vec2 a, Vec2 b, const Footprint& box) {
  // Liang-Barsky clipping of the segment against the box, in the box's frame.
  const Vec2 p = box.pose.ToLocal(a);
  const Vec2 q = box.pose.ToLocal(b);
  const Vec2 d = q - p;
  const std::array<double, 2> half{0.5 * box.length, 0.5 * box.width};
  const std::array<double, 2> start{p.x, p.y};
  const std::array<double, 2> step{d.x, d.y};
  double t0 = 0.0, t1 = 1.0;
  for (std::size_t axis = 0; axis < 2; ++axis) {
    if (std::abs(step[axis]) < 1e-12) {
      if (std::abs(start[axis]) > half[axis]) return false;
      continue;
    }
    double ta = (-half[axis] - start[axis]) / step[axis];
    double tb = (half[axis] - start[axis]) / step[axis];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

namespace {

bool Contains(const Footprint& box, Vec2 point) {
  const Vec2 local = box.pose.ToLocal(point);
  return std::abs(local.x) <= 0.5 * box.length && std::abs(local.y) <= 0.5 * box.width;
}

}  // namespace

LineOfSight LineOfSightTo(Vec2 eye, const Footprint& target, std::span<const Footprint> occluders,
                          int samples_per_side) {
  LOOPBENCH_DEMAND(samples_per_side > 0);
  LineOfSight result;
  const double hl = 0.5 * target.length, hw = 0.5 * target.width;
  // Corners counter-clockwise in the target's frame; side k runs from corner k to k + 1.
  const std::array<Vec2, 4> corners{Vec2{hl, -hw}, Vec2{hl, hw}, Vec2{-hl, hw}, Vec2{-hl, -hw}};
  const std::array<Vec2, 4> outward{Vec2{1, 0}, Vec2{0, 1}, Vec2{-1, 0}, Vec2{0, -1}};
  const Vec2 eye_local = target.pose.ToLocal(eye);
  for (std::size_t side = 0; side < 4; ++side) {
    const Vec2 from = corners[side];
    const Vec2 to = corners[(side + 1) % 4];
    for (int k = 0; k < samples_per_side; ++k) {
      const double t = (k + 0.5) / samples_per_side;
      const Vec2 local = from + (to - from) * t;
      // A side faces the eye when the eye is on its outer side.
      if (Dot(eye_local - local, outward[side]) <= 0.0) continue;
      ++result.facing_samples;
      const Vec2 sample = target.pose.ToWorld(local);
      bool hidden = false;
      for (const Footprint& occluder : occluders) {
        if (Contains(occluder, eye)) continue;
        if (SegmentMeetsFootprint(eye, sample, occluder)) {
          hidden = true;
          break;
        }
      }
      if (!hidden) ++result.visible_samples;
    }
  }
  if (result.facing_samples > 0) {
    result.fraction = static_cast<double>(result.visible_samples) / result.facing_samples;
  }
  return result;
}

}  // namespace loopbench::sim
