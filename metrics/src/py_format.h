// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

// Number formatting and rounding exactly as Bench2Drive's Python writes them, so messages and
// scores come out character for character the same.

#include <string>

#include "loopbench/common/vec2.h"

namespace loopbench::metrics::internal {

/// Python's round(value, digits): correctly rounded (ties to even on the exact binary value).
double PyRound(double value, int digits);

/// Python's repr(float): shortest round-trip digits, "12.0" for integral values, scientific
/// below 1e-4 and from 1e16.
std::string PyFloat(double value);

/// "(x=1.234, y=-5.0, z=0.0)" with Python's round(., 3), as the criteria's messages give it.
std::string LocationText(Vec2 position);

}  // namespace loopbench::metrics::internal
