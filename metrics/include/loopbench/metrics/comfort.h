// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "loopbench/common/trace.h"

namespace loopbench::metrics {

/// How Comfort treats units.
enum class ComfortMode {
  /// Bench2Drive's tools/efficiency_smoothness_benchmark.py exactly, quirks included: the yaw
  /// rate in deg/s (CARLA's angular velocity) against a "rad/s" bound, phase-unwrapped as if it
  /// were an angle; "yaw acceleration" = the smoothed yaw rate; jerks with a 0.1 s step although
  /// frames are 0.05 s apart. Needed to compare with published numbers.
  kBench2Drive,
  /// The same windows and bounds with correct units: yaw rate in rad/s, yaw acceleration its
  /// derivative (rad/s^2), jerks with the 0.05 s frame step.
  kPhysical,
};

/// "bench2drive" or "physical".
std::string_view ToString(ComfortMode mode);
/// @throws InputError for another name.
ComfortMode ComfortModeByName(const std::string& name);

/// scipy.signal.savgol_filter(x, window, polyorder, deriv, delta, mode='interp'): each output is
/// the least-squares polynomial of `polyorder` over a `window`-sample window, evaluated (or its
/// `deriv`-th derivative, per `delta` seconds) at the sample. The window is centred, except in
/// the first and last window/2 samples, which use the first or last full window. Requires
/// 0 < window <= x.size() and polyorder < window.
std::vector<double> SavitzkyGolay(const std::vector<double>& x, int window, int polyorder,
                                  int deriv = 0, double delta = 1.0);

/// nuPlan's phase_unwrap: subtracts 2 pi x the cumulative rounded jumps / (2 pi).
std::vector<double> PhaseUnwrap(const std::vector<double>& angles);

/// The six nuPlan/NAVSIM bounds Bench2Drive checks, strict.
struct ComfortBounds {
  static constexpr double kMinLonAcc = -4.05;     ///< m/s^2
  static constexpr double kMaxLonAcc = 2.40;      ///< m/s^2
  static constexpr double kMaxAbsLatAcc = 4.89;   ///< m/s^2
  static constexpr double kMaxAbsJerk = 8.37;     ///< m/s^3
  static constexpr double kMaxAbsLonJerk = 4.13;  ///< m/s^3
  static constexpr double kMaxAbsYawAcc = 1.93;   ///< rad/s^2 (deg/s in bench2drive mode)
  static constexpr double kMaxAbsYawRate = 0.95;  ///< rad/s (deg/s in bench2drive mode)
};

/// Names of the six quantities, in the order windows report them.
inline constexpr const char* kComfortQuantities[] = {"lon_acc",  "lat_acc", "jerk",
                                                     "lon_jerk", "yaw_acc", "yaw_rate"};

/// One 20-frame window (or the whole episode when it has at most 20 frames).
struct ComfortWindow {
  Tick first_tick{0};
  int frames{0};
  bool passed{true};
  std::vector<std::string> failed;  ///< The quantities that broke their bound.
  double max_abs[6]{};              ///< Largest |value| per quantity (kComfortQuantities order).
  double min_lon_acc{0.0};          ///< Smallest smoothed longitudinal acceleration.
  double max_lon_acc{0.0};          ///< Largest smoothed longitudinal acceleration.
};

/// A route's comfort: the share of windows that pass.
struct RouteComfort {
  ComfortMode mode{ComfortMode::kBench2Drive};
  std::vector<ComfortWindow> windows;
  int passed{0};
  double score{1.0};  ///< passed / windows, 0-1 (1 for an empty trace).
};

/// Frames per window: 1 s at 20 Hz.
inline constexpr int kComfortWindowFrames = 20;

/// Comfort of one window's frames (any length >= 1).
ComfortWindow EvaluateComfortWindow(const std::vector<EgoState>& frames, ComfortMode mode,
                                    Tick first_tick = 0);

/// Bench2Drive's smoothness of a route: windows of 20 frames (an incomplete last one dropped; an
/// episode of at most 20 frames is one window).
RouteComfort EvaluateComfort(const std::vector<TickRecord>& ticks, ComfortMode mode);

}  // namespace loopbench::metrics
