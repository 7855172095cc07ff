// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/routes/route_planner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <queue>

#include "loopbench/common/error.h"

namespace loopbench::routes {

namespace {

// A lane change costs this many metres on top of the distance driven (CARLA's planner also
// prefers staying in lane).
constexpr double kLaneChangePenalty = 10.0;
// Distance over which the route blends from one centre line to the next in a lane change.
constexpr double kLaneChangeLength = 10.0;
// Keypoint matching: metres of distance one radian of heading mismatch is worth.
constexpr double kHeadingWeight = 2.0;
// A keypoint this little behind the previous one on the same lane counts as reached.
constexpr double kBackwardTolerance = 1.0;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Match {
  int lane{-1};
  double s{0.0};
};

enum class Entry : std::uint8_t { kStart, kConnection, kLaneChange };

// How the search reached a lane: driving from entry_s on, having spent entry_cost metres.
struct Label {
  double entry_cost{kInfinity};
  double entry_s{0.0};
  double change_start_s{0.0};  // for kLaneChange: where the blend from `previous` starts
  int previous{-1};
  Entry entry{Entry::kStart};
};

// A stretch of one lane in the planned route; a lane change blends in from `from_lane`.
struct Piece {
  int lane{-1};
  double s_from{0.0};
  double s_to{0.0};
  int from_lane{-1};
  double blend_from{0.0};
  double blend_to{0.0};
};

class Planner {
 public:
  Planner(const RoadNetwork& network, std::string source)
      : network_(network), lanes_(network.lanes()), source_(std::move(source)) {
    const size_t count = lanes_.size();
    successors_.assign(count, {});
    junction_option_.assign(count, RoadOption::kStraight);
    std::vector<bool> has_outgoing(count, false);
    for (const Connection& connection : network.connections()) {
      has_outgoing[static_cast<size_t>(connection.from_lane)] = true;
    }
    for (const Connection& connection : network.connections()) {
      const int next = connection.via_lane >= 0 ? connection.via_lane : connection.to_lane;
      AddSuccessor(connection.from_lane, next);
      if (connection.via_lane >= 0) {
        junction_option_[static_cast<size_t>(connection.via_lane)] = OptionOf(connection.direction);
        // Some nets list no connection out of an internal lane; its connection's target is next.
        if (!has_outgoing[static_cast<size_t>(connection.via_lane)]) {
          AddSuccessor(connection.via_lane, connection.to_lane);
        }
      }
    }
    // Internal lanes reached without a via (split junction lanes) take the option of the
    // connection that leads into them.
    for (const Connection& connection : network.connections()) {
      const Lane& from = lanes_[static_cast<size_t>(connection.from_lane)];
      const int to = connection.via_lane >= 0 ? connection.via_lane : connection.to_lane;
      if (from.internal && lanes_[static_cast<size_t>(to)].internal) {
        junction_option_[static_cast<size_t>(to)] =
            junction_option_[static_cast<size_t>(connection.from_lane)];
      }
    }
    std::map<std::string, std::map<int, int>> by_edge;
    for (int i = 0; i < static_cast<int>(count); ++i) {
      by_edge[lanes_[static_cast<size_t>(i)].edge_id][lanes_[static_cast<size_t>(i)].index] = i;
    }
    neighbours_.assign(count, {});
    for (int i = 0; i < static_cast<int>(count); ++i) {
      const Lane& lane = lanes_[static_cast<size_t>(i)];
      if (lane.internal || !Drivable(i)) continue;
      const std::map<int, int>& edge = by_edge[lane.edge_id];
      for (const int index : {lane.index - 1, lane.index + 1}) {
        const auto it = edge.find(index);
        if (it != edge.end() && Drivable(it->second)) {
          neighbours_[static_cast<size_t>(i)].push_back(it->second);
        }
      }
    }
  }

  Match MatchKeypoint(const std::vector<Vec2>& keypoints, size_t i, double max_distance) const {
    const Vec2 point = keypoints[i];
    const Vec2 before = keypoints[i > 0 ? i - 1 : i];
    const Vec2 after = keypoints[i + 1 < keypoints.size() ? i + 1 : i];
    const Vec2 direction = after - before;
    const bool has_heading = Norm(direction) > 1e-6;
    const Pose2 pose{point, has_heading ? std::atan2(direction.y, direction.x) : 0.0};
    const std::vector<LanePosition> candidates =
        network_.LanesWithin(pose, max_distance, LaneType::kDriving);
    if (candidates.empty()) {
      const std::optional<LanePosition> nearest = network_.NearestLane(pose);
      char reason[160];
      if (nearest) {
        std::snprintf(reason, sizeof reason,
                      "keypoint %zu is %.1f m from the nearest driving lane (at most %.1f m "
                      "allowed)",
                      i, nearest->distance, max_distance);
      } else {
        std::snprintf(reason, sizeof reason, "keypoint %zu: the net has no driving lane", i);
      }
      throw InputError(source_, "keypoint " + std::to_string(i), reason);
    }
    // The direction of travel between keypoints tells overlapping junction lanes and opposite
    // lanes apart; candidates come sorted by distance, so ties keep the closest.
    const LanePosition* best = &candidates.front();
    double best_score = kInfinity;
    for (const LanePosition& candidate : candidates) {
      const double score =
          candidate.distance +
          (has_heading ? kHeadingWeight * std::abs(candidate.heading_difference) : 0.0);
      if (score < best_score - 1e-9) {
        best_score = score;
        best = &candidate;
      }
    }
    return {best->lane, best->s};
  }

