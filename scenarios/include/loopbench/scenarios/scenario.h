// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The parsed form of a scenario file (docs/scenario_language.md). Immutable once loaded: the
// per-episode state (sampled parameters, actor poses, trigger states) lives in ScenarioEpisode.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "loopbench/common/vec2.h"

namespace loopbench::scenarios {

/// Where something was written: file, 1-based line and column (0 when unknown).
struct SourceMark {
  std::string file;
  int line{0};
  int column{0};
  /// "file:line:column".
  std::string ToString() const;
};

struct ValueNode;  // private: scenarios/src/value.h

/// A number or a word as written in a scenario file: a literal, a range `{from: a, to: b}`
/// sampled once per episode, a parameter `$name`, or a formula over them (`$distance + 10`).
class Value {
 public:
  Value() = default;
  explicit Value(std::shared_ptr<const ValueNode> node) : node_(std::move(node)) {}
  bool empty() const { return node_ == nullptr; }
  const ValueNode* node() const { return node_.get(); }
  const std::shared_ptr<const ValueNode>& shared() const { return node_; }

 private:
  std::shared_ptr<const ValueNode> node_;
};

/// What a placement is measured from.
enum class Anchor {
  kAbsolute,       ///< `at: [x, y]` in the net frame.
  kRoute,          ///< s metres along the route from its start.
  kTrigger,        ///< s metres along the route from the trigger point T.
  kJunctionEntry,  ///< The last route point before the n-th junction after T.
  kJunctionExit,   ///< The first route point after the n-th junction after T.
  kActor,          ///< Another actor's spawn pose (s forward, lateral to its right).
  kPoint,          ///< A named point of the scenario.
  kEgo,            ///< The ego's pose when the placement is evaluated.
};

/// A pose in the world given relative to the route, a lane, a junction or another actor.
/// Lateral offsets are positive to the RIGHT of the lane's driving direction (Bench2Drive's
/// convention); `side: left` mirrors them.
struct Placement {
  Anchor anchor{Anchor::kTrigger};
  std::string ref;  ///< Actor or point name (kActor, kPoint).
  Value x, y;       ///< kAbsolute.
  Value s;          ///< m along the anchor's direction (negative: behind).
  Value lane;       ///< route (default), right, left, opposite, sidewalk, parking, rightmost.
  Value lateral;    ///< m to the right of the chosen lane's centre.
  Value side;       ///< right (default) or left: the side `lane` and `lateral` refer to.
  Value heading;    ///< degrees counter-clockwise from the lane direction.
  Value junction;   ///< 1 = first junction after T (kJunctionEntry/Exit).
  bool stop_at_junction{false};  ///< Walking along s stops before a junction (CARLA's next()).
  SourceMark mark;
};

/// A trigger or end condition. Conditions are checked once per tick; a node's clock (for
/// `time`, `ego_drove`) starts when the node starts.
struct Condition {
  enum class Kind {
    kAlways,
    kEgoNear,           ///< Ego within `amount` m of `point`.
    kEgoTimeToArrival,  ///< distance(ego, point) / ego speed < `amount` s (never while stopped).
    kTime,              ///< `amount` s since the node started.
    kEgoDrove,          ///< The ego drove `amount` m since the node started.
    kEgoPassed,         ///< The ego is past `point` (ahead along its heading).
    kEgoLeftJunction,   ///< The ego entered the n-th junction after T and left it.
    kActorNearEgo,      ///< `actor` within `amount` m of the ego.
    kActorDone,         ///< `actor`'s current motion finished (or it was removed).
    kActorAheadOfEgo,   ///< `actor` is ahead of the ego (past it by half their lengths).
    kAll,
    kAny,
  };
  Kind kind{Kind::kAlways};
  Placement point;
  std::string actor;
  Value amount;
  Value delay;  ///< s the condition must have held before it counts (0: at once).
  std::vector<Condition> children;
  SourceMark mark;
};

/// Arguments of a behaviour or background hook, by key (the keys each kind takes are fixed).
struct Arguments {
  std::map<std::string, Value> values;
  std::map<std::string, Placement> points;
  std::map<std::string, std::vector<Placement>> point_lists;
  std::map<std::string, std::vector<std::string>> names;
};

/// One node of a behaviour tree.
struct Behaviour {
  enum class Kind {
    kSequence,      ///< Children one after another.
    kParallel,      ///< Children together; done when all are done.
    kRace,          ///< Children together; done when one is done.
    kWait,          ///< Until `condition` holds.
    kAppear,        ///< Hidden actors appear at their spawn.
    kRemove,        ///< Actors are removed.
    kStop,          ///< Actors stop where they are (hand brake).
    kKeepVelocity,  ///< Straight along the heading at `speed` m/s (walkers, KeepVelocity).
    kDrive,  ///< Follow the lane (or `target`) at `speed` m/s (BasicAgent, constant velocity).
    kCutIn,  ///< One lane change towards `direction`, then keep going.
    kSyncArrival,    ///< Speed set so that actor and ego reach their targets together.
    kChaseEgo,       ///< Ego speed + `speed_over_ego`, tailgating when blocked (emergency vehicle).
    kActorFlow,      ///< Cars or bicycles from `source` to `sink` every U(gap) m.
    kOpenDoor,       ///< The actor opens a door.
    kTrafficLights,  ///< Override the lights of the n-th junction after T.
    kBackground,     ///< A background-traffic hook.
    kControlNoise,   ///< Noise on the ego's control near `points` (ControlLoss).
    kCriterion,      ///< Turn a route criterion on or off (wrong-direction test).
  };
  Kind kind{Kind::kSequence};
  std::string hook;  ///< kBackground: the hook's name; kCriterion: the criterion's name.
  std::vector<Behaviour> children;
  Condition condition;              ///< kWait.
  std::vector<std::string> actors;  ///< The actors the node acts on.
  Arguments args;
  SourceMark mark;
};

/// How an actor is spawned. `appear: start` actors exist from tick 0, `trigger` ones appear
/// when the scenario triggers, `hidden` ones when an `appear` behaviour names them.
struct ActorDecl {
  std::string name;
  std::string kind;     ///< vehicle, emergency, bicycle, pedestrian, static.
  std::string model;    ///< e.g. car, van, police, ambulance, cone, warning_sign, debris.
  std::string colour;   ///< Free text for the cameras ("red", "#a0a0a0"); empty: default.
  Value length, width;  ///< m; empty: the kind's default.
  Placement spawn;
  std::string appear{"start"};  ///< start, trigger, hidden.
  bool lights_on{false};
  SourceMark mark;
};

/// A scenario-specific criterion (route criteria are always on).
struct CriterionDecl {
  std::string name;   ///< scenario_timeout, yield_to_emergency_vehicle, collision.
  std::string actor;  ///< yield_to_emergency_vehicle: the emergency vehicle.
  SourceMark mark;
};

/// A parameter of a scenario type: its default, which a route may override.
struct ParameterDecl {
  std::string name;
  Value value;
  std::string unit;  ///< Documentation only: m, m/s, km/h, deg, s, word.
  SourceMark mark;
};

/// A scenario: what a scenario file or a type template says. Immutable.
struct Scenario {
  std::string name;
  std::string type;  ///< The Bench2Drive type it instantiates, empty for a free scenario.
  std::string description;
  std::vector<std::string> abilities;  ///< Bench2Drive abilities (overtaking, merging, ...).
  std::string town;                    ///< Built-in town or .net.xml; empty in a template.
  std::vector<Vec2> keypoints;         ///< Net frame; empty in a template.
  int weather{-1};                     ///< One of Bench2Drive's 23 weather ids; -1: default.
  std::vector<ParameterDecl> parameters;
  Placement trigger;                   ///< The trigger point T (default: the route start).
  std::optional<Placement> ego_start;  ///< Where the ego starts instead of the route start.
  std::map<std::string, Placement> points;
  std::vector<ActorDecl> actors;
  std::vector<Behaviour> background;  ///< Hooks applied from tick 0 (kBackground nodes).
  Behaviour behaviour;                ///< Starts when the ego passes T.
  std::optional<Condition> end;       ///< Ends the scenario early; default: the behaviour ends.
  Value timeout;                      ///< s after T (Bench2Drive's ScenarioTimeout); empty: none.
  std::vector<CriterionDecl> criteria;
  int background_vehicles{-1};  ///< SUMO background vehicles; -1: the suite's.
  std::string file;             ///< Where it was read from.
  /// Where each top-level key (town, keypoints, weather, ...) was written.
  std::map<std::string, SourceMark> key_marks;

  const ActorDecl* FindActor(const std::string& actor_name) const;
};

}  // namespace loopbench::scenarios
