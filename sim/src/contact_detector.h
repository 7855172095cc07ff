// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <memory>
#include <vector>

#include "loopbench/common/ids.h"
#include "loopbench/common/pose2.h"

namespace loopbench::sim {

// The public sim::Footprint (line_of_sight.h) is another type: this one lives in an inline
// namespace so that the two never share a mangled name (std::vector<Footprint> code of one
// was linked into the other and corrupted memory).
inline namespace contact {

/// A box footprint handed to the contact detector: centre pose and size, metres.
struct Footprint {
  ActorId id;  ///< Null for the ego.
  ActorKind kind{ActorKind::kVehicle};
  Pose2 pose;
  double length{0.0};
  double width{0.0};
};

}  // namespace contact

/// Finds the overlaps of the ego with other actors that began since the last Update. The only
/// place that knows Box2D. Not thread-safe.
class ContactDetector {
 public:
  /// `origin` (world frame) is subtracted from every pose before it reaches Box2D's floats.
  explicit ContactDetector(Vec2 origin);
  ~ContactDetector();
  ContactDetector(const ContactDetector&) = delete;
  ContactDetector& operator=(const ContactDetector&) = delete;

  /// Moves the ego and every actor to the given footprints (actors missing from `actors` are
  /// removed, new ones added) and returns the ids of actors whose overlap with the ego began
  /// now, sorted. An overlap that persists is reported once, again only after it ended.
  std::vector<ActorId> Update(const Footprint& ego, const std::vector<Footprint>& actors);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace loopbench::sim
