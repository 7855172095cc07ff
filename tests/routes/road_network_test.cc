// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/routes/road_network.h"

#include <unistd.h>

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "loopbench/common/error.h"

#include "test_util.h"

namespace loopbench::routes {
namespace {

using testing::SharedData;
using testing::Town01GridNet;
using testing::WriteTempFile;

constexpr double kHalfPi = std::numbers::pi / 2.0;

// Two edges a->b (east, two lanes with a sidewalk) and b->c (north), joined at junction b.
constexpr const char* kTinyNet = R"(<?xml version="1.0" encoding="UTF-8"?>
<net version="1.9">
  <location netOffset="10.00,20.00"/>
  <edge id=":b_0" function="internal">
    <lane id=":b_0_0" index="0" speed="6.0" length="5.0" shape="100.0,0.0 105.0,5.0"/>
  </edge>
  <edge id="ab" from="a" to="b">
    <lane id="ab_0" index="0" allow="pedestrian" speed="2.0" length="100.0" width="2.0" shape="0.0,-6.0 100.0,-6.0"/>
    <lane id="ab_1" index="1" disallow="pedestrian" speed="13.89" length="100.0" width="3.5" shape="0.0,-3.0 100.0,-3.0"/>
    <lane id="ab_2" index="2" speed="10.0" length="100.0" shape="0.0,0.0 100.0,0.0"/>
  </edge>
  <edge id="bc" from="b" to="c">
    <lane id="bc_0" index="0" speed="13.89" length="100.0" shape="105.0,5.0 105.0,105.0"/>
  </edge>
  <tlLogic id="b" type="static" programID="0" offset="0"><phase duration="30" state="G"/></tlLogic>
  <connection from="ab" to="bc" fromLane="2" toLane="0" via=":b_0_0" tl="b" linkIndex="0" dir="l" state="O"/>
  <connection from=":b_0" to="bc" fromLane="0" toLane="0" dir="l" state="M"/>
</net>
)";

class TinyNetTest : public ::testing::Test {
 protected:
  void SetUp() override { net_ = RoadNetwork::Load(WriteTempFile("tiny.net.xml", kTinyNet)); }
  const Lane& LaneAt(int index) const { return net_.lanes().at(static_cast<size_t>(index)); }
  RoadNetwork net_;
};

TEST_F(TinyNetTest, ReadsLanesTypesAndOffset) {
  ASSERT_EQ(net_.lanes().size(), 5u);
  EXPECT_EQ(net_.net_offset(), (Vec2{10.0, 20.0}));
  const Lane& sidewalk = LaneAt(net_.FindLane("ab_0"));
  EXPECT_EQ(sidewalk.type, LaneType::kSidewalk);
  const Lane& right = LaneAt(net_.FindLane("ab_1"));
  EXPECT_EQ(right.type, LaneType::kDriving);
  EXPECT_EQ(right.edge_id, "ab");
  EXPECT_EQ(right.index, 1);
  EXPECT_DOUBLE_EQ(right.width, 3.5);
  EXPECT_DOUBLE_EQ(right.length, 100.0);
  // Width defaults to SUMO's 3.2 m.
  EXPECT_DOUBLE_EQ(LaneAt(net_.FindLane("ab_2")).width, 3.2);
  EXPECT_DOUBLE_EQ(LaneAt(net_.FindLane("ab_2")).speed_limit, 10.0);
  const Lane& internal = LaneAt(net_.FindLane(":b_0_0"));
  EXPECT_TRUE(internal.internal);
  EXPECT_FALSE(right.internal);
  EXPECT_EQ(net_.FindLane("nope"), -1);
}

TEST_F(TinyNetTest, MapsConnectionsToLaneIndices) {
  const int from = net_.FindLane("ab_2");
  const std::vector<const Connection*> out = net_.ConnectionsFrom(from);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0]->to_lane, net_.FindLane("bc_0"));
  EXPECT_EQ(out[0]->via_lane, net_.FindLane(":b_0_0"));
  EXPECT_EQ(out[0]->direction, 'l');
  EXPECT_EQ(out[0]->signal_id, "b");
  EXPECT_EQ(out[0]->link_index, 0);
  EXPECT_TRUE(net_.ConnectionsFrom(net_.FindLane("ab_1")).empty());
}

