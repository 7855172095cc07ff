// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "loopbench/common/ids.h"
#include "loopbench/common/pose2.h"
#include "loopbench/common/random.h"
#include "loopbench/common/world_view.h"

namespace loopbench::sim {

/// What SumoTraffic needs to start.
struct SumoTrafficParams {
  std::filesystem::path net_file;
  std::uint64_t seed{0};
  int background_vehicles{0};
  double background_radius{0.0};  ///< m; > 0 prefers origins within it of ego_start.
  Pose2 ego_start;                ///< Box centre.
  double ego_length{4.89};        ///< m.
  double ego_width{2.12};         ///< m.
  std::vector<Vec2> ego_route;    ///< Optional planned path of the ego, in driving order.
  /// Bench2Drive's BackgroundActivity density near the ego (background_activity.cc) instead
  /// of background_vehicles on random routes.
  bool density{false};
  int pedestrians{0};  ///< SUMO persons kept walking the sidewalks near the ego.
};

/// The libsumo bridge: SUMO in process, in lockstep with the World. The only file that knows
/// libsumo; SUMO's string ids stay inside it (ActorIds outside). At most one instance per
/// process (libsumo is process-global): a second one throws. Not thread-safe.
class SumoTraffic {
 public:
  /// `allocate_id` hands out the episode's ActorIds in creation order.
  /// @throws std::runtime_error when SUMO cannot start or another instance exists.
  SumoTraffic(const SumoTrafficParams& params, std::function<ActorId()> allocate_id);
  ~SumoTraffic();
  SumoTraffic(const SumoTraffic&) = delete;
  SumoTraffic& operator=(const SumoTraffic&) = delete;

  /// Mirrors a scripted actor into SUMO (so traffic reacts to it) from the next Step on.
  void AddMirrored(ActorId id, ActorKind kind, const Pose2& pose, double length, double width);
  void RemoveMirrored(ActorId id);
  /// Pose (box centre) and speed (m/s) pushed into SUMO on the next Step.
  void SetMirroredPose(ActorId id, const Pose2& pose, double speed);
  void SetEgo(const Pose2& pose, double speed);

  /// Adds a SUMO-driven vehicle at the lane nearest `pose` (box centre), with a seeded random
  /// route from there. It is not replaced when it arrives.
  /// With `destination`: SUMO's fastest route to the lane nearest it.
  ActorId AddTrafficVehicle(const Pose2& pose, double speed, const Vec2* destination = nullptr);

  /// Pushes the mirrored poses, steps SUMO one tick, reads the traffic back and tops the
  /// background up. @throws std::runtime_error with SUMO's message when SUMO fails.
  void Step();

  /// m from `point` to the edge of the nearest lane of any kind (0 on a lane).
  double DistanceOffLanes(Vec2 point) const;
  /// Removes a SUMO-driven vehicle now (background ones are replaced by the top-up).
  void RemoveDriven(ActorId id);
  /// Holds a SUMO-driven vehicle at speed 0 (true) or gives it back to SUMO's car following.
  void HoldSpeed(ActorId id, bool hold);
  /// Caps every SUMO-driven vehicle's speed, m/s; 0 lifts the cap.
  void SetMaxSpeed(double speed);
  /// Keeps SUMO lane `lane_id` free of SUMO-driven vehicles (removed each Step) while closed.
  void CloseLane(const std::string& lane_id, bool closed);
  /// Whether the background traffic is topped up to its target.
  void SetSpawning(bool on) { spawning_ = on; }
  /// Density mode: no ego-lane car is (re)spawned nearer than `space` m ahead of the ego's
  /// front bumper as it stands now (LeaveSpaceInFront).
  void LeaveSpaceAhead(double space);
  /// Density mode: the road cars ahead of the ego keep `space` m further away (extend_road_exit).
  void ExtendRoadExit(double space) { exit_space_ = std::max(space, 0.0); }
  /// Density mode: no car is spawned within `radius` m of `centre` (clear_junction); with
  /// `entries_only`, only the junction-entry sources there stop (stop_entries) until undone.
  void BlockSpawns(Vec2 centre, double radius, bool entries_only, bool blocked);
  /// Whether the density mode's opposite-lane sources run (ChangeOppositeBehavior(active)).
  void SetOppositeSources(bool on) { opposite_on_ = on; }

