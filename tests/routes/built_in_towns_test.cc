// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The built-in towns town02..town08: each has the layout routes/towns/README.md promises, at the
// coordinates it gives, and the queries a scenario relies on answer on it.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "loopbench/common/error.h"
#include "loopbench/routes/road_network.h"
#include "loopbench/routes/route_planner.h"
#include "loopbench/routes/towns.h"

namespace loopbench::routes {
namespace {

using enum RoadOption;

RoadNetwork LoadTown(const std::string& name) { return RoadNetwork::Load(ResolveTown(name)); }

const Lane& LaneNamed(const RoadNetwork& net, const std::string& id) {
  const int index = net.FindLane(id);
  if (index < 0) throw std::runtime_error("no lane " + id + " in " + net.file().string());
  return net.lanes()[static_cast<size_t>(index)];
}

std::string NearestLaneId(const RoadNetwork& net, Vec2 point, LaneType type = LaneType::kDriving) {
  const std::optional<LanePosition> nearest = net.NearestLane({point, 0.0}, type);
  return nearest ? net.lanes()[static_cast<size_t>(nearest->lane)].id : "";
}

std::set<RoadOption> Options(const DenseRoute& route) {
  std::set<RoadOption> options;
  for (const RoutePoint& point : route.points) options.insert(point.option);
  return options;
}

// The edges a route drives on, in order, without repeats and without internal lanes.
std::vector<std::string> Edges(const RoadNetwork& net, const DenseRoute& route) {
  std::vector<std::string> edges;
  for (const RoutePoint& point : route.points) {
    const std::optional<LanePosition> at = net.NearestLane(point.pose);
    if (!at) continue;
    const Lane& lane = net.lanes()[static_cast<size_t>(at->lane)];
    if (lane.internal || at->distance > 0.5) continue;
    if (edges.empty() || edges.back() != lane.edge_id) edges.push_back(lane.edge_id);
  }
  return edges;
}

TEST(BuiltInTowns, EightTownsAllLoad) {
  const std::vector<std::string> names = BuiltInTownNames();
  ASSERT_GE(names.size(), 8u);
  for (const std::string& name : names) {
    const RoadNetwork net = LoadTown(name);
    const auto driving = std::count_if(net.lanes().begin(), net.lanes().end(), [](const Lane& l) {
      return l.type == LaneType::kDriving && !l.internal;
    });
    EXPECT_GT(driving, 4) << name;
    EXPECT_FALSE(net.junctions().empty()) << name;
  }
}

TEST(BuiltInTowns, StopSignsOfTown02) {
  const RoadNetwork net = LoadTown("town02_stop_signs");
  EXPECT_EQ(net.junctions()[static_cast<size_t>(net.FindJunction("c1"))].type, "allway_stop");
  EXPECT_EQ(net.junctions()[static_cast<size_t>(net.FindJunction("c2"))].type, "priority_stop");
  std::map<std::string, std::vector<StopSignLine>> by_junction;
  for (const StopSignLine& line : net.StopSigns()) by_junction[line.junction_id].push_back(line);
  // All-way stop: each of the four one-lane approaches stops.
  ASSERT_EQ(by_junction["c1"].size(), 4u);
  for (const StopSignLine& line : by_junction["c1"]) EXPECT_TRUE(line.all_way) << line.lane_id;
  // Two-way stop: only the north-south approaches (from n2 and s2) stop.
  std::set<std::string> c2;
  for (const StopSignLine& line : by_junction["c2"]) {
    EXPECT_FALSE(line.all_way);
    c2.insert(line.lane_id);
  }
  EXPECT_EQ(c2, (std::set<std::string>{"n2_c2_1", "s2_c2_1"}));
  // T-junction s1: the stem from c1 stops, the perimeter does not; n1 has no stop sign.
  ASSERT_EQ(by_junction["s1"].size(), 1u);
  EXPECT_EQ(by_junction["s1"][0].lane_id, "c1_s1_1");
  EXPECT_EQ(by_junction.count("n1"), 0u);
  // The line lies across the end of the lane, short of the junction centre.
  const StopSignLine& line = by_junction["s1"][0];
  EXPECT_NEAR(line.pose.position.x, 148.25, 0.01);  // 1.75 m right of the x = 150 road line
  EXPECT_GT(line.pose.position.y, 3.0);
  EXPECT_LT(line.pose.position.y, 20.0);
  EXPECT_NEAR(std::sin(line.pose.heading), -1.0, 1e-6);  // southbound
  EXPECT_NEAR(Distance(line.left, line.right), 3.5, 1e-6);

  // StopLineAhead on the stem: the stop sign, the junction and the distance to the line.
  const int stem = net.FindLane("c1_s1_1");
  const Lane& stem_lane = net.lanes()[static_cast<size_t>(stem)];
  const std::optional<StopAhead> ahead = net.StopLineAhead(stem, 10.0);
  ASSERT_TRUE(ahead);
  EXPECT_TRUE(ahead->stop_sign);
  EXPECT_EQ(ahead->junction, net.FindJunction("s1"));
  EXPECT_NEAR(ahead->distance, stem_lane.length - 10.0, 1e-9);
  EXPECT_TRUE(ahead->signal_id.empty());
  // The perimeter through s1 does not stop.
  const std::optional<StopAhead> perimeter = net.StopLineAhead(net.FindLane("sw_s1_1"), 0.0);
  ASSERT_TRUE(perimeter);
  EXPECT_FALSE(perimeter->stop_sign);
}

TEST(BuiltInTowns, OneWayStreetsAndSignalsOfTown03) {
  const RoadNetwork net = LoadTown("town03_one_way");
  // x = 120 is one-way north: there is i11_i12 and no i12_i11.
  EXPECT_GE(net.FindLane("i11_i12_2"), 0);
  EXPECT_LT(net.FindLane("i12_i11_1"), 0);
  EXPECT_EQ(LaneNamed(net, "i11_i12_1").type, LaneType::kBike);
  EXPECT_EQ(LaneNamed(net, "i11_i12_0").type, LaneType::kSidewalk);
  const DenseRoute north = PlanRoute(net, {{121.6, 20.0}, {121.6, 340.0}}, "town03");
  EXPECT_NEAR(north.Length(), 320.0, 1.0);
  // Southbound on it is not allowed: the planner drives round the block instead.
  const DenseRoute south = PlanRoute(net, {{121.6, 340.0}, {121.6, 20.0}}, "town03");
  EXPECT_GT(south.Length(), 600.0);
  // i11 and i22 are signalised, i21 and i12 not.
  std::set<std::string> signals;
  for (const StopLine& line : net.StopLines()) signals.insert(line.signal_id);
  EXPECT_EQ(signals, (std::set<std::string>{"i11", "i22"}));
  // Through the signalised four-way, turning right from the one-way north into the one-way
  // east street.
  const DenseRoute right = PlanRoute(net, {{124.8, 40.0}, {200.0, 118.4}}, "town03");
  EXPECT_TRUE(Options(right).count(kRight));
}

TEST(BuiltInTowns, ArterialOfTown04) {
  const RoadNetwork net = LoadTown("town04_arterial");
  // Two 3.5 m driving lanes each way, a bike lane and a sidewalk.
  const Lane& right = LaneNamed(net, "a0_a1_2");
  const Lane& left = LaneNamed(net, "a0_a1_3");
  EXPECT_EQ(right.type, LaneType::kDriving);
  EXPECT_EQ(left.type, LaneType::kDriving);
  EXPECT_EQ(LaneNamed(net, "a0_a1_1").type, LaneType::kBike);
  EXPECT_DOUBLE_EQ(right.width, 3.5);
  EXPECT_EQ(net.LeftLane(net.FindLane("a0_a1_2")), net.FindLane("a0_a1_3"));
  EXPECT_EQ(net.RightLane(net.FindLane("a0_a1_2")), net.FindLane("a0_a1_1"));
  EXPECT_EQ(net.LeftLane(net.FindLane("a0_a1_3")), -1);
  EXPECT_EQ(net.OppositeLane(net.FindLane("a0_a1_3")), net.FindLane("a1_a0_3"));
  // Signalised four-way a1 and signalised T-junction a2; the T-junction a3 is unsignalised.
  std::set<std::string> signals;
  for (const StopLine& line : net.StopLines()) signals.insert(line.signal_id);
  EXPECT_EQ(signals, (std::set<std::string>{"a1", "a2"}));
  // Eastbound the whole arterial; left into the a2 stem.
  const DenseRoute through = PlanRoute(net, {{20.0, -5.25}, {780.0, -5.25}}, "town04");
  EXPECT_NEAR(through.Length(), 760.0, 2.0);
  const DenseRoute turn = PlanRoute(net, {{250.0, -1.75}, {401.625, 150.0}}, "town04");
  EXPECT_TRUE(Options(turn).count(kLeft));
  const std::optional<StopAhead> ahead = net.StopLineAhead(net.FindLane("a1_a2_3"), 0.0);
  ASSERT_TRUE(ahead);
  EXPECT_EQ(ahead->signal_id, "a2");
}

TEST(BuiltInTowns, ParkingLanesAndSlotsOfTown05) {
  const RoadNetwork net = LoadTown("town05_parking");
  const Lane& parking = LaneNamed(net, "sw_s_1");
  EXPECT_EQ(parking.type, LaneType::kParking);
  EXPECT_DOUBLE_EQ(parking.width, 2.4);
  EXPECT_DOUBLE_EQ(LaneNamed(net, "sw_s_2").width, 2.8);  // narrow driving lane
  const std::vector<ParkingSlot> slots = net.ParkingSlots();
  ASSERT_FALSE(slots.empty());
  std::map<int, int> per_lane;
  for (const ParkingSlot& slot : slots) {
    const Lane& lane = net.lanes()[static_cast<size_t>(slot.lane)];
    ASSERT_EQ(lane.type, LaneType::kParking);
    ++per_lane[slot.lane];
    EXPECT_TRUE(net.IsOn(slot.pose.position, LaneType::kParking));
    EXPECT_FALSE(net.IsOn(slot.pose.position, LaneType::kDriving));
    const std::optional<LanePosition> at = net.NearestLane(slot.pose, LaneType::kParking);
    EXPECT_LT(at->distance, 1e-6);
    EXPECT_LT(std::abs(at->heading_difference), 1e-6);
    EXPECT_GE(slot.s, 0.5 * RoadNetwork::kParkingSlotLength - 1e-9);
    EXPECT_LE(slot.s, lane.length - 0.5 * RoadNetwork::kParkingSlotLength + 1e-9);
  }
  // Every slot of a lane fits, and no more would.
  for (const auto& [lane, count] : per_lane) {
    const double length = net.lanes()[static_cast<size_t>(lane)].length;
    EXPECT_EQ(count, static_cast<int>(std::floor(length / RoadNetwork::kParkingSlotLength)));
  }
  // Traffic never plans into a parking lane: a route along the street stays in the driving lane.
  const DenseRoute route = PlanRoute(net, {{20.0, -1.4}, {160.0, -1.4}}, "town05");
  for (const RoutePoint& point : route.points) {
    EXPECT_FALSE(net.IsOn(point.pose.position, LaneType::kParking));
  }
  // The mid-block crosswalk at m (180, 90) is pedestrian space and in a junction.
  EXPECT_TRUE(net.IsOn({180.0, 90.0}, LaneType::kSidewalk));
  EXPECT_EQ(net.JunctionAt({180.0, 90.0}), net.FindJunction("m"));
  EXPECT_EQ(net.JunctionAt({90.0, 90.0}), -1);
}

TEST(BuiltInTowns, RuralRoadOfTown06HasAnOppositeLane) {
  const RoadNetwork net = LoadTown("town06_rural");
  EXPECT_EQ(NearestLaneId(net, {250.0, -1.5}), "r0_r1_0");
  EXPECT_EQ(NearestLaneId(net, {250.0, 1.5}), "r1_r0_0");
  EXPECT_EQ(net.OppositeLane(net.FindLane("r0_r1_0")), net.FindLane("r1_r0_0"));
  EXPECT_EQ(net.OppositeLane(net.FindLane("r1_r0_0")), net.FindLane("r0_r1_0"));
  EXPECT_EQ(net.LeftLane(net.FindLane("r0_r1_0")), -1);  // one lane: overtaking is opposite
  EXPECT_DOUBLE_EQ(LaneNamed(net, "r0_r1_0").width, 3.0);
  const DenseRoute route = PlanRoute(net, {{50.0, -1.5}, {1250.0, 298.5}}, "town06");
  EXPECT_GT(route.Length(), 1300.0);  // the bend is longer than the chord
  EXPECT_EQ(Edges(net, route), (std::vector<std::string>{"r0_r1", "r1_r2", "r2_r3"}));
}

TEST(BuiltInTowns, HighwayRampsAndLaneDropsOfTown07) {
  const RoadNetwork net = LoadTown("town07_highway");
  const auto lane_count = [&](const std::string& edge) {
    return std::count_if(net.lanes().begin(), net.lanes().end(),
                         [&](const Lane& l) { return l.edge_id == edge; });
  };
  EXPECT_EQ(lane_count("h0_h1"), 3);
  EXPECT_EQ(lane_count("h1_h2"), 4);  // acceleration lane after the on-ramp
  EXPECT_EQ(lane_count("h2_h3"), 3);
  EXPECT_EQ(lane_count("h3_h4"), 4);  // deceleration lane before the off-ramp
  EXPECT_EQ(lane_count("h4_h5"), 3);
  EXPECT_EQ(lane_count("h5_h6"), 2);  // lane drop
  // From the on-ramp onto the highway, to its end.
  const DenseRoute merge = PlanRoute(net, {{320.0, -114.0}, {2700.0, -5.625}}, "town07");
  const std::vector<std::string> merge_edges = Edges(net, merge);
  EXPECT_EQ(merge_edges.front(), "r0_h1");
  EXPECT_EQ(merge_edges.back(), "h5_h6");
  // From the right lane to the exit ramp: a lane change right onto the deceleration lane.
  const DenseRoute exit = PlanRoute(net, {{100.0, -9.375}, {1880.0, -114.0}}, "town07");
  const std::vector<std::string> exit_edges = Edges(net, exit);
  EXPECT_EQ(exit_edges.back(), "h4_x0");
  EXPECT_TRUE(Options(exit).count(kChangeLaneRight));
  // The westbound carriageway is one-way and separate.
  EXPECT_EQ(NearestLaneId(net, {1000.0, 31.875}), "w0_w1_2");
  // The ramps run beside the carriageway into and out of its fourth lane (centre y = -13.125):
  // near it their lanes never lie on main lanes 0 and 1, where the merging flows drive.
  for (const char* ramp : {"r0_h1_0", "h4_x0_0"}) {
    for (const Vec2& p : LaneNamed(net, ramp).shape) {
      if (p.x > 450.0 && p.x < 1750.0) {
        EXPECT_LT(p.y, -13.0) << ramp << " at x = " << p.x;
      }
    }
  }
}

TEST(BuiltInTowns, BigSignalisedJunctionsOfTown08) {
  const RoadNetwork net = LoadTown("town08_dos_wide");
  const Lane& lane = LaneNamed(net, "w0_j00_1");
  EXPECT_DOUBLE_EQ(lane.width, 4.0);
  std::set<std::string> signals;
  for (const StopLine& line : net.StopLines()) signals.insert(line.signal_id);
  EXPECT_EQ(signals, (std::set<std::string>{"j00", "j01", "j10", "j11"}));
  // Big junctions: the stop line is farther from the centre than in town01_grid (11 m).
  const std::optional<StopAhead> ahead = net.StopLineAhead(net.FindLane("w0_j00_1"), 0.0);
  ASSERT_TRUE(ahead);
  EXPECT_EQ(ahead->signal_id, "j00");
  EXPECT_GT(std::abs(ahead->line.position.x), 15.0);
  // 1.2 km straight through two junctions.
  const DenseRoute straight = PlanRoute(net, {{-380.0, -6.0}, {780.0, -6.0}}, "town08");
  EXPECT_NEAR(straight.Length(), 1160.0, 2.0);
  EXPECT_GE(net.JunctionAt({0.0, 0.0}), 0);
  EXPECT_FALSE(net.IsOn({0.0, 0.0}, LaneType::kSidewalk));
}

}  // namespace
}  // namespace loopbench::routes