TEST_F(TinyNetTest, NearestLaneGivesSLateralAndHeading) {
  // 0.5 m left of lane ab_2 (y = 0), 30 m along it, heading 0.1 rad to the left of the lane.
  const std::optional<LanePosition> left = net_.NearestLane({{30.0, 0.5}, 0.1});
  ASSERT_TRUE(left);
  EXPECT_EQ(left->lane, net_.FindLane("ab_2"));
  EXPECT_NEAR(left->s, 30.0, 1e-9);
  EXPECT_NEAR(left->lateral, 0.5, 1e-9);
  EXPECT_NEAR(left->distance, 0.5, 1e-9);
  EXPECT_NEAR(left->heading_difference, 0.1, 1e-9);
  EXPECT_NEAR(left->projection.position.x, 30.0, 1e-9);
  EXPECT_NEAR(left->projection.heading, 0.0, 1e-9);

  // Right of ab_1 (y = -3): negative lateral; heading difference wraps to (-pi, pi].
  const std::optional<LanePosition> right = net_.NearestLane({{70.0, -4.0}, 3.0});
  ASSERT_TRUE(right);
  EXPECT_EQ(right->lane, net_.FindLane("ab_1"));
  EXPECT_NEAR(right->lateral, -1.0, 1e-9);
  EXPECT_NEAR(right->s, 70.0, 1e-9);

  // The sidewalk only when asked for.
  const std::optional<LanePosition> walk =
      net_.NearestLane({{50.0, -5.0}, 0.0}, LaneType::kSidewalk);
  ASSERT_TRUE(walk);
  EXPECT_EQ(walk->lane, net_.FindLane("ab_0"));
  EXPECT_FALSE(net_.NearestLane({{0.0, 0.0}, 0.0}, LaneType::kBike));

  // Beyond a lane's end the distance is to the end point, not the perpendicular.
  const std::optional<LanePosition> beyond = net_.NearestLane({{105.0 + 3.0, 109.0}, kHalfPi});
  ASSERT_TRUE(beyond);
  EXPECT_EQ(beyond->lane, net_.FindLane("bc_0"));
  EXPECT_NEAR(beyond->distance, 5.0, 1e-9);
  EXPECT_NEAR(beyond->s, 100.0, 1e-9);
  EXPECT_LT(beyond->lateral, 0.0);  // east of a northbound lane is its right
}

TEST_F(TinyNetTest, NearestLaneFarOutsideTheNet) {
  const std::optional<LanePosition> far = net_.NearestLane({{-5000.0, 0.0}, 0.0});
  ASSERT_TRUE(far);
  EXPECT_EQ(far->lane, net_.FindLane("ab_2"));
  EXPECT_NEAR(far->distance, 5000.0, 1e-6);
}

TEST_F(TinyNetTest, StopLineAtTheEndOfTheSignalisedLane) {
  const std::vector<StopLine> lines = net_.StopLines();
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].signal_id, "b");
  EXPECT_EQ(lines[0].link_index, 0);
  EXPECT_EQ(lines[0].lane_id, "ab_2");
  EXPECT_NEAR(lines[0].lane_heading, 0.0, 1e-12);
  // Across the 3.2 m lane at its end (100, 0): left is north for an eastbound lane.
  EXPECT_NEAR(lines[0].left.x, 100.0, 1e-12);
  EXPECT_NEAR(lines[0].left.y, 1.6, 1e-12);
  EXPECT_NEAR(lines[0].right.y, -1.6, 1e-12);
}

// The brute-force answer, to check the grid against.
double BruteForceDistance(const RoadNetwork& net, Vec2 p, LaneType type) {
  double best = 1e300;
  for (const Lane& lane : net.lanes()) {
    if (lane.type != type) continue;
    for (size_t k = 1; k < lane.shape.size(); ++k) {
      best = std::min(best,
                      Distance(p, ProjectOntoSegment(p, lane.shape[k - 1], lane.shape[k]).point));
    }
  }
  return best;
}