  /// The role of a SUMO-driven vehicle in the density mode (for tests and benchmarks).
  enum class Role { kRandom, kFree, kRoad, kOpposite, kJunction };
  /// Role of `id`, kRandom when unknown or not in the density mode.
  Role RoleOf(ActorId id) const;

  /// The traffic lights' ids, sorted.
  std::vector<std::string> SignalIds() const;
  /// The light's whole state string (SUMO's "rrGG..."). @throws std::invalid_argument if unknown.
  std::string SignalString(const std::string& signal_id) const;
  /// Holds the light at `state` until ResumeSignal.
  void HoldSignal(const std::string& signal_id, const std::string& state);
  void ResumeSignal(const std::string& signal_id);

  /// SUMO-driven actors after the last Step (background = true), sorted by id.
  const std::vector<ActorView>& actors() const { return actors_; }

  /// The state of link `link_index` of traffic light `signal_id`; kOff when unknown.
  SignalState Signal(const std::string& signal_id, int link_index) const;

 private:
  struct Mirrored {
    std::string sumo_id;
    std::string type;
    Pose2 pose;
    double length{0.0};
    double width{0.0};
    double speed{0.0};
    std::vector<std::string> route_edges;  ///< The planned route's edges, when known.
    bool on_route{false};                  ///< Moved along route_edges (keepRoute=1).
    /// In SUMO. A scripted actor standing beside the lanes (a walker or cyclist waiting on the
    /// sidewalk) is taken out, so that SUMO does not map it into the nearest lane.
    bool in_sumo{true};
  };
  struct Driven {
    std::string sumo_id;
    ActorKind kind{ActorKind::kVehicle};
    bool replace_on_arrival{true};
    double length{0.0};
    double width{0.0};
    bool seen{false};  ///< On the network at least once (sizes read).
    // Density mode only.
    Role role{Role::kRandom};
    int source{-1};          ///< Junction-entry source index (kJunction).
    std::string lane{};      ///< SUMO lane now (may be internal).
    int lane_index{0};       ///< Index of the last normal lane.
    double lane_pos{0.0};    ///< m, front bumper along `lane`.
    double s{0.0};           ///< m along the ego's road chain, front bumper (kRoad).
    bool on_chain{false};    ///< `s` is known.
    double set_speed{-2.0};  ///< Last speed given to SUMO, m/s (-2: none).
    std::int64_t spawn_step{0};
    Vec2 position{};  ///< Box centre after the last Step.
  };
  struct EntrySource {
    std::string edge;
    int lane_index{0};
    double pos{0.0};  ///< m along the lane.
    Pose2 spot;       ///< There, heading along the lane.
    bool active{false};
    ActorId last;
  };
  struct Zone {
    Vec2 centre;
    double radius{0.0};
    bool entries_only{false};
  };
  /// The density mode's state: the ego's road as a chain of SUMO edges and its sources.
  struct Density {
    std::vector<std::string> chain;                  // normal edges in driving order
    std::vector<double> chain_start;                 // m of chain coordinate where each begins
    std::map<std::string, int> chain_index;          // first index of each edge
    std::map<std::string, std::string> opposite;     // edge -> opposite edge
    std::map<std::string, std::string> junction_of;  // edge -> junction at its end
    std::map<std::string, std::vector<std::string>> incoming;  // junction -> normal edges
    std::map<std::string, double> lane_speed;                  // lane -> speed limit, m/s
    std::string ego_edge;                                      // last normal edge of the ego
    std::string ego_lane;                                      // last normal lane of the ego
    double ego_s{0.0};                                         // m along the chain, front bumper
    double ego_lane_pos{0.0};                                  // m along ego_lane
    bool ego_on_chain{false};
    bool ego_internal{false};  // the ego is inside a junction
    double ego_speed{0.0};
    std::string junction;  // the junction whose entries are active, or empty
    std::vector<EntrySource> entries;
    double front_floor{-INFINITY};  // chain m: no ego-lane spawn ahead of the ego below it
    std::vector<Zone> zones;
    bool initialised{false};
  };

