// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// 2D line of sight on the ground plane: which part of an actor's footprint a camera position
// can see past the footprints of the other actors. Pure geometry; heights are ignored, so every
// occluder counts as taller than the camera (true for DOS's 2.5 m trucks and 1.6 m cameras).
#pragma once

#include <span>

#include "loopbench/common/pose2.h"
#include "loopbench/common/world_view.h"

namespace loopbench::sim {

/// An oriented rectangle on the ground: centre pose, length along the heading, width, metres.
struct Footprint {
  Pose2 pose;
  double length{0.0};
  double width{0.0};
};

/// The footprint of an actor as the world gives it.
Footprint FootprintOf(const ActorView& actor);

/// What a line-of-sight query found.
struct LineOfSight {
  int facing_samples{0};   ///< Outline samples on the sides that face the eye.
  int visible_samples{0};  ///< Of those, the ones no occluder hides.
  /// visible / facing, 0 when the eye is inside the target (nothing faces it).
  double fraction{0.0};
};

/// Samples `samples_per_side` points evenly along each side of `target`'s outline, keeps the
/// ones on the sides facing `eye` (the target hides its own far sides) and casts a straight
/// ray from `eye` to each: a sample is visible when no footprint in `occluders` meets the ray.
/// An occluder that contains `eye` is ignored (the ego's own body).
LineOfSight LineOfSightTo(Vec2 eye, const Footprint& target, std::span<const Footprint> occluders,
                          int samples_per_side = 8);

/// Whether the segment from `a` to `b` meets the (closed) footprint.
bool SegmentMeetsFootprint(Vec2 a, Vec2 b, const Footprint& box);

}  // namespace loopbench::sim