TEST(RoadNetworkTown01Grid, NearestLaneAtKnownPoints) {
  const RoadNetwork net = RoadNetwork::Load(Town01GridNet());
  // Northbound on s_c (x = 205.25 right lane, 201.75 left lane), 100 m north of junction s.
  const std::optional<LanePosition> right = net.NearestLane({{206.0, 100.0}, kHalfPi});
  ASSERT_TRUE(right);
  EXPECT_EQ(net.lanes()[static_cast<size_t>(right->lane)].id, "s_c_1");
  EXPECT_NEAR(right->s, 89.0, 1e-6);  // the lane starts at y = 11
  EXPECT_NEAR(right->lateral, -0.75, 1e-6);
  EXPECT_NEAR(right->heading_difference, 0.0, 1e-9);

  const std::optional<LanePosition> left = net.NearestLane({{201.0, 150.0}, kHalfPi});
  ASSERT_TRUE(left);
  EXPECT_EQ(net.lanes()[static_cast<size_t>(left->lane)].id, "s_c_2");
  EXPECT_GT(left->lateral, 0.0);

  // Southbound c_s, driving the wrong way: heading difference about pi.
  const std::optional<LanePosition> wrong = net.NearestLane({{194.75, 50.0}, kHalfPi});
  ASSERT_TRUE(wrong);
  EXPECT_EQ(net.lanes()[static_cast<size_t>(wrong->lane)].id, "c_s_1");
  EXPECT_NEAR(std::abs(wrong->heading_difference), std::numbers::pi, 1e-6);

  // Eastbound on c_e at x = 300: right lane at y = 194.75.
  const std::optional<LanePosition> east = net.NearestLane({{300.0, 194.0}, 0.0});
  ASSERT_TRUE(east);
  EXPECT_EQ(net.lanes()[static_cast<size_t>(east->lane)].id, "c_e_1");
  EXPECT_NEAR(east->s, 89.0, 1e-6);

  // Sidewalks and crossings exist.
  const std::optional<LanePosition> walk =
      net.NearestLane({{300.0, 191.0}, 0.0}, LaneType::kSidewalk);
  ASSERT_TRUE(walk);
  EXPECT_EQ(net.lanes()[static_cast<size_t>(walk->lane)].id, "c_e_0");
  EXPECT_TRUE(std::any_of(net.lanes().begin(), net.lanes().end(),
                          [](const Lane& lane) { return lane.crossing; }));
}

TEST(RoadNetworkTown01Grid, GridAgreesWithBruteForce) {
  const RoadNetwork net = RoadNetwork::Load(Town01GridNet());
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-50.0, 450.0);
  for (int i = 0; i < 2000; ++i) {
    const Vec2 p{coordinate(random), coordinate(random)};
    for (const LaneType type : {LaneType::kDriving, LaneType::kSidewalk}) {
      const std::optional<LanePosition> nearest = net.NearestLane({p, 0.0}, type);
      ASSERT_TRUE(nearest);
      ASSERT_NEAR(nearest->distance, BruteForceDistance(net, p, type), 1e-9) << p.x << "," << p.y;
    }
  }
}

TEST(RoadNetworkTown01Grid, StopLinesOfTheSignalisedJunction) {
  const RoadNetwork net = RoadNetwork::Load(Town01GridNet());
  const std::vector<StopLine> lines = net.StopLines();
  // Four approaches to c, 4 vehicle links each (right, 2 straight, left); none elsewhere.
  ASSERT_EQ(lines.size(), 16u);
  for (size_t i = 0; i < lines.size(); ++i) {
    EXPECT_EQ(lines[i].signal_id, "c");
    if (i > 0) {
      EXPECT_LT(lines[i - 1].link_index, lines[i].link_index);
    }
  }
  // The northbound right lane s_c_1 stops at y = 189, across x = 203.5 .. 207.
  const auto it = std::find_if(lines.begin(), lines.end(),
                               [](const StopLine& line) { return line.lane_id == "s_c_1"; });
  ASSERT_NE(it, lines.end());
  EXPECT_NEAR(it->lane_heading, kHalfPi, 1e-9);
  EXPECT_NEAR(it->left.x, 203.5, 1e-9);
  EXPECT_NEAR(it->right.x, 207.0, 1e-9);
  EXPECT_NEAR(it->left.y, 189.0, 1e-9);
}