  // Shortest lane path from `start` to `goal`, as pieces; empty when the goal is (about) reached.
  std::vector<Piece> Search(Match start, Match goal, size_t start_index) const {
    if (start.lane == goal.lane && goal.s >= start.s - kBackwardTolerance) {
      if (goal.s <= start.s) return {};
      return {Piece{start.lane, start.s, goal.s}};
    }
    std::vector<Label> labels(lanes_.size());
    std::vector<bool> done(lanes_.size(), false);
    using Item = std::pair<double, int>;  // cost at the lane's end, lane (lower index first)
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    const auto end_cost = [&](int lane, const Label& label) {
      return label.entry_cost + Length(lane) - label.entry_s;
    };
    Label best_goal;
    double best_goal_cost = kInfinity;
    const auto offer = [&](int lane, const Label& label) {
      if (lane == goal.lane) {
        const double from =
            label.entry == Entry::kLaneChange ? label.change_start_s : label.entry_s;
        if (goal.s >= from) {
          const double cost = label.entry_cost + goal.s - label.entry_s;
          if (cost < best_goal_cost - 1e-9) {
            best_goal_cost = cost;
            best_goal = label;
          }
        }
      }
      if (end_cost(lane, label) < end_cost(lane, labels[static_cast<size_t>(lane)]) - 1e-9 &&
          !done[static_cast<size_t>(lane)]) {
        labels[static_cast<size_t>(lane)] = label;
        queue.push({end_cost(lane, label), lane});
      }
    };
    Label first;
    first.entry_cost = 0.0;
    first.entry_s = start.s;
    labels[static_cast<size_t>(start.lane)] = first;
    queue.push({end_cost(start.lane, first), start.lane});
    while (!queue.empty()) {
      const auto [cost, lane] = queue.top();
      queue.pop();
      if (done[static_cast<size_t>(lane)]) continue;
      if (cost >= best_goal_cost) break;
      done[static_cast<size_t>(lane)] = true;
      const Label& label = labels[static_cast<size_t>(lane)];
      for (const int next : successors_[static_cast<size_t>(lane)]) {
        Label entered;
        entered.entry_cost = cost;
        entered.previous = lane;
        entered.entry = Entry::kConnection;
        offer(next, entered);
      }
      for (const int next : neighbours_[static_cast<size_t>(lane)]) {
        const double start_s = label.entry_s;
        const double end_s = std::min(start_s + kLaneChangeLength, Length(next));
        if (start_s >= Length(next)) continue;
        Label entered;
        entered.entry_cost = label.entry_cost + (end_s - start_s) + kLaneChangePenalty;
        entered.entry_s = end_s;
        entered.change_start_s = start_s;
        entered.previous = lane;
        entered.entry = Entry::kLaneChange;
        offer(next, entered);
      }
    }
    if (best_goal_cost == kInfinity) {
      throw InputError(source_, "keypoint " + std::to_string(start_index + 1),
                       "not reachable from keypoint " + std::to_string(start_index) +
                           " by driving (from lane " + LaneId(start.lane) + " to lane " +
                           LaneId(goal.lane) + ")");
    }
    // Walk back from the goal; every predecessor's label is final.
    std::vector<Piece> pieces;
    int lane = goal.lane;
    Label label = best_goal;
    double s_to = goal.s;
    while (true) {
      Piece piece;
      piece.lane = lane;
      piece.s_to = s_to;
      if (label.entry == Entry::kLaneChange) {
        piece.s_from = label.change_start_s;
        piece.from_lane = label.previous;
        piece.blend_from = label.change_start_s;
        piece.blend_to = std::max(label.change_start_s, std::min(label.entry_s, s_to));
      } else {
        piece.s_from = label.entry_s;
      }
      pieces.push_back(piece);
      if (label.entry == Entry::kStart) break;
      const int previous = label.previous;
      s_to = label.entry == Entry::kLaneChange ? label.change_start_s : Length(previous);
      lane = previous;
      label = labels[static_cast<size_t>(previous)];
    }
    std::reverse(pieces.begin(), pieces.end());
    return pieces;
  }

  DenseRoute Densify(const std::vector<Piece>& pieces, double spacing) const {
    DenseRoute route;
    double carry = 0.0;  // where the next sample lies after the start of the next piece
    for (const Piece& piece : pieces) {
      if (piece.s_to < piece.s_from) continue;
      double s = piece.s_from + carry;
      for (; s < piece.s_to - 1e-9; s += spacing) route.points.push_back(PointAt(piece, s));
      carry = s - piece.s_to;
    }
    if (!pieces.empty()) {
      const Piece& last = pieces.back();
      const RoutePoint end = PointAt(last, last.s_to);
      if (route.points.empty() ||
          Distance(route.points.back().pose.position, end.pose.position) > 1e-6) {
        route.points.push_back(end);
      }
    }
    return route;
  }

