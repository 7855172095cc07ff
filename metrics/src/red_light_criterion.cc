// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// RunningRedLightTest (Bench2Drive's atomic_criteria.py) on the header's stop lines.
#include "criteria_internal.h"
#include "py_format.h"

namespace loopbench::metrics::internal {

RedLightCriterion::RedLightCriterion(const std::vector<StopLine>& stop_lines,
                                     const CriteriaParams& params)
    : stop_lines_(stop_lines), coefficient_(params.penalty_red_light) {}

void RedLightCriterion::Update(const TickRecord& tick) {
  const Pose2& pose = tick.ego.pose;
  const double half_length = tick.ego.length / 2.0;
  // The "tail": from -0.8 extent to -(extent + 1) m behind the centre, along the heading.
  const Vec2 tail_close = pose.ToWorld({-0.8 * half_length, 0.0});
  const Vec2 tail_far = pose.ToWorld({-half_length - 1.0, 0.0});
  const Vec2 ego_direction = pose.Forward();

  for (std::size_t i = 0; i < stop_lines_.size(); ++i) {
    const StopLine& line = stop_lines_[i];
    // One physical line per (signal, lane): several links of one lane share it, and Bench2Drive
    // counts a light once per crossing, as its `_last_red_light_id` check does.
    const std::string key = line.signal_id + "|" + line.lane_id;
    if (last_red_line_ == key) continue;
    if (tick.signals[i] != SignalState::kRed) continue;
    if (Dot(ego_direction, UnitVector(line.lane_heading)) <= 0.0) continue;
    if (!SegmentsIntersect(tail_close, tail_far, line.left, line.right)) continue;
    const Vec2 centre = (line.left + line.right) * 0.5;
    events_.push_back({"red_light",
                       "Agent ran a red light " + line.signal_id + " at " + LocationText(centre),
                       coefficient_});
    last_red_line_ = key;
  }
}

}  // namespace loopbench::metrics::internal
