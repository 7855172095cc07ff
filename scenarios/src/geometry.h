// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Route and lane geometry for placing scenario actors: arc length along the route, junctions
// after the trigger, neighbouring lanes, lane-following paths.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "loopbench/common/route.h"
#include "loopbench/routes/road_network.h"

namespace loopbench::scenarios {

/// A polyline with arc length, for actors' paths.
class Path {
 public:
  Path() = default;
  explicit Path(std::vector<Vec2> points);
  double length() const { return s_.empty() ? 0.0 : s_.back(); }
  bool empty() const { return points_.size() < 2; }
  /// Pose at arc length s (clamped; extrapolated straight beyond either end).
  Pose2 At(double s) const;
  /// Arc length of the closest point to p.
  double Project(Vec2 p) const;
  const std::vector<Vec2>& points() const { return points_; }

 private:
  std::vector<Vec2> points_;
  std::vector<double> s_;
};

/// A point on a lane.
struct LanePoint {
  int lane{-1};
  double s{0.0};      ///< m along the lane.
  double right{0.0};  ///< m to the right of the centre line.
  Pose2 pose;         ///< The centre-line point, lane heading.
};

LanePoint ProjectOnLane(const routes::RoadNetwork& network, int lane, Vec2 p);

/// The lane next to `lane` on the same edge, one step right (-1) or left (+1), or -1.
int AdjacentLane(const routes::RoadNetwork& network, int lane, int step);

/// The connection a lane's traffic takes straight on ('s'), else its first one; nullptr at a
/// dead end.
const routes::Connection* StraightOnConnection(const routes::RoadNetwork& network, int lane);

/// Follows `lane` from arc length s, through connections (straight first), for `length` m.
std::vector<Vec2> FollowLane(const routes::RoadNetwork& network, int lane, double s, double length);

/// The pose `distance` m along the lanes from arc length s of `lane`: ahead through connections
/// (straight first) when positive, back through the lanes leading into it when negative; heading
/// of travel. Extrapolated straight where the lanes end.
Pose2 AlongLane(const routes::RoadNetwork& network, int lane, double s, double distance);

/// The route with arc length, junction spans and a progress tracker.
class RouteGeometry {
 public:
  explicit RouteGeometry(const DenseRoute& route);
  double length() const { return s_.empty() ? 0.0 : s_.back(); }
  /// Pose at route arc length s; beyond either end, extrapolated straight.
  Pose2 At(double s) const;
  /// Closest route arc length to p, searched from `from_index` over `window` points (all when
  /// window <= 0); updates *index.
  double Project(Vec2 p, size_t* index, int window) const;
  /// Junction spans [entry s, exit s] in route order.
  const std::vector<std::pair<double, double>>& junctions() const { return junctions_; }
  /// The n-th (1-based) junction whose exit lies after s, or nullopt.
  std::optional<std::pair<double, double>> JunctionAfter(double s, int n) const;
  /// The last route s before a junction starts between from and to (or `to`).
  double StopBeforeJunction(double from, double to) const;
  /// Smallest distance from p to the route after arc length s.
  double DistanceAfter(Vec2 p, double s) const;
  double MaxSpeedLimit() const { return max_speed_limit_; }
  const DenseRoute& route() const { return route_; }

 private:
  const DenseRoute& route_;
  std::vector<Vec2> points_;
  std::vector<double> s_;
  std::vector<std::pair<double, double>> junctions_;
  double max_speed_limit_{13.89};
};

/// True when two oriented boxes overlap by more than `tolerance` m.
bool BoxesOverlap(const Pose2& a, double a_length, double a_width, const Pose2& b, double b_length,
                  double b_width, double tolerance = 0.05);

}  // namespace loopbench::scenarios
