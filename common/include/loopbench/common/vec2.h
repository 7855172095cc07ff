// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cmath>

namespace loopbench {

/// A point or vector in the world frame (x east, y north), metres unless stated otherwise.
struct Vec2 {
  double x{0.0};
  double y{0.0};

  constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
  constexpr Vec2 operator-() const { return {-x, -y}; }
  constexpr bool operator==(const Vec2&) const = default;
};

constexpr double Dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
/// z component of the 3D cross product; positive when b is counter-clockwise of a.
constexpr double Cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double Norm(Vec2 a) { return std::hypot(a.x, a.y); }
inline double Distance(Vec2 a, Vec2 b) { return Norm(a - b); }
/// Unit vector at `heading` radians counter-clockwise from +x.
inline Vec2 UnitVector(double heading) { return {std::cos(heading), std::sin(heading)}; }
/// The vector rotated 90 degrees counter-clockwise (to the left).
constexpr Vec2 LeftNormal(Vec2 a) { return {-a.y, a.x}; }

/// Wraps an angle in radians to [-pi, pi). The one place angles are wrapped.
double WrapAngle(double angle);

/// Closest point to `p` on segment [a, b], and the segment parameter t in [0, 1].
struct SegmentProjection {
  Vec2 point;
  double t{0.0};
};
SegmentProjection ProjectOntoSegment(Vec2 p, Vec2 a, Vec2 b);

/// True when segments [a0, a1] and [b0, b1] intersect (touching counts).
bool SegmentsIntersect(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1);

}  // namespace loopbench
