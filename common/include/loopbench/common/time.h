// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>

namespace loopbench {

/// Simulation time is an integer tick count; seconds are computed, never accumulated.
using Tick = std::int64_t;

/// Seconds per tick: 20 Hz, as Bench2Drive runs CARLA.
inline constexpr double kTickSeconds = 0.05;

constexpr double TickToSeconds(Tick tick) { return static_cast<double>(tick) * kTickSeconds; }

}  // namespace loopbench
