// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// MinimumSpeedRouteTest (Bench2Drive: checkpoints=20, 'unused' penalty), the data of Efficiency.
#include "criteria_internal.h"
#include "py_format.h"

namespace loopbench::metrics::internal {

namespace {
// The window MinimumSpeedRouteTest uses for its own passed-waypoint index.
constexpr int kMinSpeedWindow = 2;
}  // namespace

MinSpeedCriterion::MinSpeedCriterion(const DenseRoute& route, const CriteriaParams&)
    : tracker_(route, kMinSpeedWindow),
      accum_meters_(AccumulatedMeters(route)),
      checkpoint_distance_(accum_meters_.back() / kCheckpoints) {}

CriterionEvent MinSpeedCriterion::CheckpointEvent() const {
  std::string value = "100";  // Python's int 100 when there is nothing to compare.
  if (speed_points_ > 0 && background_speed_sum_ != 0.0) {
    const double ego_mean = ego_speed_sum_ / speed_points_;
    const double background_mean = background_speed_sum_ / speed_points_;
    value = PyFloat(PyRound(ego_mean / background_mean * 100.0, 2));
  }
  return {"min_speed_infractions",
          "Average speed is " + value + "% of the surrounding traffic's one", 1.0};
}

void MinSpeedCriterion::Update(const TickRecord& tick) {
  tracker_.Update(tick.ego.pose.position);
  const double reached = accum_meters_[tracker_.index()];
  if (reached - current_distance_ > checkpoint_distance_) {
    events_.push_back(CheckpointEvent());
    current_distance_ = reached;
    ego_speed_sum_ = 0.0;
    background_speed_sum_ = 0.0;
    speed_points_ = 0;
  }
  if (tick.background_vehicle_count > 0) {
    background_speed_sum_ += tick.background_mean_speed;
    ego_speed_sum_ += tick.ego.speed();
    ++speed_points_;
  }
}

std::optional<CriterionEvent> MinSpeedCriterion::TerminationEvent() const {
  if (accum_meters_[tracker_.index()] / accum_meters_.back() > 0.95) return CheckpointEvent();
  return std::nullopt;
}

}  // namespace loopbench::metrics::internal
