// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "loopbench/common/pose2.h"
#include "loopbench/common/world_view.h"

namespace loopbench::routes {

/// What a lane is for, from SUMO's allow/disallow classes.
enum class LaneType : std::uint8_t { kDriving, kSidewalk, kBike, kParking, kShoulder, kOther };

/// One lane of a SUMO network, in the world frame (the net's own coordinates).
struct Lane {
  std::string id;       ///< SUMO lane id, e.g. "e3_1".
  std::string edge_id;  ///< SUMO edge id.
  int index{0};         ///< 0 is the rightmost lane of its edge.
  LaneType type{LaneType::kDriving};
  bool internal{false};       ///< Inside a junction (SUMO internal edge, id starts with ':').
  std::vector<Vec2> shape;    ///< Centre line, in driving direction, at least two points.
  double width{3.2};          ///< m.
  double speed_limit{13.89};  ///< m/s.
  double length{0.0};         ///< m, along the shape.
  bool crossing{false};       ///< A pedestrian crossing (SUMO function="crossing"); type kOther.
  bool walking_area{false};   ///< A walking area polygon (function="walkingarea"); type kOther.
  int junction{
      -1};  ///< Junction the lane ends at (internal lanes: the one they are inside), or -1.
  /// The lane of the opposite direction to its left (SUMO <neigh>, else found by geometry on
  /// two-way roads), -1 when none: where a car overtakes into.
  int opposite{-1};
};

/// A SUMO junction (internal junctions of split turns are left out).
struct Junction {
  std::string id;
  /// SUMO type: "priority", "traffic_light", "allway_stop", "priority_stop" (two-way stop),
  /// "right_before_left", "dead_end", ...
  std::string type;
  Vec2 position;
  std::vector<Vec2> shape;          ///< Outline polygon; may be empty for dead ends.
  std::vector<int> incoming_lanes;  ///< Lanes ending at the junction (indices into lanes()).
};

/// A parked-car slot on a parking lane.
struct ParkingSlot {
  int lane{-1};   ///< Index into RoadNetwork::lanes().
  double s{0.0};  ///< m along the lane, the slot's centre.
  Pose2 pose;     ///< Slot centre on the lane's centre line, heading along the lane.
};

/// The stop line of a lane that must stop at a stop sign (all-way or two-way stop).
struct StopSignLine {
  std::string junction_id;
  std::string lane_id;  ///< The approaching lane.
  bool all_way{false};  ///< SUMO allway_stop (every approach stops); else a two-way stop.
  Pose2 pose;           ///< Middle of the line (the lane's end), heading of travel.
  Vec2 left;            ///< Line end on the lane's left edge.
  Vec2 right;           ///< Line end on the lane's right edge.
};

/// The next place a lane makes a car stop or enter a junction, seen from a position on it.
struct StopAhead {
  double distance{0.0};   ///< m from the queried s to the lane's end (the stop line).
  int junction{-1};       ///< Junction at the lane's end, -1 when the lane ends in none.
  std::string signal_id;  ///< Traffic light of the lane's links, empty when none.
  bool stop_sign{false};  ///< A stop sign (all-way or two-way) stops this lane.
  Pose2 line;             ///< The lane's end, heading of travel.
};

/// A directed lane-to-lane connection (through a junction, via an internal lane when present).
struct Connection {
  int from_lane{-1};  ///< Index into RoadNetwork::lanes().
  int to_lane{-1};
  int via_lane{-1};     ///< Internal lane through the junction, -1 when none.
  char direction{'s'};  ///< SUMO dir: s, l, r, t (turn), L, R (partial).
  /// SUMO link state: M major, m minor (yield), s stop sign, w all-way stop, = equal,
  /// O/o off, and for signalised links the state at build time.
  char state{'M'};
  std::string signal_id;  ///< Controlling traffic light, empty when none.
  int link_index{-1};
};

/// Where a point lies relative to a lane.
struct LanePosition {
  int lane{-1};                    ///< Index into RoadNetwork::lanes().
  double s{0.0};                   ///< m along the lane from its start.
  double lateral{0.0};             ///< m, positive to the left of the centre line.
  double distance{0.0};            ///< m, |lateral| clamped at the lane ends (point-to-polyline).
  double heading_difference{0.0};  ///< rad, query heading minus lane heading, wrapped.
  Pose2 projection;                ///< Closest centre-line point and lane heading there.
};

/// A SUMO road network: lanes, connections and signals. Immutable after Load.
class RoadNetwork {
 public:
  /// Newest <net version> accepted (major, minor): what the installed SUMO 1.15 can read.
  static constexpr int kMaxNetVersionMajor = 1;
  static constexpr int kMaxNetVersionMinor = 16;

