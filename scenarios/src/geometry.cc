// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace loopbench::scenarios {

namespace {

std::vector<double> ArcLengths(const std::vector<Vec2>& points) {
  std::vector<double> s(points.size(), 0.0);
  for (size_t i = 1; i < points.size(); ++i) s[i] = s[i - 1] + Distance(points[i - 1], points[i]);
  return s;
}

Pose2 PolylineAt(const std::vector<Vec2>& points, const std::vector<double>& s, double at) {
  if (points.size() < 2) return {points.empty() ? Vec2{} : points.front(), 0.0};
  size_t i = 0;
  if (at <= 0.0) {
    i = 0;
  } else if (at >= s.back()) {
    i = points.size() - 2;
  } else {
    i = static_cast<size_t>(std::upper_bound(s.begin(), s.end(), at) - s.begin()) - 1;
  }
  // Skip zero-length segments for the heading.
  size_t j = i + 1;
  while (j + 1 < points.size() && Distance(points[i], points[j]) < 1e-9) ++j;
  const Vec2 d = points[j] - points[i];
  const double heading = std::atan2(d.y, d.x);
  return {points[i] + UnitVector(heading) * (at - s[i]), heading};
}

double PolylineProject(const std::vector<Vec2>& points, const std::vector<double>& s, Vec2 p,
                       size_t begin, size_t end, size_t* best_index) {
  double best = std::numeric_limits<double>::infinity();
  double best_s = 0.0;
  for (size_t i = begin; i + 1 < end; ++i) {
    const SegmentProjection projection = ProjectOntoSegment(p, points[i], points[i + 1]);
    const double distance = Distance(projection.point, p);
    if (distance < best) {
      best = distance;
      best_s = s[i] + projection.t * (s[i + 1] - s[i]);
      if (best_index) *best_index = i;
    }
  }
  return best_s;
}

}  // namespace

Path::Path(std::vector<Vec2> points) : points_(std::move(points)), s_(ArcLengths(points_)) {}

Pose2 Path::At(double s) const { return PolylineAt(points_, s_, s); }

double Path::Project(Vec2 p) const {
  return PolylineProject(points_, s_, p, 0, points_.size(), nullptr);
}

LanePoint ProjectOnLane(const routes::RoadNetwork& network, int lane, Vec2 p) {
  const routes::Lane& l = network.lanes()[static_cast<size_t>(lane)];
  const std::vector<double> s = ArcLengths(l.shape);
  LanePoint point;
  point.lane = lane;
  point.s = PolylineProject(l.shape, s, p, 0, l.shape.size(), nullptr);
  point.pose = PolylineAt(l.shape, s, point.s);
  point.right = -point.pose.ToLocal(p).y;
  return point;
}

int AdjacentLane(const routes::RoadNetwork& network, int lane, int step) {
  const routes::Lane& l = network.lanes()[static_cast<size_t>(lane)];
  const int index = l.index + step;
  if (index < 0) return -1;
  return network.FindLane(l.edge_id + "_" + std::to_string(index));
}

const routes::Connection* StraightOnConnection(const routes::RoadNetwork& network, int lane) {
  const auto connections = network.ConnectionsFrom(lane);
  if (connections.empty()) return nullptr;
  for (const auto* connection : connections) {
    if (connection->direction == 's') return connection;
  }
  return connections.front();
}

std::vector<Vec2> FollowLane(const routes::RoadNetwork& network, int lane, double s,
                             double length) {
  std::vector<Vec2> points;
  double covered = 0.0;
  int current = lane;
  double from = s;
  for (int hops = 0; hops < 64 && current >= 0 && covered < length; ++hops) {
    const routes::Lane& l = network.lanes()[static_cast<size_t>(current)];
    const std::vector<double> arc = ArcLengths(l.shape);
    if (points.empty()) points.push_back(PolylineAt(l.shape, arc, from).position);
    for (size_t i = 0; i < l.shape.size(); ++i) {
      if (arc[i] <= from + 1e-6) continue;
      covered += Distance(points.back(), l.shape[i]);
      points.push_back(l.shape[i]);
    }
    from = 0.0;
    const routes::Connection* next = StraightOnConnection(network, current);
    if (next == nullptr) break;
    if (next->via_lane >= 0 && next->via_lane != current) {
      const routes::Lane& via = network.lanes()[static_cast<size_t>(next->via_lane)];
      for (const Vec2& p : via.shape) {
        if (Distance(points.back(), p) > 1e-6) {
          covered += Distance(points.back(), p);
          points.push_back(p);
        }
      }
    }
    current = next->to_lane;
  }
  if (points.size() == 1) {
    const routes::Lane& l = network.lanes()[static_cast<size_t>(lane)];
    points.push_back(points.front() +
                     UnitVector(PolylineAt(l.shape, ArcLengths(l.shape), s).heading));
  }
  return points;
}