TEST(RoadNetworkCarla, NearestLaneIsExactOnTown04) {
  const std::filesystem::path file = SharedData("carla-sumo-nets/Town04.net.xml");
  LOOPBENCH_REQUIRE_DATA(file);
  const RoadNetwork net = RoadNetwork::Load(file);
  // Query points near lanes, as a simulator would.
  std::mt19937 random(3);
  std::vector<Pose2> queries;
  for (int i = 0; i < 20000; ++i) {
    const Lane& lane = net.lanes()[random() % net.lanes().size()];
    const Vec2 p = lane.shape[random() % lane.shape.size()];
    queries.push_back({p + Vec2{std::uniform_real_distribution<double>(-4, 4)(random),
                                std::uniform_real_distribution<double>(-4, 4)(random)},
                       0.0});
  }
  double checksum = 0.0;
  for (const Pose2& pose : queries) {
    checksum += net.NearestLane(pose)->distance;
  }
  EXPECT_GT(checksum, 0.0);
  // The grid gives the true nearest lane, not merely a fast one. Its speed is measured by
  // BM_NearestLane in bench/, never in a timed test.
  for (size_t i = 0; i < 300; ++i) {
    ASSERT_NEAR(net.NearestLane(queries[i])->distance,
                BruteForceDistance(net, queries[i].position, LaneType::kDriving), 1e-9);
  }
}

TEST(RoadNetworkCarla, ReadsCarlaLaneTypes) {
  const std::filesystem::path file = SharedData("carla-sumo-nets/Town01.net.xml");
  LOOPBENCH_REQUIRE_DATA(file);
  const RoadNetwork net = RoadNetwork::Load(file);
  EXPECT_NEAR(net.net_offset().x, 0.06, 1e-9);
  EXPECT_NEAR(net.net_offset().y, 328.61, 1e-9);
  int driving = 0;
  int sidewalk = 0;
  int shoulder = 0;
  for (const Lane& lane : net.lanes()) {
    driving += lane.type == LaneType::kDriving;
    sidewalk += lane.type == LaneType::kSidewalk;
    shoulder += lane.type == LaneType::kShoulder;
  }
  EXPECT_GT(driving, 100);
  EXPECT_GT(sidewalk, 10);
  EXPECT_GT(shoulder, 10);
}

TEST(RoadNetworkErrors, RefusesANetNewerThanTheInstalledSumo) {
  const std::filesystem::path file = SharedData("scenic-carla-sumo-nets/Town01.net.xml");
  LOOPBENCH_REQUIRE_DATA(file);
  try {
    RoadNetwork::Load(file);
    FAIL() << "a version 1.20 net was accepted";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(file.string()), std::string::npos) << message;
    EXPECT_NE(message.find("1.20"), std::string::npos) << message;
    EXPECT_NE(message.find("SUMO 1.15"), std::string::npos) << message;
  }
}

TEST(RoadNetworkErrors, MalformedXmlNamesFileAndLine) {
  const std::filesystem::path file = WriteTempFile(
      "broken.net.xml", "<net version=\"1.9\">\n  <edge id=\"a\">\n    <lane id=\"a_0\"\n</net>\n");
  try {
    RoadNetwork::Load(file);
    FAIL() << "malformed XML was accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), file.string());
    EXPECT_NE(error.place().find("line 4"), std::string::npos) << error.what();
  }
}

TEST(RoadNetworkErrors, MissingFileAttributeAndShape) {
  EXPECT_THROW(RoadNetwork::Load("/nonexistent/net.xml"), InputError);
  const auto expect_error = [](const std::string& lane, const std::string& needle) {
    const std::filesystem::path file = WriteTempFile(
        "bad.net.xml", "<net version=\"1.9\">\n<edge id=\"e1\">\n" + lane + "\n</edge>\n</net>\n");
    try {
      RoadNetwork::Load(file);
      ADD_FAILURE() << "accepted " << lane;
    } catch (const InputError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find(needle), std::string::npos) << message;
      EXPECT_NE(message.find("line 3"), std::string::npos) << message;
    }
  };
  expect_error(R"(<lane id="e1_0" index="0" speed="1" shape="0,0 1,1 2"/>)",
               "<lane id=\"e1_0\"> attribute shape");
  expect_error(R"(<lane id="e1_0" index="0" speed="1"/>)", "attribute shape");
  expect_error(R"(<lane id="e1_0" index="0" shape="0,0 1,1"/>)", "attribute speed");
  expect_error(R"(<lane id="e1_0" index="x" speed="1" shape="0,0 1,1"/>)", "attribute index");
}

}  // namespace
}  // namespace loopbench::routes
