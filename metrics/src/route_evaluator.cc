// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// RouteEvaluator: Bench2Drive's route criteria and statistics_manager's scoring, fed tick by tick.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "loopbench/common/error.h"
#include "loopbench/metrics/criteria.h"

#include "criteria_internal.h"
#include "py_format.h"

namespace loopbench::metrics {

namespace {
constexpr int kLengthDigits = 3;  // statistics_manager's ROUND_DIGITS.
constexpr int kScoreDigits = 6;   // ROUND_DIGITS_SCORE.

std::string TraceName(const TraceHeader& header) {
  return header.route_id.empty() ? std::string("<trace>") : "trace " + header.route_id;
}

const TraceHeader& ValidatedHeader(const TraceHeader& header) {
  if (header.route.points.size() < 2 || !(header.route.Length() > 0.0)) {
    throw InputError(TraceName(header), "route",
                     "the dense route needs at least 2 points and a positive length");
  }
  for (std::size_t i = 0; i < header.route.points.size(); ++i) {
    const Pose2& pose = header.route.points[i].pose;
    if (!std::isfinite(pose.position.x) || !std::isfinite(pose.position.y) ||
        !std::isfinite(pose.heading)) {
      throw InputError(TraceName(header), "route point " + std::to_string(i), "is not finite");
    }
  }
  return header;
}
}  // namespace

struct RouteEvaluator::Impl {
  Impl(const TraceHeader& header, const CriteriaParams& params)
      : header_(ValidatedHeader(header)),
        params_(params),
        route_length_(header.route.Length()),
        completion_(header.route, params),
        deviation_(header.route, params),
        blocked_(params),
        collisions_(params),
        red_lights_(header.stop_lines, params),
        min_speed_(header.route, params) {}

  TraceHeader header_;
  CriteriaParams params_;
  double route_length_;
  internal::RouteCompletionCriterion completion_;
  internal::RouteDeviationCriterion deviation_;
  internal::BlockedCriterion blocked_;
  internal::CollisionCriterion collisions_;
  internal::RedLightCriterion red_lights_;
  internal::MinSpeedCriterion min_speed_;
  Tick tick_count_{0};
  EndReason end_reason_{EndReason::kNone};
};

RouteEvaluator::RouteEvaluator(const TraceHeader& header, const CriteriaParams& params)
    : impl_(std::make_unique<Impl>(header, params)) {}
RouteEvaluator::~RouteEvaluator() = default;
RouteEvaluator::RouteEvaluator(RouteEvaluator&&) noexcept = default;

EndReason RouteEvaluator::Update(const TickRecord& tick) {
  Impl& s = *impl_;
  if (s.end_reason_ != EndReason::kNone) return s.end_reason_;
  const std::string place = "tick " + std::to_string(tick.tick);
  if (tick.signals.size() != s.header_.stop_lines.size()) {
    throw InputError(TraceName(s.header_), place,
                     "has " + std::to_string(tick.signals.size()) + " signal states for " +
                         std::to_string(s.header_.stop_lines.size()) + " stop lines");
  }
  const EgoState& ego = tick.ego;
  if (!std::isfinite(ego.pose.position.x) || !std::isfinite(ego.pose.position.y) ||
      !std::isfinite(ego.pose.heading) || !std::isfinite(ego.velocity.x) ||
      !std::isfinite(ego.velocity.y) || !std::isfinite(tick.background_mean_speed)) {
    throw InputError(TraceName(s.header_), place, "ego state or background speed is not finite");
  }
  ++s.tick_count_;

  // Criteria in the order Bench2Drive's RouteScenario creates them.
  s.collisions_.Update(tick);
  s.red_lights_.Update(tick);
  s.min_speed_.Update(tick);
  const bool deviated = s.deviation_.Update(ego.pose.position);
  const bool completed = s.completion_.Update(ego.pose.position);
  const bool blocked = s.blocked_.Update(tick);

  if (completed) {
    s.end_reason_ = EndReason::kCompleted;
  } else if (blocked) {
    s.end_reason_ = EndReason::kBlocked;  // Bench2Drive: the last failure message wins.
  } else if (deviated) {
    s.end_reason_ = EndReason::kDeviated;
  } else if (s.tick_count_ > s.params_.max_ticks) {
    s.end_reason_ = EndReason::kTickLimit;
  }
  return s.end_reason_;
}

double RouteEvaluator::route_completion() const { return impl_->completion_.route_completion(); }

RouteRecord RouteEvaluator::Finish(const std::string& status_override) const {
  const Impl& s = *impl_;
  RouteRecord record;
  record.route_id = s.header_.route_id;
  for (const char* key : kInfractionKeys) record.infractions[key];

  std::vector<internal::CriterionEvent> events;
  const auto append = [&events](const std::vector<internal::CriterionEvent>& more) {
    events.insert(events.end(), more.begin(), more.end());
  };
  append(s.collisions_.events());
  append(s.red_lights_.events());
  append(s.min_speed_.events());
  if (auto last = s.min_speed_.TerminationEvent()) events.push_back(*last);
  append(s.deviation_.events());
  append(s.blocked_.events());

  double penalty = 1.0;
  for (const internal::CriterionEvent& event : events) {
    penalty *= event.coefficient;
    record.infractions[event.key].push_back(event.message);
  }
  const double score_route = s.completion_.route_completion();
  record.score_route = internal::PyRound(score_route, kScoreDigits);
  record.score_penalty = internal::PyRound(penalty, kScoreDigits);
  record.score_composed = internal::PyRound(std::max(score_route * penalty, 0.0), kScoreDigits);

  if (!status_override.empty()) {
    record.status = status_override;
  } else if (s.completion_.completed()) {
    record.status = events.empty() ? "Perfect" : "Completed";
  } else {
    record.status = "Failed";
    switch (s.end_reason_) {
      case EndReason::kBlocked:
        record.status += " - Agent got blocked";
        break;
      case EndReason::kDeviated:
        record.status += " - Agent deviated from the route";
        break;
      case EndReason::kTickLimit:
        record.status += " - TickRuntime";
        break;
      case EndReason::kNone:
      case EndReason::kCompleted:
        break;
    }
  }
  record.duration_game = internal::PyRound(TickToSeconds(s.tick_count_), kLengthDigits);
  record.route_length = internal::PyRound(s.route_length_, kLengthDigits);
  return record;
}

RouteRecord EvaluateTrace(const Trace& trace, const CriteriaParams& params) {
  RouteEvaluator evaluator(trace.header, params);
  for (const TickRecord& tick : trace.ticks) {
    if (evaluator.Update(tick) != EndReason::kNone) break;
  }
  return evaluator.Finish();
}

}  // namespace loopbench::metrics
