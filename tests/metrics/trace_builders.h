// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

// Synthetic traces for the metrics tests.

#include <cmath>
#include <numbers>
#include <vector>

#include "loopbench/common/trace.h"
#include "loopbench/metrics/criteria.h"

namespace loopbench::metrics::testing {

/// A straight route along +x (or -x when `reverse`) from x = `start`, points every metre.
inline DenseRoute StraightRoute(double length, bool reverse = false, double start = 0.0) {
  DenseRoute route;
  const int count = static_cast<int>(std::lround(length));
  for (int i = 0; i <= count; ++i) {
    RoutePoint point;
    const double offset = static_cast<double>(i);
    point.pose.position = {reverse ? start - offset : start + offset, 0.0};
    point.pose.heading = reverse ? std::numbers::pi : 0.0;
    route.points.push_back(point);
  }
  return route;
}

inline TraceHeader StraightHeader(double length, std::vector<StopLine> stop_lines = {}) {
  TraceHeader header;
  header.route_id = "RouteScenario_1_rep0";
  header.route = StraightRoute(length);
  header.stop_lines = std::move(stop_lines);
  return header;
}

/// A tick with the ego at (x, y), heading `heading`, moving at `speed` along its heading.
inline TickRecord MakeTick(Tick tick, double x, double y, double speed, double heading = 0.0,
                           std::size_t signal_count = 0, SignalState signal = SignalState::kGreen) {
  TickRecord record;
  record.tick = tick;
  record.ego.pose.position = {x, y};
  record.ego.pose.heading = heading;
  record.ego.velocity = UnitVector(heading) * speed;
  record.signals.assign(signal_count, signal);
  return record;
}

/// A contact that begins at the ego's position of `tick`.
inline void AddContact(TickRecord& tick, std::uint32_t id, ActorKind kind) {
  ContactEvent contact;
  contact.tick = tick.tick;
  contact.other = ActorId{id};
  contact.other_kind = kind;
  contact.position = tick.ego.pose.position;
  tick.contacts.push_back(contact);
}

/// The ego driving along +x at `speed`, one tick every 0.05 s, from `x0` for `ticks` ticks.
inline std::vector<TickRecord> DriveStraight(double x0, double speed, int ticks,
                                             Tick first_tick = 1) {
  std::vector<TickRecord> records;
  for (int i = 0; i < ticks; ++i) {
    const double x = x0 + speed * kTickSeconds * static_cast<double>(i);
    records.push_back(MakeTick(first_tick + i, x, 0.0, speed));
  }
  return records;
}

}  // namespace loopbench::metrics::testing
