// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// RouteEvaluator: Bench2Drive's route criteria and statistics_manager's scoring, fed tick by tick.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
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

CriteriaParams Bench2DriveProfile() { return CriteriaParams{}; }

CriteriaParams DosProfile() {
  CriteriaParams params;
  params.profile = "dos";
  params.blocked_time = 180.0;
  params.max_ticks = std::numeric_limits<Tick>::max();  // Leaderboard 1.0 has no tick limit
  params.min_speed_checkpoints = false;
  params.route_timeout = RouteTimeoutRule::kPerMetre;
  params.route_timeout_per_metre = 0.8;
  params.route_timeout_offset = 5.0;
  params.scenario_trigger_distance = 1.5;
  return params;
}

CriteriaParams ProfileByName(const std::string& name, const std::string& where) {
  if (name == "bench2drive") return Bench2DriveProfile();
  if (name == "dos") return DosProfile();
  throw InputError(where, name, "unknown criteria profile (known: bench2drive, dos)");
}

namespace {
/// A criterion's event list with the tick and ego position each event appeared at.
struct StampedEvents {
  const std::vector<internal::CriterionEvent>* events{nullptr};
  std::vector<std::pair<Tick, Vec2>> stamps;

  void Stamp(const TickRecord& tick) {
    while (stamps.size() < events->size()) stamps.emplace_back(tick.tick, tick.ego.pose.position);
  }
};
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
        min_speed_(header.route, params),
        outside_lanes_(header.route, params),
        stop_signs_(header.stop_signs, params),
        scenario_(params),
        route_timeout_(header.route, params) {
    // Bench2Drive's order of criteria, which is the order of the record's messages.
    stamped_ = {{&collisions_.events(), {}}, {&red_lights_.events(), {}},
                {&stop_signs_.events(), {}}, {&min_speed_.events(), {}},
                {&deviation_.events(), {}},  {&blocked_.events(), {}},
                {&scenario_.events(), {}},   {&route_timeout_.events(), {}}};
  }

  TraceHeader header_;
  CriteriaParams params_;
  double route_length_;
  internal::RouteCompletionCriterion completion_;
  internal::RouteDeviationCriterion deviation_;
  internal::BlockedCriterion blocked_;
  internal::CollisionCriterion collisions_;
  internal::RedLightCriterion red_lights_;
  internal::MinSpeedCriterion min_speed_;
  internal::OutsideRouteLanesCriterion outside_lanes_;
  internal::StopSignCriterion stop_signs_;
  internal::ScenarioCriteria scenario_;
  internal::RouteTimeoutCriterion route_timeout_;
  std::vector<StampedEvents> stamped_;
  Tick tick_count_{0};
  Tick last_tick_{0};
  Vec2 last_position_;
  EndReason end_reason_{EndReason::kNone};

  /// Every event with its stamp, in the record's order (termination events last-tick stamped).
  std::vector<InfractionDetail> AllEvents() const {
    std::vector<InfractionDetail> all;
    const auto add = [&all](const internal::CriterionEvent& event, Tick tick, Vec2 position) {
      all.push_back({event.key, event.message, event.coefficient, tick, position});
    };
    if (auto outside = outside_lanes_.TerminationEvent()) {
      add(*outside, last_tick_, last_position_);
    }
    for (std::size_t c = 0; c < stamped_.size(); ++c) {
      const StampedEvents& list = stamped_[c];
      for (std::size_t i = 0; i < list.events->size(); ++i) {
        add((*list.events)[i], list.stamps[i].first, list.stamps[i].second);
      }
      if (list.events == &min_speed_.events() && params_.min_speed_checkpoints) {
        if (auto last = min_speed_.TerminationEvent()) add(*last, last_tick_, last_position_);
      }
      if (list.events == &scenario_.events()) {
        for (const auto& event : scenario_.TerminationEvents()) {
          add(event, last_tick_, last_position_);
        }
      }
    }
    return all;
  }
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
  if (tick.scenario_timeouts < 0) {
    throw InputError(TraceName(s.header_), place, "has a negative scenario timeout count");
  }
  ++s.tick_count_;
  s.last_tick_ = tick.tick;
  s.last_position_ = ego.pose.position;

  // Criteria in the order Bench2Drive's RouteScenario creates them.
  s.outside_lanes_.Update(tick);
  s.collisions_.Update(tick);
  s.red_lights_.Update(tick);
  s.stop_signs_.Update(tick);
  if (s.params_.min_speed_checkpoints) s.min_speed_.Update(tick);
  const bool deviated = s.deviation_.Update(ego.pose.position);
  const bool completed = s.completion_.Update(ego.pose.position);
  const bool blocked = s.blocked_.Update(tick);
  s.scenario_.Update(tick);
  const bool timed_out = s.route_timeout_.Update(tick);
  for (StampedEvents& list : s.stamped_) list.Stamp(tick);

  if (completed) {
    s.end_reason_ = EndReason::kCompleted;
  } else if (blocked) {
    s.end_reason_ = EndReason::kBlocked;  // Bench2Drive: the last failure message wins.
  } else if (deviated) {
    s.end_reason_ = EndReason::kDeviated;
  } else if (timed_out) {
    s.end_reason_ = EndReason::kRouteTimeout;
  } else if (s.tick_count_ > s.params_.max_ticks) {
    s.end_reason_ = EndReason::kTickLimit;
  }
  return s.end_reason_;
}

double RouteEvaluator::route_completion() const { return impl_->completion_.route_completion(); }

std::vector<InfractionDetail> RouteEvaluator::Details() const { return impl_->AllEvents(); }

RouteRecord RouteEvaluator::Finish(const std::string& status_override) const {
  const Impl& s = *impl_;
  RouteRecord record;
  record.route_id = s.header_.route_id;
  for (const char* key : kInfractionKeys) record.infractions[key];

  const std::vector<InfractionDetail> events = s.AllEvents();
  double penalty = 1.0;
  for (const InfractionDetail& event : events) {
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
      case EndReason::kRouteTimeout:
        record.status += " - Agent timed out";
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
