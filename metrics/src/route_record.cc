// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Success and the suite aggregates, as Bench2Drive's tools/merge_route_json.py computes them.
#include "loopbench/metrics/route_record.h"

#include <algorithm>

namespace loopbench::metrics {

std::vector<const RouteRecord*> MergeOrder(const std::vector<RouteRecord>& records) {
  std::vector<const RouteRecord*> order;
  order.reserve(records.size());
  for (const RouteRecord& record : records) order.push_back(&record);
  std::stable_sort(order.begin(), order.end(),
                   [](const RouteRecord* a, const RouteRecord* b) { return a->index < b->index; });
  return order;
}

bool IsSuccess(const RouteRecord& record) {
  if (record.status != "Completed" && record.status != "Perfect") return false;
  for (const auto& [key, messages] : record.infractions) {
    if (!messages.empty() && key != "min_speed_infractions") return false;
  }
  return true;
}

SuiteSummary Summarise(const std::vector<RouteRecord>& records, int route_count) {
  SuiteSummary summary;
  summary.route_count = route_count;
  summary.evaluated = static_cast<int>(records.size());
  double composed_sum = 0.0;
  double route_sum = 0.0;
  double penalty_sum = 0.0;
  int successes = 0;
  // merge_route_json.py adds in its files' record order with plain float additions, so the
  // same order gives the same last digit.
  for (const RouteRecord* record : MergeOrder(records)) {
    composed_sum += record->score_composed;
    route_sum += record->score_route;
    penalty_sum += record->score_penalty;
    if (IsSuccess(*record)) ++successes;
  }
  if (route_count > 0) {
    summary.driving_score = composed_sum / route_count;
    summary.success_rate = static_cast<double>(successes) / route_count;
  }
  if (!records.empty()) {
    const auto present = static_cast<double>(records.size());
    summary.mean_route_completion = route_sum / present;
    summary.mean_infraction_score = penalty_sum / present;
  }
  return summary;
}

}  // namespace loopbench::metrics
