// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <vector>

#include "loopbench/common/route.h"
#include "loopbench/common/world_view.h"

namespace loopbench {

/// What the criteria need of one tick. Recorded by the runner after the world stepped.
struct TickRecord {
  Tick tick{0};
  EgoState ego;
  std::vector<ContactEvent> contacts;  ///< Contacts that began this tick, sorted by actor id.
  std::vector<SignalState> signals;    ///< One per TraceHeader::stop_lines entry, same order.
  int background_vehicle_count{0};     ///< Background vehicles alive this tick.
  double background_mean_speed{0.0};   ///< m/s, mean planar speed over them (0 when none).
};

/// What the criteria need of the episode that does not change per tick.
struct TraceHeader {
  std::string route_id;
  DenseRoute route;
  std::vector<StopLine> stop_lines;
};

/// A whole episode's record: metrics are pure functions of this.
struct Trace {
  TraceHeader header;
  std::vector<TickRecord> ticks;
};

}  // namespace loopbench
