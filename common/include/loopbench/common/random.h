// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <random>
#include <string_view>

namespace loopbench {

/// Mixes values into a seed (splitmix64 finaliser); fixed across platforms and releases.
std::uint64_t MixSeed(std::uint64_t seed, std::uint64_t value);
/// Mixes a string (FNV-1a) into a seed, e.g. a route id or a stream name.
std::uint64_t MixSeed(std::uint64_t seed, std::string_view value);

/// A named random stream. The engine's sequence is fixed by the standard; the distributions are
/// our own so that results do not depend on the standard library's implementation.
class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [low, high).
  double Uniform(double low, double high);
  /// Uniform integer in [low, high].
  std::int64_t UniformInt(std::int64_t low, std::int64_t high);
  std::uint64_t NextU64() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace loopbench
