// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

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
    double speed{0.0};
    std::vector<std::string> route_edges;  ///< The planned route's edges, when known.
    bool on_route{false};                  ///< Moved along route_edges (keepRoute=1).
  };
  struct Driven {
    std::string sumo_id;
    ActorKind kind{ActorKind::kVehicle};
    bool replace_on_arrival{true};
    double length{0.0};
    double width{0.0};
    bool seen{false};  ///< On the network at least once (sizes read).
  };

  void AddEgo(const SumoTrafficParams& params);
  void InsertMirrored(Mirrored* mirrored);
  void SpawnBackground();
  std::vector<std::string> RandomRoute(const std::string& origin);
  void PushMirrored(Mirrored& mirrored);
  void ReadActors();
  void RemoveFromClosedLanes();
  std::vector<std::string> EdgesAlong(const std::vector<Vec2>& points) const;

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
};

}  // namespace loopbench::sim
