// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/render/bev.h"

#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "loopbench/routes/road_network.h"
#include "loopbench/routes/route_planner.h"
#include "loopbench/routes/towns.h"

#include "opencv_headers.h"

namespace loopbench::render {
namespace {

constexpr double kHalfPi = 0.5 * std::numbers::pi;

const routes::RoadNetwork& Town() {
  static const routes::RoadNetwork network =
      routes::RoadNetwork::Load(routes::ResolveTown("town01_grid"));
  return network;
}

// An image as rendered, with pixel look-ups.
struct Image {
  std::vector<std::uint8_t> bytes;
  int width{0};
  int height{0};

  Bgr At(int column, int row) const {
    const std::size_t i = (static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                           static_cast<std::size_t>(column)) *
                          3;
    return {bytes[i], bytes[i + 1], bytes[i + 2]};
  }
};

// Where the pixels of one colour are.
struct ColourBlob {
  int count{0};
  double mean_column{0.0};
  double mean_row{0.0};
  double max_distance{0.0};  ///< px, from (expected_column, expected_row).
};

ColourBlob FindColour(const Image& image, Bgr colour, double expected_column, double expected_row) {
  ColourBlob blob;
  for (int row = 0; row < image.height; ++row) {
    for (int column = 0; column < image.width; ++column) {
      if (image.At(column, row) != colour) continue;
      ++blob.count;
      blob.mean_column += column;
      blob.mean_row += row;
      blob.max_distance =
          std::max(blob.max_distance, std::hypot(column - expected_column, row - expected_row));
    }
  }
  if (blob.count > 0) {
    blob.mean_column /= blob.count;
    blob.mean_row /= blob.count;
  }
  return blob;
}

Image RenderWith(const BevRenderer& renderer, const BevFrame& frame) {
  return {renderer.Render(frame), renderer.width(), renderer.height()};
}

BevFrame EgoAt(Vec2 position, double heading) {
  BevFrame frame;
  frame.ego.pose = {position, heading};
  return frame;
}

TEST(Bev, OutputHasTheParamsSize) {
  const BevRenderer renderer(Town(), {0.5, 320, 200});
  EXPECT_EQ(renderer.width(), 320);
  EXPECT_EQ(renderer.height(), 200);
  EXPECT_EQ(renderer.Render(EgoAt({200.0, 200.0}, 0.0)).size(), 320u * 200u * 3u);
}

TEST(Bev, RefusesNonPositiveParams) {
  EXPECT_THROW(BevRenderer(Town(), {0.0, 100, 100}), std::invalid_argument);
  EXPECT_THROW(BevRenderer(Town(), {0.25, 0, 100}), std::invalid_argument);
  EXPECT_THROW(BevRenderer(Town(), {0.25, 100, -1}), std::invalid_argument);
}

TEST(Bev, EgoIsGreenAtItsProjectedPixelAndNowhereElse) {
  const BevParams params;  // 0.25 m/px, 800 x 800
  const BevRenderer renderer(Town(), params);
  // Ego on s_c_1 (x = 205.25, northbound), view centred 5.25 m west and 8 m north of it.
  BevFrame frame = EgoAt({205.25, 100.0}, kHalfPi);
  frame.centre = {200.0, 108.0};
  const Image image = RenderWith(renderer, frame);

  // x right = east, y down = south.
  const double column = params.width / 2.0 + (205.25 - 200.0) / params.metres_per_pixel;
  const double row = params.height / 2.0 + (108.0 - 100.0) / params.metres_per_pixel;
  EXPECT_DOUBLE_EQ(column, 421.0);
  EXPECT_DOUBLE_EQ(row, 432.0);
  EXPECT_EQ(renderer.ToPixel(frame.centre, frame.ego.pose.position).x, column);
  EXPECT_EQ(renderer.ToPixel(frame.centre, frame.ego.pose.position).y, row);

  // 1 m behind the centre (south, so 4 px down) is inside the box and off the heading tick.
  EXPECT_EQ(image.At(421, 436), palette::kEgo);
  const ColourBlob ego = FindColour(image, palette::kEgo, column, row);
  // 4.89 m x 2.12 m at 0.0625 m^2/px is about 166 px, less the heading tick.
  EXPECT_GT(ego.count, 120);
  EXPECT_LT(ego.count, 220);
  // Half the diagonal is 2.66 m = 10.7 px: nothing green farther away.
  EXPECT_LE(ego.max_distance, 12.0);
  EXPECT_NEAR(ego.mean_column, column, 1.0);
  EXPECT_NEAR(ego.mean_row, row, 1.5);  // the tick removes pixels from the front half
  // Heading north: the box is taller than it is wide, and the tick is north of the centre.
  EXPECT_EQ(image.At(421, 432 - 12), palette::kEgoHeading);
  EXPECT_NE(image.At(421 + 7, 432), palette::kEgo);
  EXPECT_EQ(image.At(421, 432 + 8), palette::kEgo);
}

TEST(Bev, VehicleTenMetresEastIsFortyPixelsRight) {
  const BevRenderer renderer(Town(), {});
  BevFrame frame = EgoAt({300.0, 194.75}, std::numbers::pi);
  frame.centre = frame.ego.pose.position;
  ActorView car;
  car.kind = ActorKind::kVehicle;
  car.pose = {{310.0, 194.75}, std::numbers::pi};
  frame.actors.push_back(car);
  const Image image = RenderWith(renderer, frame);

  const ColourBlob orange = FindColour(image, palette::kVehicle, 440.0, 400.0);
  // 4.5 m x 1.9 m is 137 px.
  EXPECT_GT(orange.count, 110);
  EXPECT_LT(orange.count, 190);  // edges are drawn inclusively
  EXPECT_NEAR(orange.mean_column, 440.0, 0.75);
  EXPECT_NEAR(orange.mean_row, 400.0, 0.75);
  EXPECT_LE(orange.max_distance, 11.0);
  EXPECT_EQ(image.At(440, 400), palette::kVehicle);
  // The ego stays at the centre.
  EXPECT_NEAR(FindColour(image, palette::kEgo, 400.0, 400.0).mean_column, 400.0, 1.5);
}

TEST(Bev, ActorKindsHaveTheirColours) {
  const BevRenderer renderer(Town(), {});
  BevFrame frame = EgoAt({200.0, 100.0}, 0.0);
  frame.centre = {200.0, 100.0};
  ActorView walker;
  walker.kind = ActorKind::kPedestrian;
  walker.pose = {{190.0, 100.0}, 0.0};
  walker.length = 0.8;
  walker.width = 0.8;
  ActorView cone;
  cone.kind = ActorKind::kStatic;
  cone.pose = {{200.0, 110.0}, 0.3};
  cone.length = 2.0;
  cone.width = 1.0;
  frame.actors = {walker, cone};
  const Image image = RenderWith(renderer, frame);
  EXPECT_EQ(image.At(360, 400), palette::kPedestrian);
  EXPECT_EQ(image.At(400, 360), palette::kStatic);
  EXPECT_LE(FindColour(image, palette::kPedestrian, 360.0, 400.0).max_distance, 3.0);
  EXPECT_LE(FindColour(image, palette::kStatic, 400.0, 360.0).max_distance, 5.0);
}

TEST(Bev, StopLinesTakeTheirSignalColour) {
  const BevRenderer renderer(Town(), {});
  BevFrame frame = EgoAt({150.0, 150.0}, 0.0);
  frame.centre = {200.0, 200.0};
  StopLine red_line;
  red_line.left = {203.5, 189.0};
  red_line.right = {207.0, 189.0};
  StopLine green_line;
  green_line.left = {189.0, 196.5};
  green_line.right = {189.0, 193.0};
  StopLine unknown_line;  // no matching signal entry: off
  unknown_line.left = {211.0, 203.5};
  unknown_line.right = {211.0, 207.0};
  frame.stop_lines = {red_line, green_line, unknown_line};
  frame.signals = {SignalState::kRed, SignalState::kGreen};
  const Image image = RenderWith(renderer, frame);

  // Midpoints: (205.25, 189) -> (421, 444); (189, 194.75) -> (356, 421); (211, 205.25) -> (444,
  // 379).
  EXPECT_EQ(image.At(421, 444), palette::kSignalRed);
  EXPECT_EQ(image.At(356, 421), palette::kSignalGreen);
  EXPECT_EQ(image.At(444, 379), palette::kSignalOff);
  const ColourBlob red = FindColour(image, palette::kSignalRed, 421.0, 444.0);
  EXPECT_GE(red.count, 14);
  EXPECT_LE(red.max_distance, 9.0);
  const ColourBlob green = FindColour(image, palette::kSignalGreen, 356.0, 421.0);
  EXPECT_GE(green.count, 14);
  EXPECT_LE(green.max_distance, 9.0);

  frame.signals = {SignalState::kYellow, SignalState::kRed};
  const Image switched = RenderWith(renderer, frame);
  EXPECT_EQ(switched.At(421, 444), palette::kSignalYellow);
  EXPECT_EQ(switched.At(356, 421), palette::kSignalRed);
  EXPECT_EQ(FindColour(switched, palette::kSignalGreen, 0.0, 0.0).count, 0);
}

TEST(Bev, DrawsTheMapRouteAndTrail) {
  const BevRenderer renderer(Town(), {});
  const DenseRoute route = routes::PlanRoute(Town(), {{205.25, 40.0}, {205.25, 180.0}}, "test");
  BevFrame frame = EgoAt({205.25, 60.0}, kHalfPi);
  frame.centre = {200.0, 100.0};
  frame.route = &route;
  frame.ego_trail = {{194.75, 60.0}, {194.75, 140.0}};
  const Image image = RenderWith(renderer, frame);
  // Right driving lane s_c_1 at x = 205.25 carries the route; c_s_1 at x = 194.75 the trail.
  // y = 120 -> row 320; x = 205.25 -> column 421; x = 194.75 -> column 379.
  EXPECT_EQ(image.At(421, 320), palette::kRoute);
  EXPECT_EQ(image.At(379, 320), palette::kEgoTrail);
  // Between the lanes' centres: road surface; the sidewalk (x = 207 to 209): lighter.
  EXPECT_EQ(image.At(412, 320), palette::kDrivingLane);
  EXPECT_EQ(image.At(432, 320), palette::kSidewalk);
  // Far from any road: background.
  EXPECT_EQ(image.At(700, 320), palette::kBackground);
  // Without a route, no route pixels.
  frame.route = nullptr;
  EXPECT_EQ(FindColour(RenderWith(renderer, frame), palette::kRoute, 0.0, 0.0).count, 0);
}

BevFrame BusyFrame(const DenseRoute* route) {
  BevFrame frame = EgoAt({205.25, 150.0}, kHalfPi + 0.1);
  frame.centre = {200.0, 180.0};
  frame.route = route;
  for (int i = 0; i < 20; ++i) frame.ego_trail.push_back({205.25, 100.0 + 2.5 * i});
  frame.stop_lines = Town().StopLines();
  for (std::size_t i = 0; i < frame.stop_lines.size(); ++i) {
    frame.signals.push_back(i % 3 == 0 ? SignalState::kRed
                                       : (i % 3 == 1 ? SignalState::kGreen : SignalState::kYellow));
  }
  for (int i = 0; i < 6; ++i) {
    ActorView actor;
    actor.kind = static_cast<ActorKind>(i % 3);
    actor.pose = {{194.75 - 0.3 * i, 230.0 - 9.0 * i}, -kHalfPi + 0.05 * i};
    if (actor.kind == ActorKind::kPedestrian) {
      actor.pose.position = {207.5 - 0.4 * i, 230.0 - 9.0 * i};
      actor.length = 0.6;
      actor.width = 0.6;
    } else if (actor.kind == ActorKind::kStatic) {
      actor.length = 1.2;
      actor.width = 0.8;
    }
    frame.actors.push_back(actor);
  }
  return frame;
}

TEST(Bev, SameFrameGivesIdenticalBytes) {
  const DenseRoute route = routes::PlanRoute(Town(), {{205.25, 40.0}, {360.0, 194.75}}, "test");
  const BevFrame frame = BusyFrame(&route);
  const BevRenderer renderer(Town(), {});
  const std::vector<std::uint8_t> first = renderer.Render(frame);
  const std::vector<std::uint8_t> second = renderer.Render(frame);
  EXPECT_TRUE(first == second);
  EXPECT_TRUE(BevRenderer(Town(), {}).Render(frame) == first);
}

TEST(Bev, FarAwayAndNonFiniteInputsDoNotBreakDrawing) {
  const BevRenderer renderer(Town(), {});
  BevFrame frame = EgoAt({1.0e12, -1.0e12}, 0.0);
  frame.centre = {-5.0e11, 3.0e11};
  frame.ego_trail = {{0.0, 0.0}, {std::nan(""), 1.0}, {1.0e15, 1.0}};
  const Image image = RenderWith(renderer, frame);
  EXPECT_EQ(FindColour(image, palette::kEgo, 0.0, 0.0).count, 0);
  EXPECT_EQ(image.At(400, 400), palette::kBackground);
}

std::filesystem::path TempFolder() {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() /
                                       ("loopbench_render_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  return folder;
}

TEST(Bev, WritePngRoundTripsThroughImread) {
  const BevRenderer renderer(Town(), {0.5, 300, 200});
  const std::vector<std::uint8_t> bytes = renderer.Render(BusyFrame(nullptr));
  const std::filesystem::path file = TempFolder() / "frame.png";
  WritePng(file, bytes, 300, 200);
  const cv::Mat read = cv::imread(file.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(read.empty());
  EXPECT_EQ(read.cols, 300);
  EXPECT_EQ(read.rows, 200);
  ASSERT_EQ(read.type(), CV_8UC3);
  ASSERT_TRUE(read.isContinuous());
  // PNG is lossless: the very same bytes come back.
  EXPECT_TRUE(std::vector<std::uint8_t>(read.data, read.data + bytes.size()) == bytes);
  std::filesystem::remove_all(file.parent_path());
}

TEST(Bev, WritePngNamesTheFileItCannotWrite) {
  const std::vector<std::uint8_t> bytes(4 * 3 * 3, 0);
  const std::filesystem::path file = "/nonexistent-loopbench-folder/frame.png";
  try {
    WritePng(file, bytes, 4, 3);
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(file.string()), std::string::npos) << error.what();
  }
  EXPECT_THROW(WritePng("/tmp/x.png", bytes, 5, 3), std::invalid_argument);
}

// Writes a whole-town picture to the build folder, for people to look at.
TEST(Bev, WritesAWholeTownSample) {
  const DenseRoute route = routes::PlanRoute(Town(), {{205.25, 40.0}, {360.0, 194.75}}, "sample");
  BevFrame frame = BusyFrame(&route);
  frame.centre = {200.0, 200.0};
  const BevRenderer renderer(Town(), {0.5, 960, 960});
  const std::filesystem::path file =
      std::filesystem::path(LOOPBENCH_BINARY_DIR) / "render" / "bev_town01_grid.png";
  std::filesystem::create_directories(file.parent_path());
  WritePng(file, renderer.Render(frame), renderer.width(), renderer.height());
  EXPECT_TRUE(std::filesystem::is_regular_file(file));
  // And a close-up of the signalised junction c.
  const BevRenderer close_up(Town(), {0.125, 640, 640});
  const std::filesystem::path close_up_file = file.parent_path() / "bev_town01_grid_c.png";
  WritePng(close_up_file, close_up.Render(frame), close_up.width(), close_up.height());
  EXPECT_TRUE(std::filesystem::is_regular_file(close_up_file));
}

}  // namespace
}  // namespace loopbench::render
