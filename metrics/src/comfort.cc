// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Comfort ("smoothness"), as Bench2Drive's tools/efficiency_smoothness_benchmark.py computes it,
// with scipy's Savitzky-Golay filter written out as its polynomial-fit definition.
#include "loopbench/metrics/comfort.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "loopbench/common/error.h"

namespace loopbench::metrics {

std::string_view ToString(ComfortMode mode) {
  return mode == ComfortMode::kBench2Drive ? "bench2drive" : "physical";
}

ComfortMode ComfortModeByName(const std::string& name) {
  if (name == "bench2drive") return ComfortMode::kBench2Drive;
  if (name == "physical") return ComfortMode::kPhysical;
  throw InputError("command line", name, "unknown comfort mode (known: bench2drive, physical)");
}

namespace {

/// Least-squares polynomial coefficients (lowest order first) of y over x, by the normal
/// equations solved with partial pivoting; at most order 2 over 7 samples, so well conditioned
/// once x is centred.
std::array<double, 3> FitPolynomial(const double* x, const double* y, int count, int order) {
  const int size = order + 1;
  double a[3][4] = {};
  for (int i = 0; i < count; ++i) {
    double powers[5] = {1.0, x[i], x[i] * x[i], x[i] * x[i] * x[i], x[i] * x[i] * x[i] * x[i]};
    for (int r = 0; r < size; ++r) {
      for (int c = 0; c < size; ++c) a[r][c] += powers[r + c];
      a[r][size] += powers[r] * y[i];
    }
  }
  for (int col = 0; col < size; ++col) {
    int pivot = col;
    for (int r = col + 1; r < size; ++r) {
      if (std::fabs(a[r][col]) > std::fabs(a[pivot][col])) pivot = r;
    }
    for (int c = 0; c <= size; ++c) std::swap(a[col][c], a[pivot][c]);
    for (int r = 0; r < size; ++r) {
      if (r == col) continue;
      const double factor = a[r][col] / a[col][col];
      for (int c = col; c <= size; ++c) a[r][c] -= factor * a[col][c];
    }
  }
  std::array<double, 3> coefficients{};
  for (int r = 0; r < size; ++r) coefficients[static_cast<std::size_t>(r)] = a[r][size] / a[r][r];
  return coefficients;
}

}  // namespace

std::vector<double> SavitzkyGolay(const std::vector<double>& x, int window, int polyorder,
                                  int deriv, double delta) {
  const int n = static_cast<int>(x.size());
  LOOPBENCH_DEMAND(window > 0 && window <= n);
  LOOPBENCH_DEMAND(polyorder >= 0 && polyorder < window && polyorder <= 2);
  LOOPBENCH_DEMAND(deriv >= 0 && delta > 0.0);
  std::vector<double> out(x.size(), 0.0);
  if (deriv > polyorder) return out;
  std::vector<double> offsets(static_cast<std::size_t>(window));
  const double centre = (window - 1) / 2.0;
  for (int j = 0; j < window; ++j) offsets[static_cast<std::size_t>(j)] = j - centre;
  int fitted_start = -1;
  std::array<double, 3> c{};
  for (int i = 0; i < n; ++i) {
    const int start = std::clamp(i - window / 2, 0, n - window);
    if (start != fitted_start) {
      c = FitPolynomial(offsets.data(), x.data() + start, window, polyorder);
      fitted_start = start;
    }
    const double t = (i - start) - centre;
    double value = 0.0;
    if (deriv == 0) {
      value = c[0] + c[1] * t + c[2] * t * t;
    } else if (deriv == 1) {
      value = (c[1] + 2.0 * c[2] * t) / delta;
    } else {
      value = 2.0 * c[2] / (delta * delta);
    }
    out[static_cast<std::size_t>(i)] = value;
  }
  return out;
}

std::vector<double> PhaseUnwrap(const std::vector<double>& angles) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  std::vector<double> out(angles);
  double adjustment = 0.0;
  for (std::size_t i = 1; i < angles.size(); ++i) {
    // numpy's round: half to even.
    adjustment += std::nearbyint((angles[i] - angles[i - 1]) / kTwoPi);
    out[i] = angles[i] - kTwoPi * adjustment;
  }
  return out;
}

