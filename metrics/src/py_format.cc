// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "py_format.h"

#include <array>
#include <charconv>
#include <cmath>
#include <string_view>

namespace loopbench::metrics::internal {

double PyRound(double value, int digits) {
  if (!std::isfinite(value)) return value;
  std::array<char, 400> buffer{};
  const auto written = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                     std::chars_format::fixed, digits);
  if (written.ec != std::errc{}) return value;
  double rounded = 0.0;
  std::from_chars(buffer.data(), written.ptr, rounded);
  return rounded;
}

std::string PyFloat(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::array<char, 400> buffer{};
  const double magnitude = std::fabs(value);
  const bool scientific = magnitude != 0.0 && (magnitude < 1e-4 || magnitude >= 1e16);
  const auto written =
      std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                    scientific ? std::chars_format::scientific : std::chars_format::fixed);
  std::string text(buffer.data(), written.ptr);
  if (!scientific && text.find('.') == std::string::npos) text += ".0";
  return text;
}

std::string LocationText(Vec2 position) {
  return "(x=" + PyFloat(PyRound(position.x, 3)) + ", y=" + PyFloat(PyRound(position.y, 3)) +
         ", z=0.0)";
}

}  // namespace loopbench::metrics::internal
