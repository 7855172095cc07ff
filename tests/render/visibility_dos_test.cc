// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Issue 9 item 4: the occlusion of DOS_01 and DOS_04 really happens in the cameras. The cases
// of dos100 run with an ego driving the route at a steady speed, the scenario moving its actors,
// and the instance render of the six Bench2Drive cameras (400 x 225, town geometry included)
// saying what each camera sees of the hidden actor.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "loopbench/render/visibility.h"

#include "scenario_run.h"

namespace loopbench::render {
namespace {

using scenarios::ScenarioActorState;
using scenarios::test_support::kSuites;
using scenarios::test_support::ScenarioRun;

/// The scenario's actors as the cameras draw them (DOS names: walker*, truck*, car, runner).
std::vector<ActorView> Actors(ScenarioRun& run) {
  std::vector<ActorView> actors;
  std::uint32_t id = 0;
  for (const ScenarioActorState& state : run.episode().actors()) {
    ++id;
    if (!state.visible || state.removed) continue;
    ActorView actor;
    actor.id = ActorId{id};
    actor.pose = state.pose;
    actor.length = state.length;
    actor.width = state.width;
    if (state.name.starts_with("walker")) {
      actor.kind = ActorKind::kPedestrian;
      actor.height = 1.8;
    } else if (state.name.starts_with("truck")) {
      actor.subtype = ActorSubtype::kTruck;
      actor.height = 2.5;  // carlacola
    }
    actors.push_back(actor);
  }
  return actors;
}

ActorId IdOf(ScenarioRun& run, const std::string& name) {
  std::uint32_t id = 0;
  for (const ScenarioActorState& state : run.episode().actors()) {
    ++id;
    if (state.name == name) return ActorId{id};
  }
  ADD_FAILURE() << "no actor " << name;
  return {};
}

/// What the six cameras see of `target` now: the largest visible fraction and visible pixels.
struct Seen {
  double best_fraction{0.0};
  std::int64_t visible_pixels{0};
  std::int64_t total_pixels{0};
};

class DosVisibility : public ::testing::Test {
 protected:
  void SetUp() override {
    for (CameraSpec camera : Bench2DriveCameraRig()) {
      camera.width = 400;
      camera.height = 225;
      rig_.push_back(camera);
    }
  }

  Seen Look(VisibilityRenderer& renderer, ScenarioRun& run, ActorId target) {
    SceneSnapshot snapshot;
    snapshot.ego = run.ego();
    snapshot.actors = Actors(run);
    Seen seen;
    for (const CameraVisibility& camera : renderer.Measure(snapshot, rig_, {target})) {
      for (const ActorVisibility& actor : camera.actors) {
        seen.best_fraction = std::max(seen.best_fraction, actor.fraction);
        seen.visible_pixels += actor.visible_pixels;
        seen.total_pixels += actor.total_pixels;
      }
    }
    return seen;
  }

  std::vector<CameraSpec> rig_;
};

// The walker stands on the sidewalk in the trucks' gap: seen at T, hidden behind the first
// truck as the ego approaches, seen again when it steps out between them.
TEST_F(DosVisibility, Dos01WalkerSeenAtTriggerHiddenThenSeenAsItStepsOut) {
  ScenarioRun run(kSuites / "dos100/DOS_01_1.yaml");
  constexpr double kSpeed = 6.0;  // m/s
  while (!run.episode().triggered()) run.Drive(kSpeed, 0.05);
  VisibilityRenderer renderer(run.network());
  const ActorId walker = IdOf(run, "walker");
  const Pose2 trigger = run.ego().pose;
  auto lateral = [&] {  // walker's centre, m left of the ego's lane at T
    return trigger.ToLocal(run.episode().FindActor("walker")->pose.position).y;
  };

  const Seen at_trigger = Look(renderer, run, walker);
  EXPECT_GT(at_trigger.total_pixels, 0);
  EXPECT_GT(at_trigger.best_fraction, 0.5) << "walker not seen on the sidewalk at T";

  bool hidden = false, seen_again = false;
  for (int tick = 0; tick < 120 && !seen_again; ++tick) {
    run.Drive(kSpeed, 0.05);
    if (run.episode().FindActor("walker")->removed) break;
    const Seen now = Look(renderer, run, walker);
    if (!hidden) {
      ASSERT_LT(lateral(), -1.5) << "the walker reached the ego's lane without being hidden";
      hidden = now.total_pixels > 0 && now.visible_pixels == 0;
    } else if (now.best_fraction > 0.5) {
      EXPECT_LT(lateral(), 0.0) << "seen again only after it crossed the ego's lane";
      seen_again = true;
    }
  }
  EXPECT_TRUE(hidden);
  EXPECT_TRUE(seen_again);
}

// The runner crosses from the left behind the truck column: no camera sees a pixel of it
// until it clears the truck lane, and then the cameras do.
TEST_F(DosVisibility, Dos04RunnerInvisibleToEveryCameraUntilItClearsTheTrucks) {
  ScenarioRun run(kSuites / "dos100/DOS_04_1.yaml");
  constexpr double kSpeed = 8.0;  // m/s
  while (!run.episode().triggered()) run.Drive(kSpeed, 0.05);
  VisibilityRenderer renderer(run.network());
  const ActorId runner = IdOf(run, "runner");
  const Pose2 trigger = run.ego().pose;
  // Cleared once no part of it (2.1 m half length, crossing) is left of the truck lane.
  const double cleared =
      trigger.ToLocal(run.episode().FindActor("truck1")->pose.position).y + 1.3 + 2.1;
  int hidden_ticks = 0;
  bool seen = false;
  for (int tick = 0; tick < 300 && !seen; tick += 2) {
    const ScenarioActorState* state = run.episode().FindActor("runner");
    if (state->removed) break;
    const Seen now = Look(renderer, run, runner);
    if (trigger.ToLocal(state->pose.position).y > cleared) {
      EXPECT_EQ(now.visible_pixels, 0) << "runner seen " << tick * 0.05 << " s after T";
      hidden_ticks += now.total_pixels > 0 ? 1 : 0;  // in some camera's view, yet hidden
    } else {
      seen = now.visible_pixels > 0;
    }
    run.Drive(kSpeed, 0.1);
  }
  EXPECT_GT(hidden_ticks, 10);
  EXPECT_TRUE(seen) << "the runner never shows after it clears the trucks";
}

}  // namespace
}  // namespace loopbench::render