ComfortWindow EvaluateComfortWindow(const std::vector<EgoState>& frames, ComfortMode mode,
                                    Tick first_tick) {
  ComfortWindow result;
  result.first_tick = first_tick;
  result.frames = static_cast<int>(frames.size());
  if (frames.empty()) return result;
  const bool quirks = mode == ComfortMode::kBench2Drive;
  const std::size_t n = frames.size();
  std::vector<double> lon(n), lat(n), mag(n), yaw_rate(n);
  for (std::size_t i = 0; i < n; ++i) {
    const EgoState& ego = frames[i];
    const Vec2 forward = ego.pose.Forward();
    const Vec2 right = -ego.pose.Left();
    lon[i] = Dot(ego.acceleration, forward);
    lat[i] = Dot(ego.acceleration, right);
    mag[i] = Norm(ego.acceleration);
    // CARLA reports the angular velocity in deg/s about its z axis, which points down in our
    // frame; the sign does not change a bound on |.|, the unit does.
    yaw_rate[i] = quirks ? -ego.yaw_rate * 180.0 / std::numbers::pi : ego.yaw_rate;
  }
  if (quirks) yaw_rate = PhaseUnwrap(yaw_rate);

  const int window = std::min(7, static_cast<int>(n));
  const int order = std::min(2, window - 1);
  const double step = quirks ? 0.1 : kTickSeconds;
  const std::vector<double> s_lon = SavitzkyGolay(lon, window, order);
  const std::vector<double> s_lat = SavitzkyGolay(lat, window, order);
  const std::vector<double> s_mag = SavitzkyGolay(mag, window, order);
  const std::vector<double> s_yaw_rate = SavitzkyGolay(yaw_rate, window, order);
  const std::vector<double> yaw_acc = quirks ? SavitzkyGolay(s_yaw_rate, window, order)
                                             : SavitzkyGolay(s_yaw_rate, window, order, 1, step);
  const std::vector<double> jerk = SavitzkyGolay(s_mag, window, order, 1, step);
  const std::vector<double> lon_jerk = SavitzkyGolay(s_lon, window, order, 1, step);

  const std::vector<double>* series[6] = {&s_lon, &s_lat, &jerk, &lon_jerk, &yaw_acc, &s_yaw_rate};
  bool broken[6] = {};
  result.min_lon_acc = s_lon[0];
  result.max_lon_acc = s_lon[0];
  for (std::size_t i = 0; i < n; ++i) {
    result.min_lon_acc = std::min(result.min_lon_acc, s_lon[i]);
    result.max_lon_acc = std::max(result.max_lon_acc, s_lon[i]);
    for (std::size_t q = 0; q < 6; ++q) {
      result.max_abs[q] = std::max(result.max_abs[q], std::fabs((*series[q])[i]));
    }
    broken[0] = broken[0] ||
                !(ComfortBounds::kMinLonAcc < s_lon[i] && s_lon[i] < ComfortBounds::kMaxLonAcc);
    broken[1] = broken[1] || !(std::fabs(s_lat[i]) < ComfortBounds::kMaxAbsLatAcc);
    broken[2] = broken[2] || !(std::fabs(jerk[i]) < ComfortBounds::kMaxAbsJerk);
    broken[3] = broken[3] || !(std::fabs(lon_jerk[i]) < ComfortBounds::kMaxAbsLonJerk);
    broken[4] = broken[4] || !(std::fabs(yaw_acc[i]) < ComfortBounds::kMaxAbsYawAcc);
    broken[5] = broken[5] || !(std::fabs(s_yaw_rate[i]) < ComfortBounds::kMaxAbsYawRate);
  }
  for (std::size_t q = 0; q < 6; ++q) {
    if (broken[q]) result.failed.emplace_back(kComfortQuantities[q]);
  }
  result.passed = result.failed.empty();
  return result;
}

RouteComfort EvaluateComfort(const std::vector<TickRecord>& ticks, ComfortMode mode) {
  RouteComfort comfort;
  comfort.mode = mode;
  const std::size_t n = ticks.size();
  if (n == 0) return comfort;
  const std::size_t window = n <= kComfortWindowFrames ? n : kComfortWindowFrames;
  for (std::size_t start = 0; start + window <= n; start += window) {
    std::vector<EgoState> frames;
    frames.reserve(window);
    for (std::size_t i = start; i < start + window; ++i) frames.push_back(ticks[i].ego);
    comfort.windows.push_back(EvaluateComfortWindow(frames, mode, ticks[start].tick));
    if (comfort.windows.back().passed) ++comfort.passed;
  }
  comfort.score = static_cast<double>(comfort.passed) / static_cast<double>(comfort.windows.size());
  return comfort;
}

}  // namespace loopbench::metrics
