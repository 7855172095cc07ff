// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/common/error.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "loopbench/common/control.h"

namespace loopbench {

namespace {
std::string FormatInputError(const std::string& file, const std::string& place,
                             const std::string& reason) {
  std::string message = file;
  if (!place.empty()) message += ": " + place;
  return message + ": " + reason;
}
}  // namespace

InputError::InputError(std::string file, std::string place, std::string reason)
    : std::runtime_error(FormatInputError(file, place, reason)),
      file_(std::move(file)),
      place_(std::move(place)),
      reason_(std::move(reason)) {}

namespace internal {
void AssertionFailed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "loopbench internal error: %s failed at %s:%d\n", condition, file, line);
  std::abort();
}
}  // namespace internal

namespace {
void RequireInRange(const char* field, double value, double low, double high) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(std::string("control.") + field + " is not finite");
  }
  if (value < low || value > high) {
    throw std::invalid_argument(std::string("control.") + field + " = " + std::to_string(value) +
                                " is outside [" + std::to_string(low) + ", " +
                                std::to_string(high) + "]");
  }
}
}  // namespace

void ValidateControl(const VehicleControl& control) {
  RequireInRange("steer", control.steer, -1.0, 1.0);
  RequireInRange("throttle", control.throttle, 0.0, 1.0);
  RequireInRange("brake", control.brake, 0.0, 1.0);
}

}  // namespace loopbench