 private:
  static RoadOption OptionOf(char direction) {
    switch (direction) {
      case 'l':
      case 'L':
      case 't':
        return RoadOption::kLeft;
      case 'r':
      case 'R':
        return RoadOption::kRight;
      default:
        return RoadOption::kStraight;
    }
  }

  void AddSuccessor(int from, int to) {
    if (!Drivable(to)) return;
    std::vector<int>& list = successors_[static_cast<size_t>(from)];
    if (std::find(list.begin(), list.end(), to) == list.end()) list.push_back(to);
  }

  bool Drivable(int lane) const {
    return lanes_[static_cast<size_t>(lane)].type == LaneType::kDriving;
  }
  double Length(int lane) const { return lanes_[static_cast<size_t>(lane)].length; }
  const std::string& LaneId(int lane) const { return lanes_[static_cast<size_t>(lane)].id; }

  // Position and heading at arc length s along a lane's centre line.
  Pose2 LanePose(int lane_index, double s) const {
    const std::vector<Vec2>& shape = lanes_[static_cast<size_t>(lane_index)].shape;
    double walked = 0.0;
    for (size_t k = 1; k < shape.size(); ++k) {
      const Vec2 d = shape[k] - shape[k - 1];
      const double length = Norm(d);
      if (length <= 1e-9) continue;
      if (walked + length >= s || k + 1 == shape.size()) {
        const double t = std::clamp((s - walked) / length, 0.0, 1.0);
        return {shape[k - 1] + d * t, std::atan2(d.y, d.x)};
      }
      walked += length;
    }
    const Vec2 d = shape.back() - shape.front();
    return {shape.back(), std::atan2(d.y, d.x)};
  }

  RoutePoint PointAt(const Piece& piece, double s) const {
    const Lane& lane = lanes_[static_cast<size_t>(piece.lane)];
    RoutePoint point;
    point.pose = LanePose(piece.lane, s);
    point.speed_limit = lane.speed_limit;
    point.in_junction = lane.internal;
    point.option =
        lane.internal ? junction_option_[static_cast<size_t>(piece.lane)] : RoadOption::kLaneFollow;
    if (piece.from_lane >= 0 && s <= piece.blend_to + 1e-9) {
      // Blend from the old lane's centre line to the new one's at the same arc length.
      const double span = piece.blend_to - piece.blend_from;
      const double w = span > 1e-9 ? std::clamp((s - piece.blend_from) / span, 0.0, 1.0) : 1.0;
      const Pose2 old_pose = LanePose(piece.from_lane, s);
      point.pose.position = old_pose.position * (1.0 - w) + point.pose.position * w;
      point.option = lane.index > lanes_[static_cast<size_t>(piece.from_lane)].index
                         ? RoadOption::kChangeLaneLeft
                         : RoadOption::kChangeLaneRight;
    }
    return point;
  }

  const RoadNetwork& network_;
  const std::vector<Lane>& lanes_;
  std::string source_;
  std::vector<std::vector<int>> successors_;  // by connection, through internal lanes
  std::vector<std::vector<int>> neighbours_;  // adjacent driving lanes of the same edge
  std::vector<RoadOption> junction_option_;   // for internal lanes
};

}  // namespace

DenseRoute PlanRoute(const RoadNetwork& network, const std::vector<Vec2>& keypoints,
                     const std::string& source, double spacing, double max_match_distance) {
  if (keypoints.size() < 2) {
    throw InputError(
        source, "keypoints",
        "a route needs at least two keypoints, got " + std::to_string(keypoints.size()));
  }
  if (!(spacing > 0.0)) throw InputError(source, "spacing", "must be positive");
  const Planner planner(network, source);
  std::vector<Match> matches;
  for (size_t i = 0; i < keypoints.size(); ++i) {
    matches.push_back(planner.MatchKeypoint(keypoints, i, max_match_distance));
  }
  std::vector<Piece> pieces;
  Match current = matches.front();
  for (size_t i = 1; i < matches.size(); ++i) {
    std::vector<Piece> leg = planner.Search(current, matches[i], i - 1);
    if (leg.empty()) continue;  // reached already (keypoint on the spot or just behind)
    // Join a leg that continues on the same lane into one piece, so sampling stays even.
    for (Piece& piece : leg) {
      if (!pieces.empty() && piece.from_lane < 0 && pieces.back().lane == piece.lane &&
          std::abs(pieces.back().s_to - piece.s_from) < 1e-9) {
        pieces.back().s_to = piece.s_to;
      } else {
        pieces.push_back(piece);
      }
    }
    current = {pieces.back().lane, pieces.back().s_to};
  }
  if (pieces.empty()) {
    // All keypoints on one spot: a single point route.
    pieces.push_back(Piece{current.lane, current.s, current.s});
  }
  return planner.Densify(pieces, spacing);
}

}  // namespace loopbench::routes
