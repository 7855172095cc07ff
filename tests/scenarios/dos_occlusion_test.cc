// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// DOS occlusion (issue 9 item 4 and its bad-input rule): the 2D line of sight from the ego's
// front camera over every dos100 case, with the ego driving its route at a steady speed and the
// scenario moving its actors: the hidden actor is hidden when DOS says it is. A case whose
// occluders do not occlude fails here, named, so it cannot slip into the suite.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "loopbench/scenarios/scenario_file.h"
#include "loopbench/sim/line_of_sight.h"

#include "scenario_run.h"

namespace loopbench::scenarios {
namespace {

using test_support::kSuites;
using test_support::ScenarioRun;

// The line of sight itself: a box straight behind another is hidden, beside it seen, half
// behind it half seen; only the sides facing the eye count; an occluder around the eye (the
// ego's own body) is ignored.
TEST(LineOfSight, HidesWhatIsBehindAFootprint) {
  const sim::Footprint target{{{20.0, 0.0}, 0.0}, 2.0, 2.0};
  const sim::Footprint wall{{{10.0, 0.0}, 0.0}, 1.0, 4.0};
  const Vec2 eye{0.0, 0.0};
  const auto open = sim::LineOfSightTo(eye, target, {});
  EXPECT_EQ(open.facing_samples, 8);  // the near side only: the eye is level with the target
  EXPECT_DOUBLE_EQ(open.fraction, 1.0);
  EXPECT_DOUBLE_EQ(sim::LineOfSightTo(eye, target, std::vector{wall}).fraction, 0.0);
  const sim::Footprint aside{{{10.0, 5.0}, 0.0}, 1.0, 4.0};
  EXPECT_DOUBLE_EQ(sim::LineOfSightTo(eye, target, std::vector{aside}).fraction, 1.0);
  // A wall whose edge is on the line to the target's centre hides half of its near side.
  const sim::Footprint half{{{10.0, -2.0}, 0.0}, 1.0, 4.0};
  EXPECT_DOUBLE_EQ(sim::LineOfSightTo(eye, target, std::vector{half}).fraction, 0.5);
  // From a corner, two sides face the eye.
  EXPECT_EQ(sim::LineOfSightTo({10.0, 10.0}, target, {}).facing_samples, 16);
  const sim::Footprint body{{{0.0, 0.0}, 0.0}, 4.9, 2.1};
  EXPECT_DOUBLE_EQ(sim::LineOfSightTo(eye, target, std::vector{body}).fraction, 1.0);
  EXPECT_TRUE(sim::SegmentMeetsFootprint({0.0, 0.0}, {20.0, 0.0}, wall));
  EXPECT_FALSE(sim::SegmentMeetsFootprint({0.0, 0.0}, {20.0, 10.0}, wall));
}

/// One tick of a case: the hidden actor's line of sight from the front camera.
struct Sample {
  double time{0.0};         ///< s since the trigger.
  double ego_s{0.0};        ///< m along the route.
  double fraction{0.0};     ///< of the hidden actor's facing outline the camera sees.
  bool moving{false};       ///< the hidden actor has left its spawn point.
  double lateral{0.0};      ///< hidden actor's centre, m left of the trigger's lane line.
  double forward{0.0};      ///< hidden actor's centre, m ahead of the trigger.
  double to_conflict{0.0};  ///< m from the hidden actor's centre to C (0 when there is none).
};

/// The actor each DOS type hides.
std::string HiddenActor(const std::string& type) {
  if (type == "DOS_01") return "walker";
  if (type == "DOS_02") return "walker1";
  if (type == "DOS_03") return "car";
  return "runner";
}

/// s after T a DOS_03 timeline lasts: its ego waits while the truck turns across its view.
constexpr double kLeftTurnSeconds = 20.0;

/// Drives the case's route at `speed` from the start (DOS_03: stopping 15 m short of the
/// conflict point) until the hidden actor is removed, the scenario ends or 12 s after T
/// (DOS_03: kLeftTurnSeconds), sampling the line of sight every tick from CAM_FRONT's position
/// (0.8 m ahead of the ego's centre) past every other scenario actor.
std::vector<Sample> Timeline(const std::filesystem::path& file, double speed) {
  ScenarioRun run(file);
  const std::string type = LoadScenario(file).type;
  const std::string hidden = HiddenActor(type);
  const double seconds = type == "DOS_03" ? kLeftTurnSeconds : 12.0;
  const std::optional<Pose2> conflict = run.episode().Point("conflict");
  for (int i = 0; i < 4000 && !run.episode().triggered(); ++i) run.Drive(speed, 0.05);
  std::vector<Sample> samples;
  if (!run.episode().triggered()) return samples;
  const Pose2 trigger = run.ego().pose;
  const Vec2 spawn = run.episode().FindActor(hidden)->pose.position;
  for (int tick = 0; tick * 0.05 < seconds && !run.episode().ended(); ++tick) {
    const ScenarioActorState* target = run.episode().FindActor(hidden);
    if (target == nullptr || target->removed) break;
    std::vector<sim::Footprint> occluders;
    for (const ScenarioActorState& actor : run.episode().actors()) {
      if (actor.name == hidden || !actor.visible || actor.removed) continue;
      occluders.push_back({actor.pose, actor.length, actor.width});
    }
    const Vec2 eye = run.ego().pose.ToWorld({0.8, 0.0});
    const auto los =
        sim::LineOfSightTo(eye, {target->pose, target->length, target->width}, occluders);
    const Vec2 local = trigger.ToLocal(target->pose.position);
    samples.push_back({tick * 0.05, run.s(), los.fraction,
                       Distance(target->pose.position, spawn) > 0.05, local.y, local.x,
                       conflict ? Distance(target->pose.position, conflict->position) : 0.0});
    // DOS_03's ego waits to turn (the turning truck sweeps across its view then): it stops
    // 15 m short of the conflict point.
    const bool wait =
        type == "DOS_03" && Distance(run.ego().pose.position, conflict->position) < 15.0;
    run.Drive(wait ? 0.0 : speed, 0.05);
  }
  return samples;
}

/// The truck lane's centre, m left of the trigger's lane line (DOS_04: the lane left of the ego).
double TruckLaneLateral(const std::filesystem::path& file) {
  ScenarioRun run(file);
  for (int i = 0; i < 4000 && !run.episode().triggered(); ++i) run.Drive(4.0, 0.05);
  const ScenarioActorState* truck = run.episode().FindActor("truck1");
  return truck == nullptr ? 0.0 : run.ego().pose.ToLocal(truck->pose.position).y;
}

/// What is wrong with a case's occlusion at `speed`, empty when DOS's sequence holds:
/// DOS_01 the walker seen at T, then hidden behind the trucks, then seen again as it steps out
/// before it reaches the ego's lane; DOS_02 the walkers not seen at T; DOS_03 the car hidden
/// behind the turning truck for at least 1 s while it is still short of its final run to C,
/// then seen again; DOS_04 the runner not seen on any tick before it clears the truck lane, and
/// seen after.
std::string OcclusionProblem(const std::filesystem::path& file, double speed) {
  const std::string type = LoadScenario(file).type;
  const std::vector<Sample> samples = Timeline(file, speed);
  if (samples.empty()) return "never triggers";
  const std::string at = " at " + std::to_string(speed).substr(0, 3) + " m/s";
  if (type == "DOS_01") {
    if (samples.front().fraction < 0.5) return "walker not seen on the sidewalk at T" + at;
    std::size_t i = 0;
    while (i < samples.size() && samples[i].fraction > 0.0) ++i;
    if (i == samples.size() || samples[i].lateral > -1.5) {
      return "walker never hidden by the trucks before it reaches the ego's lane" + at;
    }
    while (i < samples.size() && samples[i].fraction < 0.5) ++i;
    if (i == samples.size() || samples[i].lateral > 0.0) {
      return "walker not seen again as it steps out" + at;
    }
    return "";
  }
  if (type == "DOS_02") {
    return samples.front().fraction > 0.0 ? "walkers visible at T" + at : "";
  }
  if (type == "DOS_03") {
    // Intermittent by design: the car comes on behind the truck, which turns across the
    // junction in front of the waiting ego, sweeping its shadow over the car's lane.
    constexpr double kStretch = 1.0;    // s: the car hidden for a real stretch
    constexpr double kFinalRun = 12.0;  // m from C where DOS's car switches to 7 m/s
    double run = 0.0;
    double longest = 0.0;
    std::size_t end = 0;  // first sample after the longest stretch
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const bool hidden = samples[i].fraction == 0.0 && samples[i].to_conflict > kFinalRun;
      run = hidden ? run + 0.05 : 0.0;
      if (run > longest + 1e-9) {
        longest = run;
        end = i + 1;
      }
    }
    if (longest < kStretch - 1e-9) {
      return "car hidden by the truck for " + std::to_string(longest).substr(0, 4) +
             " s at most while the ego waits to turn" + at;
    }
    for (std::size_t i = end; i < samples.size(); ++i) {
      if (samples[i].fraction >= 0.5) return "";
    }
    return "car not seen again after the truck hid it" + at;
  }
  // DOS_04: cleared once no part of its footprint (2.1 m half length, crossing) is left of the
  // truck lane's left edge (1.3 m half width).
  const double cleared = TruckLaneLateral(file) + 1.3 + 2.1;
  bool seen_after = false;
  for (const Sample& sample : samples) {
    if (sample.lateral > cleared && sample.fraction > 0.0) {
      return "runner visible " + std::to_string(sample.time).substr(0, 4) +
             " s after T, before it clears the trucks" + at;
    }
    seen_after = seen_after || (sample.lateral <= cleared && sample.fraction > 0.0);
  }
  return seen_after ? "" : "runner never seen" + at;
}

// The bad-input rule of issue 9: every dos100 case hides its actor as DOS intends, at a slow
// and a fast approach (the ego's speed moves both the trigger timing and the sight lines).
TEST(DosOcclusion, EveryDos100CaseOccludesItsHiddenActor) {
  std::vector<std::string> problems;
  int cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kSuites / "dos100")) {
    ++cases;
    for (const double speed : {5.0, 9.0}) {
      const std::string problem = OcclusionProblem(entry.path(), speed);
      if (!problem.empty()) problems.push_back(entry.path().filename().string() + ": " + problem);
    }
  }
  EXPECT_EQ(cases, 100);
  std::string text;
  for (const std::string& problem : problems) text += "\n  " + problem;
  EXPECT_TRUE(problems.empty()) << problems.size() << " occlusion problems:" << text;
}

