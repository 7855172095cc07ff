// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The per-episode run of a scenario: sampled parameters, resolved poses, trigger and behaviour
// states. The runner starts it with the world it drives and ticks it once per tick.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "loopbench/common/ids.h"
#include "loopbench/common/route.h"
#include "loopbench/common/time.h"
#include "loopbench/common/world_view.h"
#include "loopbench/routes/road_network.h"
#include "loopbench/scenarios/scenario.h"
#include "loopbench/scenarios/scenario_file.h"

namespace loopbench::scenarios {

/// An actor the scenario asks the world to add.
struct ActorSpawn {
  std::string name;  ///< "<scenario>/<actor>", for messages.
  ActorKind kind{ActorKind::kVehicle};
  std::string model;   ///< As written (car, police, ambulance, bicycle, cone, ...).
  std::string colour;  ///< As written; empty: default.
  bool emergency{false};
  bool lights_on{false};
  Pose2 pose;          ///< Footprint centre.
  double length{4.5};  ///< m.
  double width{1.9};   ///< m.
};

/// A background-traffic hook (Bench2Drive's BackgroundActivity, catalogue 1.4) with its
/// evaluated arguments. `reset` undoes every hook of the scenario.
struct BackgroundHook {
  std::string name;  ///< leave_space_in_front, set_max_speed, remove_road_lane, ...
  std::map<std::string, double> numbers;     ///< SI except set_max_speed (km/h, as CARLA).
  std::map<std::string, std::string> words;  ///< e.g. lane: right, active: false.
  std::map<std::string, Vec2> points;        ///< e.g. leave_crossing_space point.
};

/// What the scenario needs from the simulation. The runner implements it over sim::World;
/// hooks the world cannot do yet keep their no-op defaults (the scenario still runs: the engine
/// moves every scripted actor itself, with sim's controllers, and only tells the world where).
class ScenarioWorld {
 public:
  virtual ~ScenarioWorld() = default;
  /// Adds a scripted actor at its pose; the scenario moves it every tick with Move.
  virtual ActorId Spawn(const ActorSpawn& spawn) = 0;
  /// Contacts of the ego that began during the world's last step (an ActorFlow stops ignoring
  /// vehicles once one of its cars has collided). None by default.
  virtual const std::vector<ContactEvent>& NewContacts() const;
  virtual void Move(ActorId id, const Pose2& pose, Vec2 velocity) = 0;
  virtual void Remove(ActorId id) = 0;
  /// Forces a signal link to `state` until ReleaseSignals.
  virtual void OverrideSignal(const std::string& /*signal_id*/, int /*link_index*/,
                              SignalState /*state*/) {}
  /// Gives every overridden link back to its programme.
  virtual void ReleaseSignals() {}
  virtual void Background(const BackgroundHook& /*hook*/) {}
  /// Opens (or shuts) a door of a scripted actor; `left` is the side seen from the actor.
  virtual void SetDoor(ActorId /*id*/, bool /*left*/, bool /*open*/) {}
};

/// A scenario criterion's verdict, reported on the tick it is decided.
struct CriterionEvent {
  std::string criterion;  ///< scenario_timeout, yield_to_emergency_vehicle, collision.
  bool failed{false};
  double penalty{1.0};  ///< Bench2Drive's multiplier when failed (0.7 for both).
  std::string message;
};

/// What the scenario tells the runner after a tick.
struct ScenarioTickResult {
  bool triggered{false};  ///< The ego has passed T.
  bool ended{false};      ///< The scenario finished (its actors are gone).
  /// Bench2Drive suspends AgentBlockedTest while a ScenarioTimeout runs.
  bool suspend_agent_blocked{false};
  /// False while a TwoWays scenario allows driving in the opposite lane.
  bool wrong_direction_test{true};
  double throttle_noise{0.0};  ///< Add to the planner's throttle, then clamp (ControlLoss).
  double steer_noise{0.0};     ///< Add to the planner's steer, then clamp.
  std::vector<CriterionEvent> events;
};

/// One actor as the scenario sees it.
struct ScenarioActorState {
  std::string name;
  ActorId id;     ///< Null while hidden or after removal.
  Pose2 pose;     ///< Spawn pose until it moves.
  Vec2 velocity;  ///< m/s.
  double length{4.5};
  double width{1.9};
  bool visible{false};
  bool removed{false};
  bool moving{false};  ///< A motion behaviour drives it now.
};

/// The per-episode state of a scenario. Construction samples the parameters from `seed` and
/// resolves every placement on the map; nothing touches a world before Start.
class ScenarioEpisode {
 public:
  /// @throws InputError (file:line:column of the scenario) when a placement, lane, junction or
  /// trigger cannot be resolved on this map and route, or two actors overlap at spawn.
  ScenarioEpisode(std::shared_ptr<const Scenario> scenario, const routes::RoadNetwork& network,
                  const DenseRoute& route, std::uint64_t seed);
  ~ScenarioEpisode();
  ScenarioEpisode(ScenarioEpisode&&) noexcept;
  ScenarioEpisode& operator=(ScenarioEpisode&&) noexcept;

  /// Every problem resolution found (the constructor throws the first); for validate.
  static std::vector<Diagnostic> Check(std::shared_ptr<const Scenario> scenario,
                                       const routes::RoadNetwork& network, const DenseRoute& route,
                                       std::uint64_t seed);

  /// Where the ego starts when the scenario moves it (ParkingExit), else nullopt.
  std::optional<Pose2> ego_start() const;
  /// Spawns the actors that exist from tick 0 and applies the scenario's background hooks.
  void Start(ScenarioWorld& world);
  /// One tick, after the world stepped: fires triggers, advances behaviours, moves actors.
  /// `actors` are the world's (the scenario's own actors among them are ignored: the engine
  /// knows where it put them); actors that brake for vehicles see the others.
  ScenarioTickResult Tick(loopbench::Tick tick, const EgoState& ego,
                          const std::vector<ActorView>& actors);

  const Scenario& scenario() const;
  /// A sampled parameter: its number, or NaN for a word.
  double Parameter(const std::string& name) const;
  /// A sampled parameter's word, or its number as text.
  std::string ParameterText(const std::string& name) const;
  /// The trigger point T and its distance from the route start.
  const Pose2& trigger_pose() const;
  double trigger_s() const;
  /// A named point, resolved.
  std::optional<Pose2> Point(const std::string& name) const;
  /// Scenario actors in declaration order, then flow actors in spawn order.
  const std::vector<ScenarioActorState>& actors() const;
  const ScenarioActorState* FindActor(const std::string& name) const;
  bool triggered() const;
  bool ended() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace loopbench::scenarios