  /// Reads a SUMO .net.xml. Lane types come from allow/disallow (exactly "pedestrian":
  /// sidewalk, exactly "bicycle": bike, disallow="all" or no passenger cars: other, else
  /// driving), refined by the edge's per-lane type list ("sidewalk|shoulder|driving", as CARLA's
  /// nets have) into shoulder and parking, or by a lane <param key="loopbench.lane_type">
  /// (driving, sidewalk, bike, parking, shoulder) as the built-in towns have. Net versions newer
  /// than kMaxNetVersion are refused.
  /// @throws InputError naming the file, the element and the reason when the file is missing,
  /// malformed, or from a SUMO newer than the installed one.
  static RoadNetwork Load(const std::filesystem::path& net_file);

  RoadNetwork();
  ~RoadNetwork();
  RoadNetwork(RoadNetwork&&) noexcept;
  RoadNetwork& operator=(RoadNetwork&&) noexcept;

  const std::filesystem::path& file() const;
  const std::vector<Lane>& lanes() const;
  const std::vector<Connection>& connections() const;
  /// Index of the lane with this SUMO id, or -1.
  int FindLane(const std::string& lane_id) const;
  /// Lane positions of lanes leaving `lane` (connections from it), in file order.
  std::vector<const Connection*> ConnectionsFrom(int lane) const;

  /// The closest lane of the given type to `pose` (heading used only for heading_difference),
  /// or nullopt when the network has no lane of that type.
  std::optional<LanePosition> NearestLane(const Pose2& pose,
                                          LaneType type = LaneType::kDriving) const;

  /// Every lane of the given type whose centre line passes within `radius` of `pose`, each with
  /// its closest position, sorted by distance (then lane index).
  std::vector<LanePosition> LanesWithin(const Pose2& pose, double radius,
                                        LaneType type = LaneType::kDriving) const;

  /// The stop line of every signalised connection's incoming lane, one per (signal, link index),
  /// sorted by (signal, link index). Pedestrian links (from walking areas) have none.
  std::vector<StopLine> StopLines() const;

  /// Junctions in file order.
  const std::vector<Junction>& junctions() const;
  /// Index of the junction with this SUMO id, or -1.
  int FindJunction(const std::string& junction_id) const;

  /// The adjacent lane of the same edge on the left (higher index) or right, -1 when none.
  /// Any lane type: a driving lane's right neighbour may be a parking lane or sidewalk.
  int LeftLane(int lane) const;
  int RightLane(int lane) const;
  /// Lane::opposite of `lane`, -1 when none.
  int OppositeLane(int lane) const;

  /// Whether `point` lies inside a junction's outline; its index, or -1.
  int JunctionAt(Vec2 point) const;
  /// Whether `point` lies on a lane of the given type (within half its width of the centre
  /// line). Sidewalks include walking areas and crossings when `type` is kSidewalk.
  bool IsOn(Vec2 point, LaneType type) const;

  /// The junction at the end of `lane` and its stop line, from arc length `s` on; nullopt
  /// when the lane ends at no junction.
  std::optional<StopAhead> StopLineAhead(int lane, double s) const;

  /// The stop line of every approach lane that a stop sign stops (all of its links have state
  /// s or w: a major road's lane whose left turn alone must stop is not an approach that stops),
  /// sorted by (junction, lane). These are the stop signs.
  std::vector<StopSignLine> StopSigns() const;

  /// Parked-car slots: every kParkingSlotLength along each parking lane, leaving half a slot
  /// at both ends; sorted by (lane, s).
  std::vector<ParkingSlot> ParkingSlots() const;
  static constexpr double kParkingSlotLength = 6.0;  ///< m per parked car.

  /// The net's <location netOffset>: net = original + offset.
  Vec2 net_offset() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace loopbench::routes
