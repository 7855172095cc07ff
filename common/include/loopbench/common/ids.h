// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <string_view>

namespace loopbench {

/// A typed handle for an actor of one episode; 0 is the null id. Ids are given in creation
/// order and never reused within an episode.
struct ActorId {
  std::uint32_t value{0};

  constexpr bool is_null() const { return value == 0; }
  constexpr auto operator<=>(const ActorId&) const = default;
};

/// What an actor is, as the collision criteria distinguish them.
enum class ActorKind : std::uint8_t { kVehicle, kPedestrian, kStatic };

std::string_view ToString(ActorKind kind);

}  // namespace loopbench
