// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/common/random.h"

#include <gtest/gtest.h>

namespace loopbench {
namespace {

TEST(RandomStream, SameSeedSameSequenceDifferentSeedDifferent) {
  RandomStream a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const double va = a.Uniform(0.0, 1.0);
    EXPECT_EQ(va, b.Uniform(0.0, 1.0));
    EXPECT_GE(va, 0.0);
    EXPECT_LT(va, 1.0);
  }
  EXPECT_NE(RandomStream(42).NextU64(), c.NextU64());
}

TEST(MixSeed, StringsAndNumbersSeparateStreams) {
  EXPECT_NE(MixSeed(1, "traffic"), MixSeed(1, "spawn"));
  EXPECT_EQ(MixSeed(7, "route_1"), MixSeed(7, "route_1"));
  EXPECT_NE(MixSeed(7, std::uint64_t{1}), MixSeed(7, std::uint64_t{2}));
}

}  // namespace
}  // namespace loopbench
