// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// CollisionTest (Bench2Drive's atomic_criteria.py) on the recorded contacts.
#include <string>

#include "criteria_internal.h"
#include "py_format.h"

namespace loopbench::metrics::internal {

namespace {
// type_id strings that Bench2Drive's own classification (substring tests for "static",
// "vehicle", "walker") would put in the same class.
const char* TypeId(ActorKind kind) {
  switch (kind) {
    case ActorKind::kVehicle:
      return "vehicle";
    case ActorKind::kPedestrian:
      return "walker.pedestrian";
    case ActorKind::kStatic:
      return "static";
  }
  return "static";
}
}  // namespace

CollisionCriterion::CollisionCriterion(const CriteriaParams& params) : params_(params) {}

void CollisionCriterion::Update(const TickRecord& tick) {
  // The sensor callbacks run first, against the filter state of the previous tick.
  for (const ContactEvent& contact : tick.contacts) {
    if (last_id_ && *last_id_ == contact.other) continue;
    if (last_location_ && Distance(contact.position, *last_location_) <= params_.collision_radius) {
      continue;
    }
    if (tick.ego.speed() < params_.collision_min_ego_speed) continue;

    last_tick_ = tick.tick;
    last_location_ = contact.position;
    // Bench2Drive's map-layout objects all have id 0 and are never id-filtered.
    if (contact.other_kind != ActorKind::kStatic) last_id_ = contact.other;

    std::string key;
    double coefficient = 1.0;
    switch (contact.other_kind) {
      case ActorKind::kVehicle:
        key = "collisions_vehicle";
        coefficient = params_.penalty_vehicle;
        break;
      case ActorKind::kPedestrian:
        key = "collisions_pedestrian";
        coefficient = params_.penalty_pedestrian;
        break;
      case ActorKind::kStatic:
        key = "collisions_layout";
        coefficient = params_.penalty_layout;
        break;
    }
    events_.push_back({key,
                       std::string("Agent collided against object with type=") +
                           TypeId(contact.other_kind) +
                           " and id=" + std::to_string(contact.other.value) + " at " +
                           LocationText(contact.position),
                       coefficient});
  }

  // Then the criterion's update() releases the filters.
  if (last_location_ &&
      Distance(tick.ego.pose.position, *last_location_) > params_.collision_radius) {
    last_location_.reset();
  }
  if (last_id_ && TickToSeconds(tick.tick - last_tick_) > params_.collision_same_actor_time) {
    last_id_.reset();
  }
}

}  // namespace loopbench::metrics::internal