  void AddEgo(const SumoTrafficParams& params);
  void InsertMirrored(Mirrored* mirrored);
  void SpawnBackground();
  /// Adds one random background car away from the ego; false when every try fell near it.
  bool SpawnOneBackground();
  std::vector<std::string> RandomRoute(const std::string& origin);
  void PushMirrored(Mirrored& mirrored);
  /// Whether a mirrored actor at `pose` stands in a lane passenger cars use: its centre
  /// within half the nearest one's width of its centre line.
  bool InPassengerLane(const Pose2& pose) const;
  void ReadActors();
  void RemoveFromClosedLanes();
  /// Brakes a background car that would run into the ego straight ahead of it: SUMO's
  /// car-following sees the ego only as the leader on its own lane, not standing at an angle
  /// across a junction's internal lanes (DOS_03_1: rear-ended while turning left).
  void KeepClearOfEgo();
  std::vector<std::string> EdgesAlong(const std::vector<Vec2>& points) const;
  // Density mode and pedestrians (background_activity.cc).
  void StartDensity();
  void TrackDensity(Driven& driven, double speed);
  void TrackEgoOnChain();
  void SetChain(std::vector<std::string> chain);
  void StepDensity();
  void DensityRemovals();
  void DensityRoad();
  void DensityOpposite();
  void DensityJunction();
  void DensitySpeeds();
  bool ChainToLane(double s, int lane_index, std::string* edge, double* pos) const;
  bool SpawnClear(const Pose2& spot, bool entry) const;
  Pose2 LanePose(const std::string& edge, int lane_index, double pos) const;
  ActorId SpawnDensityCar(const std::string& edge, int lane_index, double pos, Role role,
                          std::vector<std::string> route);
  double EgoTargetSpeed();
  /// The approach edge of the ego's junction where a car (or the ego) has stood at the end
  /// for kEntryPatience without a light to wait for, else empty.
  std::string StarvedEntry() const;
  void StartPedestrians();
  void StepPedestrians();

  std::function<ActorId()> allocate_id_;
  RandomStream random_;
  int background_target_{0};
  std::vector<std::string> edges_;         // passenger edges, sorted
  std::vector<std::string> origin_edges_;  // preferred origins, sorted
  Mirrored ego_;
  std::map<ActorId, Mirrored> mirrored_;        // scripted actors, by id
  std::map<ActorId, Driven> driven_;            // SUMO-driven vehicles, by id
  std::map<std::string, ActorId> pedestrians_;  // SUMO persons seen, by SUMO id
  std::uint64_t next_sumo_index_{0};
  bool spawning_{true};
  double max_speed_{0.0};                            // m/s, 0: no cap
  std::set<ActorId> held_;                           // SUMO-driven vehicles held at speed 0
  std::set<std::string> closed_lanes_;               // SUMO lane ids
  std::map<std::string, std::string> held_signals_;  // tls id -> its program before

  std::vector<ActorView> actors_;

  bool density_on_{false};
  bool opposite_on_{true};
  double exit_space_{0.0};  // m added to r_min and r_max for the road cars ahead
  Density density_;
  std::int64_t step_count_{0};
  int pedestrian_target_{0};
  std::vector<std::string> sidewalk_edges_;  // sorted
  std::map<std::string, Vec2> sidewalk_middle_;
  std::set<std::string> our_persons_;  // persons we added
};

}  // namespace loopbench::sim
