// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Savitzky-Golay against values derived by hand from the polynomial-fit definition, and the
// comfort windows in both modes.
#include "loopbench/metrics/comfort.h"

#include <numbers>

#include <gtest/gtest.h>

namespace loopbench::metrics {
namespace {

constexpr double kTolerance = 1e-12;

std::vector<double> Impulse(std::size_t n, std::size_t at) {
  std::vector<double> x(n, 0.0);
  x[at] = 1.0;
  return x;
}

// Over x = -3..3 the orthogonal polynomials are 1, x, x^2 - 4 with norms 7, 28, 84, so the
// centred smoothing weights are (-2, 3, 6, 7, 6, 3, -2) / 21 and the slope weights j / 28.
TEST(SavitzkyGolay, CentredWeightsOfWindowSevenOrderTwo) {
  const std::vector<double> y = SavitzkyGolay(Impulse(15, 7), 7, 2);
  const double expected[] = {-2.0, 3.0, 6.0, 7.0, 6.0, 3.0, -2.0};
  for (int j = -3; j <= 3; ++j) {
    EXPECT_NEAR(y[static_cast<std::size_t>(7 + j)], expected[j + 3] / 21.0, kTolerance) << j;
  }
  EXPECT_NEAR(y[3], 0.0, kTolerance);  // beyond the window

  const std::vector<double> slope = SavitzkyGolay(Impulse(15, 7), 7, 2, 1, 0.1);
  for (int j = -3; j <= 3; ++j) {
    // Output i sees the impulse at offset 7 - i.
    EXPECT_NEAR(slope[static_cast<std::size_t>(7 + j)], (-j) / 28.0 / 0.1, kTolerance) << j;
  }
}

// mode='interp': the first samples use the fit over the first window. At x = -3 the hat value
// is 1/7 + 9/28 + 25/84 = 16/21 and the slope of the fit to an impulse there is
// -3/28 + (5/84)(-6) = -13/28.
TEST(SavitzkyGolay, InterpModeAtTheEdges) {
  const std::vector<double> y = SavitzkyGolay(Impulse(10, 0), 7, 2);
  EXPECT_NEAR(y[0], 16.0 / 21.0, kTolerance);
  const std::vector<double> slope = SavitzkyGolay(Impulse(10, 0), 7, 2, 1, 0.05);
  EXPECT_NEAR(slope[0], -13.0 / 28.0 / 0.05, kTolerance);
  // The mirror image at the far end.
  const std::vector<double> end = SavitzkyGolay(Impulse(10, 9), 7, 2);
  EXPECT_NEAR(end[9], 16.0 / 21.0, kTolerance);
}

TEST(SavitzkyGolay, ReproducesAQuadraticAndItsDerivative) {
  std::vector<double> x;
  for (int i = 0; i < 12; ++i) x.push_back(3.0 - 2.0 * i + 0.5 * i * i);
  const std::vector<double> y = SavitzkyGolay(x, 7, 2);
  const std::vector<double> d = SavitzkyGolay(x, 7, 2, 1, 0.1);
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_NEAR(y[i], x[i], 1e-10) << i;
    EXPECT_NEAR(d[i], (-2.0 + static_cast<double>(i)) / 0.1, 1e-9) << i;
  }
}

TEST(PhaseUnwrap, RemovesJumpsOfMoreThanPi) {
  const std::vector<double> y = PhaseUnwrap({0.0, 7.0, 1.0});
  EXPECT_DOUBLE_EQ(y[0], 0.0);
  EXPECT_DOUBLE_EQ(y[1], 7.0 - 2.0 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(y[2], 1.0);  // back down by one turn: the adjustments cancel
}

/// 20 frames heading +x with the given accelerations (m/s^2) and yaw rate (rad/s).
std::vector<EgoState> Frames(double lon, double lat_left, double yaw_rate) {
  std::vector<EgoState> frames(20);
  for (EgoState& ego : frames) {
    ego.acceleration = {lon, lat_left};
    ego.yaw_rate = yaw_rate;
  }
  return frames;
}

TEST(Comfort, AWindowFailingOnlyTheLateralBound) {
  for (const ComfortMode mode : {ComfortMode::kBench2Drive, ComfortMode::kPhysical}) {
    const ComfortWindow window = EvaluateComfortWindow(Frames(0.0, 4.9, 0.0), mode);
    EXPECT_FALSE(window.passed);
    EXPECT_EQ(window.failed, std::vector<std::string>{"lat_acc"}) << ToString(mode);
    EXPECT_TRUE(EvaluateComfortWindow(Frames(0.0, 4.88, 0.0), mode).passed);
  }
}

TEST(Comfort, LongitudinalBoundsAreStrict) {
  const ComfortWindow at_bound =
      EvaluateComfortWindow(Frames(2.40, 0.0, 0.0), ComfortMode::kPhysical);
  EXPECT_EQ(at_bound.failed, std::vector<std::string>{"lon_acc"});
  EXPECT_TRUE(EvaluateComfortWindow(Frames(-4.04, 0.0, 0.0), ComfortMode::kPhysical).passed);
}

// 0.02 rad/s is 1.146 deg/s: Bench2Drive's deg/s against its 0.95 bound fails, rad/s passes.
TEST(Comfort, YawRateUnitQuirk) {
  const ComfortWindow quirk =
      EvaluateComfortWindow(Frames(0.0, 0.0, 0.02), ComfortMode::kBench2Drive);
  EXPECT_EQ(quirk.failed, std::vector<std::string>{"yaw_rate"});
  EXPECT_TRUE(EvaluateComfortWindow(Frames(0.0, 0.0, 0.02), ComfortMode::kPhysical).passed);
}

// A longitudinal ramp of 0.21 m/s^2 per 0.05 s frame is a 4.2 m/s^3 jerk (> 4.13); with
// Bench2Drive's 0.1 s step it reads 2.1.
TEST(Comfort, JerkStepQuirk) {
  std::vector<EgoState> frames(20);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    frames[i].acceleration = {-2.0 + 0.21 * static_cast<double>(i), 0.0};
  }
  const ComfortWindow physical = EvaluateComfortWindow(frames, ComfortMode::kPhysical);
  EXPECT_EQ(physical.failed, std::vector<std::string>{"lon_jerk"});
  EXPECT_NEAR(physical.max_abs[3], 4.2, 1e-9);
  const ComfortWindow quirk = EvaluateComfortWindow(frames, ComfortMode::kBench2Drive);
  EXPECT_TRUE(quirk.passed);
  EXPECT_NEAR(quirk.max_abs[3], 2.1, 1e-9);
}

TEST(Comfort, TwentyFrameWindowsDropTheIncompleteLastOne) {
  std::vector<TickRecord> ticks(45);
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    ticks[i].tick = static_cast<Tick>(i + 1);
    if (i >= 20) ticks[i].ego.acceleration = {0.0, 5.0};  // the second window is uncomfortable
  }
  const RouteComfort comfort = EvaluateComfort(ticks, ComfortMode::kBench2Drive);
  ASSERT_EQ(comfort.windows.size(), 2u);
  EXPECT_EQ(comfort.windows[1].first_tick, 21);
  EXPECT_EQ(comfort.passed, 1);
  EXPECT_DOUBLE_EQ(comfort.score, 0.5);

  ticks.resize(15);  // at most 20 frames: the whole episode is one window
  const RouteComfort short_route = EvaluateComfort(ticks, ComfortMode::kBench2Drive);
  ASSERT_EQ(short_route.windows.size(), 1u);
  EXPECT_EQ(short_route.windows[0].frames, 15);
  EXPECT_DOUBLE_EQ(short_route.score, 1.0);
}

}  // namespace
}  // namespace loopbench::metrics