/// A copy of a dos100 case with the lines holding each key replaced, in a temporary folder.
std::filesystem::path BrokenCopy(const std::string& name,
                                 const std::map<std::string, std::string>& lines) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("loopbench_dos_broken_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ifstream in(kSuites / "dos100" / (name + ".yaml"));
  std::ofstream out(dir / (name + ".yaml"));
  std::string text;
  std::size_t replaced = 0;
  while (std::getline(in, text)) {
    for (const auto& [key, line] : lines) {
      if (text.find(key) == std::string::npos) continue;
      text = line;
      ++replaced;
    }
    out << text << "\n";
  }
  EXPECT_EQ(replaced, lines.size()) << name;
  return dir / (name + ".yaml");
}

// Deliberately broken cases are caught, each with its reason.
TEST(DosOcclusion, ABrokenCaseIsReported) {
  EXPECT_EQ(OcclusionProblem(kSuites / "dos100/DOS_04_1.yaml", 5.0), "");
  // DOS_04 with the runner 45 m out on the crossing road (where generate_dos.py put it before
  // this check existed): the ego sees it over the open corner before the trucks cover it.
  const auto far_runner = BrokenCopy("DOS_04_1", {{"runner_x:", "  runner_x: -35.0"}});
  const std::string runner_problem = OcclusionProblem(far_runner, 5.0);
  EXPECT_NE(runner_problem.find("runner visible"), std::string::npos) << runner_problem;

  EXPECT_EQ(OcclusionProblem(kSuites / "dos100/DOS_03_1.yaml", 5.0), "");
  // DOS_03 as the first generator wrote case 1: town08's 59 m junction, the truck 80 m ahead
  // of T (out of DOS's 40-54.5 m): it turns long before the ego waits, the car is in view.
  const auto far_truck =
      BrokenCopy("DOS_03_1", {{"town:", "town: town08_dos_wide"},
                              {"keypoints:", "keypoints: [[2.0, -61.38], [-69.5, 2.0]]"},
                              {"trigger:", "trigger: {from: route, s: 16.4}"},
                              {"truck_x:", "  truck_x: -2.0"},
                              {"truck_y:", "  truck_y: 33.5"},
                              {"target_x:", "  target_x: 41.18"},
                              {"target_y:", "  target_y: -2.0"},
                              {"conflict_x:", "  conflict_x: -6.0"},
                              {"conflict_y:", "  conflict_y: -8.52"}});
  const std::string car_problem = OcclusionProblem(far_truck, 5.0);
  EXPECT_NE(car_problem.find("car hidden by the truck for"), std::string::npos) << car_problem;

  EXPECT_EQ(OcclusionProblem(kSuites / "dos100/DOS_01_1.yaml", 5.0), "");
  // DOS_01 with the trucks parked 40 m further on: nothing stands between ego and walker.
  const auto open_gap = BrokenCopy(
      "DOS_01_1", {{"truck1_s:", "  truck1_s: 55.72"}, {"truck2_s:", "  truck2_s: 62.97"}});
  const std::string walker_problem = OcclusionProblem(open_gap, 5.0);
  EXPECT_NE(walker_problem.find("never hidden"), std::string::npos) << walker_problem;
  std::filesystem::remove_all(far_runner.parent_path());
}

}  // namespace
}  // namespace loopbench::scenarios