Pose2 AlongLane(const routes::RoadNetwork& network, int lane, double s, double distance) {
  if (distance >= 0.0) return Path(FollowLane(network, lane, s, distance)).At(distance);
  // Backwards: collect the centre lines against the driving direction, predecessors straight
  // first, then walk that polyline and turn the heading round.
  std::vector<Vec2> points;
  double covered = 0.0;
  const auto append = [&](Vec2 p) {
    if (!points.empty()) {
      if (Distance(points.back(), p) < 1e-6) return;
      covered += Distance(points.back(), p);
    }
    points.push_back(p);
  };
  int current = lane;
  double to = s;
  for (int hops = 0; hops < 64 && current >= 0 && covered < -distance; ++hops) {
    const routes::Lane& l = network.lanes()[static_cast<size_t>(current)];
    const std::vector<double> arc = ArcLengths(l.shape);
    append(PolylineAt(l.shape, arc, std::min(to, arc.back())).position);
    for (size_t i = l.shape.size(); i-- > 0;) {
      if (arc[i] < to - 1e-6) append(l.shape[i]);
    }
    to = std::numeric_limits<double>::infinity();
    const routes::Connection* previous = nullptr;
    for (const routes::Connection& connection : network.connections()) {
      if (connection.to_lane != current || connection.from_lane < 0) continue;
      if (!previous || (connection.direction == 's' && previous->direction != 's')) {
        previous = &connection;
      }
    }
    if (!previous) break;
    if (previous->via_lane >= 0 && previous->via_lane != current) {
      const auto& via = network.lanes()[static_cast<size_t>(previous->via_lane)].shape;
      for (size_t i = via.size(); i-- > 0;) append(via[i]);
    }
    current = previous->from_lane;
  }
  if (points.size() < 2) {
    const routes::Lane& l = network.lanes()[static_cast<size_t>(lane)];
    const Pose2 at = PolylineAt(l.shape, ArcLengths(l.shape), s);
    return {at.position + at.Forward() * distance, at.heading};
  }
  const Pose2 back = Path(std::move(points)).At(-distance);
  return {back.position, WrapAngle(back.heading + std::numbers::pi)};
}

RouteGeometry::RouteGeometry(const DenseRoute& route) : route_(route) {
  for (const RoutePoint& point : route.points) {
    points_.push_back(point.pose.position);
    max_speed_limit_ = std::max(max_speed_limit_, point.speed_limit);
  }
  s_ = ArcLengths(points_);
  for (size_t i = 0; i < route.points.size(); ++i) {
    if (!route.points[i].in_junction) continue;
    if (i == 0 || !route.points[i - 1].in_junction) junctions_.push_back({s_[i], s_[i]});
    junctions_.back().second = s_[i];
  }
}

Pose2 RouteGeometry::At(double s) const {
  if (route_.points.size() < 2) return route_.points.empty() ? Pose2{} : route_.points[0].pose;
  // Interpolate with the route's own headings inside, extrapolate straight outside.
  if (s <= 0.0) {
    const Pose2& start = route_.points.front().pose;
    return {start.position + start.Forward() * s, start.heading};
  }
  if (s >= length()) {
    const Pose2& end = route_.points.back().pose;
    return {end.position + end.Forward() * (s - length()), end.heading};
  }
  const size_t i = static_cast<size_t>(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin()) - 1;
  const Pose2& a = route_.points[i].pose;
  const Pose2& b = route_.points[i + 1].pose;
  const double t = (s - s_[i]) / std::max(1e-9, s_[i + 1] - s_[i]);
  const Vec2 d = b.position - a.position;
  return {a.position + d * t, std::atan2(d.y, d.x)};
}

double RouteGeometry::Project(Vec2 p, size_t* index, int window) const {
  const std::vector<Vec2>& points = points_;
  size_t begin = 0;
  size_t end = points.size();
  if (window > 0) {
    begin = *index > 2 ? *index - 2 : 0;
    end = std::min(points.size(), *index + static_cast<size_t>(window));
  }
  size_t best = *index;
  const double s = PolylineProject(points, s_, p, begin, end, &best);
  *index = best;
  return s;
}

std::optional<std::pair<double, double>> RouteGeometry::JunctionAfter(double s, int n) const {
  int count = 0;
  for (const auto& span : junctions_) {
    if (span.second < s) continue;
    if (++count == n) return span;
  }
  return std::nullopt;
}

double RouteGeometry::StopBeforeJunction(double from, double to) const {
  for (const auto& span : junctions_) {
    if (span.first > from && span.first <= to) return std::max(from, span.first - 1.0);
  }
  return to;
}

double RouteGeometry::DistanceAfter(Vec2 p, double s) const {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < route_.points.size(); ++i) {
    if (s_[i] + 1.0 < s) continue;
    best = std::min(best, Distance(route_.points[i].pose.position, p));
  }
  return best;
}

bool BoxesOverlap(const Pose2& a, double a_length, double a_width, const Pose2& b, double b_length,
                  double b_width, double tolerance) {
  // Separating axis test over the four box axes.
  const Vec2 axes[4] = {a.Forward(), a.Left(), b.Forward(), b.Left()};
  const Vec2 d = b.position - a.position;
  for (const Vec2& axis : axes) {
    const double ra = std::fabs(Dot(a.Forward(), axis)) * a_length / 2 +
                      std::fabs(Dot(a.Left(), axis)) * a_width / 2;
    const double rb = std::fabs(Dot(b.Forward(), axis)) * b_length / 2 +
                      std::fabs(Dot(b.Left(), axis)) * b_width / 2;
    if (std::fabs(Dot(d, axis)) > ra + rb - tolerance) return false;
  }
  return true;
}

}  // namespace loopbench::scenarios
