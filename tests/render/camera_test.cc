// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "loopbench/common/error.h"
#include "loopbench/render/bev.h"
#include "loopbench/render/camera_renderer.h"
#include "loopbench/render/video.h"
#include "loopbench/routes/road_network.h"
#include "loopbench/routes/towns.h"

namespace loopbench::render {
namespace {

constexpr double kHalfPi = 0.5 * std::numbers::pi;
constexpr int kWidth = 320;
constexpr int kHeight = 180;

const routes::RoadNetwork& Town() {
  static const routes::RoadNetwork network =
      routes::RoadNetwork::Load(routes::ResolveTown("town01_grid"));
  return network;
}

// One renderer for the whole binary: the static town is built once.
CameraRenderer& Renderer() {
  static CameraRenderer renderer(Town(), {});
  return renderer;
}

// Bench2Drive's rig at test size, with depth and semantics.
std::vector<CameraSpec> SmallRig() {
  std::vector<CameraSpec> rig = Bench2DriveCameraRig();
  for (CameraSpec& camera : rig) {
    camera.width = kWidth;
    camera.height = kHeight;
    camera.depth = true;
    camera.semantic = true;
  }
  return rig;
}

// s_c_1 northbound, 100 m south of the signalised junction c.
SceneSnapshot EgoNorthbound(double y = 100.0) {
  SceneSnapshot snapshot;
  snapshot.ego.pose = {{205.25, y}, kHalfPi};
  return snapshot;
}

// A world point in the CARLA vehicle frame of the ego (x forward, y right, z up).
struct Carla {
  double x, y, z;
};
Carla ToEgo(const EgoState& ego, Point3 world) {
  const Vec2 local = ego.pose.ToLocal({world.x, world.y});
  return {local.x, -local.y, world.z};
}

// Where an ego-frame point falls in a camera, from the image's own K and camera-to-ego matrix
// (the way a planner would use them); nullopt behind the camera.
struct Pixel {
  double column, row;
};
std::optional<Pixel> Project(const CameraImage& image, Carla p) {
  const double* m = image.extrinsics;
  const double d[3] = {p.x - m[3], p.y - m[7], p.z - m[11]};
  // Inverse rotation = transpose: camera-frame (x forward, y right, z up) coordinates.
  const double cx = m[0] * d[0] + m[4] * d[1] + m[8] * d[2];
  const double cy = m[1] * d[0] + m[5] * d[1] + m[9] * d[2];
  const double cz = m[2] * d[0] + m[6] * d[1] + m[10] * d[2];
  if (cx <= 0.1) return std::nullopt;
  const double* k = image.intrinsics;
  return Pixel{k[2] + k[0] * cy / cx, k[5] - k[4] * cz / cx};
}

bool Inside(const CameraImage& image, const Pixel& p) {
  return p.column >= 0.0 && p.row >= 0.0 && p.column < image.width && p.row < image.height;
}

std::size_t Index(const CameraImage& image, int column, int row) {
  return static_cast<std::size_t>(row) * static_cast<std::size_t>(image.width) +
         static_cast<std::size_t>(column);
}

int CountClass(const CameraImage& image, SemanticClass cls) {
  int count = 0;
  for (const std::uint8_t id : image.semantic) count += id == static_cast<std::uint8_t>(cls);
  return count;
}

double MeanLuminance(const std::vector<CameraImage>& images) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const CameraImage& image : images) {
    for (std::size_t i = 0; i < image.bgra.size(); i += 4) {
      sum += 0.114 * image.bgra[i] + 0.587 * image.bgra[i + 1] + 0.299 * image.bgra[i + 2];
      ++n;
    }
  }
  return sum / static_cast<double>(n);
}

// Writes the six cameras, their semantics and depth, and a mosaic with the BEV, when
// LOOPBENCH_CAMERA_SAMPLES names a folder (for people to look at; the tests do not need it).
void MaybeWriteSamples(const std::string& name, const SceneSnapshot& snapshot,
                       const std::vector<CameraImage>& images) {
  const char* folder = std::getenv("LOOPBENCH_CAMERA_SAMPLES");
  if (folder == nullptr) return;
  const std::filesystem::path out(folder);
  std::filesystem::create_directories(out);
  for (const CameraImage& image : images) {
    WritePng(out / (name + "_" + image.id + ".png"), ToBgr(image));
    if (!image.semantic.empty()) {
      WritePng(out / (name + "_" + image.id + "_semantic.png"), SemanticToBgr(image));
    }
    if (!image.depth.empty()) {
      WritePng(out / (name + "_" + image.id + "_depth.png"), DepthToBgr(image));
    }
  }
  const BevRenderer bev(Town(), {0.25, 400, 400});
  BevFrame frame;
  frame.centre = snapshot.ego.pose.position;
  frame.ego = snapshot.ego;
  frame.actors = snapshot.actors;
  frame.stop_lines = snapshot.stop_lines;
  frame.signals = snapshot.signals;
  FrameOverlay overlay;
  overlay.speed = snapshot.ego.speed();
  overlay.command = "LANEFOLLOW";
  overlay.infractions = {"sample: no infraction"};
  const BgrImage mosaic =
      ComposeMosaic(images, {400, 400, bev.Render(frame)}, overlay, {480, MosaicLayout{}.order});
  WritePng(out / (name + "_mosaic.png"), mosaic);
}

ActorView Car(std::uint32_t id, Vec2 at, double heading) {
  ActorView car;
  car.id = {id};
  car.kind = ActorKind::kVehicle;
  car.pose = {at, heading};
  return car;
}

// A busy street scene for the sample pictures: traffic, people, a cone, lights.
SceneSnapshot BusyStreet(const WeatherParameters& weather) {
  SceneSnapshot snapshot = EgoNorthbound(165.0);
  snapshot.weather = weather;
  snapshot.actors.push_back(Car(1, {205.25, 178.0}, kHalfPi));
  snapshot.actors.push_back(Car(2, {201.75, 183.0}, kHalfPi));
  snapshot.actors.push_back(Car(3, {194.75, 172.0}, -kHalfPi));
  snapshot.actors.push_back(Car(4, {198.25, 150.0}, -kHalfPi));
  ActorView bus = Car(5, {194.75, 215.0}, -kHalfPi);
  bus.length = 12.0;
  bus.width = 2.5;
  snapshot.actors.push_back(bus);
  ActorView truck = Car(6, {205.25, 145.0}, kHalfPi);
  truck.length = 8.0;
  truck.width = 2.4;
  snapshot.actors.push_back(truck);
  for (std::uint32_t i = 0; i < 4; ++i) {
    ActorView person;
    person.id = {10 + i};
    person.kind = ActorKind::kPedestrian;
    person.pose = {{208.3 + 0.4 * i, 168.0 + 3.0 * i}, kHalfPi};
    snapshot.actors.push_back(person);
  }
  ActorView bike = Car(20, {207.6, 158.0}, kHalfPi);
  bike.length = 1.8;
  bike.width = 0.6;
  bike.velocity = {0.0, 4.0};
  snapshot.actors.push_back(bike);
  snapshot.props.push_back({PropKind::kCone, {{203.6, 171.0}, 0.0}});
  snapshot.props.push_back({PropKind::kCone, {{203.6, 173.0}, 0.0}});
  snapshot.props.push_back({PropKind::kWarningSign, {{208.2, 150.0}, -kHalfPi}});
  snapshot.stop_lines = Town().StopLines();
  for (const StopLine& line : snapshot.stop_lines) {
    // North-south approaches red, east-west green.
    const bool north_south = std::abs(std::cos(line.lane_heading)) < 0.5;
    snapshot.signals.push_back(north_south ? SignalState::kRed : SignalState::kGreen);
  }
  return snapshot;
}

TEST(Camera, ImagesHaveTheRequestedSizeAndMatrices) {
  const std::vector<CameraImage> images = Renderer().Render(EgoNorthbound(), SmallRig());
  ASSERT_EQ(images.size(), 6u);
  for (const CameraImage& image : images) {
    EXPECT_EQ(image.width, kWidth);
    EXPECT_EQ(image.height, kHeight);
    EXPECT_EQ(image.bgra.size(), static_cast<std::size_t>(kWidth * kHeight * 4));
    EXPECT_EQ(image.depth.size(), static_cast<std::size_t>(kWidth * kHeight));
    EXPECT_EQ(image.semantic.size(), static_cast<std::size_t>(kWidth * kHeight));
  }
  EXPECT_EQ(images[0].id, "CAM_FRONT");
  // 70 degrees over 320 pixels: f = 160 / tan(35 degrees).
  EXPECT_NEAR(images[0].intrinsics[0], 160.0 / std::tan(35.0 * std::numbers::pi / 180.0), 1e-9);
  EXPECT_DOUBLE_EQ(images[0].intrinsics[2], 160.0);
  EXPECT_DOUBLE_EQ(images[0].intrinsics[5], 90.0);
  EXPECT_DOUBLE_EQ(images[3].extrinsics[3], -2.0);    // CAM_BACK 2 m behind the centre
  EXPECT_NEAR(images[3].extrinsics[0], -1.0, 1e-12);  // and looking backwards
  // No depth or semantics when not asked for.
  std::vector<CameraSpec> plain = SmallRig();
  plain[0].depth = plain[0].semantic = false;
  const std::vector<CameraImage> without = Renderer().Render(EgoNorthbound(), {plain[0]});
  EXPECT_TRUE(without[0].depth.empty());
  EXPECT_TRUE(without[0].semantic.empty());
}

TEST(Camera, CarTenMetresAheadIsInTheFrontCameraAtItsProjectionAndNowhereElse) {
  SceneSnapshot snapshot = EgoNorthbound();
  snapshot.actors.push_back(Car(7, {205.25, 110.0}, kHalfPi));
  const std::vector<CameraImage> images = Renderer().Render(snapshot, SmallRig());
  MaybeWriteSamples("car_ahead", snapshot, images);
  const CameraImage& front = images[0];
  // The middle of the car's rear face: 10 m ahead less half its 4.5 m length, 0.6 m up.
  const auto rear = Project(front, ToEgo(snapshot.ego, {205.25, 110.0 - 2.25, 0.6}));
  ASSERT_TRUE(rear.has_value());
  ASSERT_TRUE(Inside(front, *rear));
  const int column = static_cast<int>(rear->column);
  const int row = static_cast<int>(rear->row);
  EXPECT_EQ(front.semantic[Index(front, column, row)],
            static_cast<std::uint8_t>(SemanticClass::kCar));
  // The car's pixels are centred on the image's middle column (it is straight ahead), and it
  // is about 1.9 m wide: 1.9 / 7.75 * f = 56 px at the rear face.
  int count = 0;
  double sum_column = 0.0;
  int min_column = kWidth, max_column = -1;
  for (int r = 0; r < kHeight; ++r) {
    for (int c = 0; c < kWidth; ++c) {
      if (front.semantic[Index(front, c, r)] != static_cast<std::uint8_t>(SemanticClass::kCar))
        continue;
      ++count;
      sum_column += c;
      min_column = std::min(min_column, c);
      max_column = std::max(max_column, c);
    }
  }
  ASSERT_GT(count, 500);
  EXPECT_NEAR(sum_column / count, 160.0, 2.0);
  const double focal = front.intrinsics[0];
  EXPECT_NEAR(max_column - min_column + 1, 1.9 / (10.0 - 2.25 - 0.8) * focal, 6.0);
  // Depth there is the distance to the rear face along the camera axis.
  EXPECT_NEAR(front.depth[Index(front, column, row)], 10.0 - 2.25 - 0.8, 0.1);
  for (std::size_t i = 1; i < images.size(); ++i) {
    EXPECT_EQ(CountClass(images[i], SemanticClass::kCar), 0) << images[i].id;
  }
}

TEST(Camera, DepthAtTheCentreOfAWallTwentyMetresAheadIsTwentyMetres) {
  SceneSnapshot snapshot = EgoNorthbound();
  // The wall's front face 20 m ahead of CAM_FRONT (0.8 m ahead of the centre); 0.4 m thick.
  snapshot.props.push_back(
      {PropKind::kWall, {{205.25, 100.0 + 0.8 + 20.0 + 0.2}, kHalfPi}, 0.4, 12.0, 6.0});
  const std::vector<CameraImage> images = Renderer().Render(snapshot, SmallRig());
  const CameraImage& front = images[0];
  const float depth = front.depth[Index(front, kWidth / 2, kHeight / 2)];
  EXPECT_NEAR(depth, 20.0, 0.2);
  EXPECT_EQ(front.semantic[Index(front, kWidth / 2, kHeight / 2)],
            static_cast<std::uint8_t>(SemanticClass::kWall));
  // The sky reads as CARLA's 1000 m.
  EXPECT_FLOAT_EQ(images[3].depth[Index(images[3], kWidth / 2, 2)], 1000.0f);
}

TEST(Camera, RedLightAheadShowsRedWhereItsLampProjects) {
  SceneSnapshot snapshot = EgoNorthbound(172.0);  // 17 m before the stop line at y = 189
  for (const StopLine& line : Town().StopLines()) {
    if (line.lane_id == "s_c_1") {
      snapshot.stop_lines.push_back(line);
      snapshot.signals.push_back(SignalState::kRed);
    }
  }
  ASSERT_FALSE(snapshot.stop_lines.empty());
  const StopLine& line = snapshot.stop_lines.front();
  std::vector<CameraSpec> rig = SmallRig();
  rig.resize(1);
  auto lamp_colour = [&](SignalState lamp, const std::vector<CameraImage>& images) {
    const auto p = Project(images[0], ToEgo(snapshot.ego, TrafficLightLampPosition(line, lamp)));
    EXPECT_TRUE(p.has_value() && Inside(images[0], *p));
    const std::size_t i = Index(images[0], static_cast<int>(p->column), static_cast<int>(p->row));
    return std::array<int, 3>{images[0].bgra[4 * i + 2], images[0].bgra[4 * i + 1],
                              images[0].bgra[4 * i]};  // r, g, b
  };
  const std::vector<CameraImage> red = Renderer().Render(snapshot, rig);
  MaybeWriteSamples("red_light", snapshot, red);
  const auto red_lamp = lamp_colour(SignalState::kRed, red);
  EXPECT_GT(red_lamp[0], 200);
  EXPECT_LT(red_lamp[1], 80);
  EXPECT_LT(red_lamp[2], 80);
  const auto green_lamp_off = lamp_colour(SignalState::kGreen, red);
  EXPECT_LT(green_lamp_off[1], 100);
  const auto lamp =
      Project(red[0], ToEgo(snapshot.ego, TrafficLightLampPosition(line, SignalState::kRed)));
  EXPECT_EQ(
      red[0].semantic[Index(red[0], static_cast<int>(lamp->column), static_cast<int>(lamp->row))],
      static_cast<std::uint8_t>(SemanticClass::kTrafficLight));

  snapshot.signals.assign(snapshot.stop_lines.size(), SignalState::kGreen);
  const std::vector<CameraImage> green = Renderer().Render(snapshot, rig);
  const auto green_lamp = lamp_colour(SignalState::kGreen, green);
  EXPECT_GT(green_lamp[1], 200);
  EXPECT_LT(green_lamp[0], 80);
  const auto red_lamp_off = lamp_colour(SignalState::kRed, green);
  EXPECT_LT(red_lamp_off[0], 100);
}

TEST(Camera, TheSixCamerasTogetherSeeEveryDirection) {
  // Out in the open, 1.5 km from the town, so that no building hides a post.
  SceneSnapshot snapshot;
  snapshot.ego.pose = {{1500.0, 1500.0}, 0.3};
  // A post every 5 degrees, 12 m from the rig's middle, at camera height.
  std::vector<double> bearings;
  for (int degrees = 0; degrees < 360; degrees += 5) {
    const double bearing = degrees * std::numbers::pi / 180.0;  // anticlockwise from ahead
    bearings.push_back(bearing);
    const Vec2 at = snapshot.ego.pose.ToWorld({12.0 * std::cos(bearing), 12.0 * std::sin(bearing)});
    snapshot.props.push_back(
        {PropKind::kWall, {at, snapshot.ego.pose.heading + bearing}, 0.3, 0.6, 3.0});
  }
  const std::vector<CameraImage> images = Renderer().Render(snapshot, SmallRig());
  MaybeWriteSamples("posts", snapshot, images);
  for (const double bearing : bearings) {
    const Vec2 at = snapshot.ego.pose.ToWorld({12.0 * std::cos(bearing), 12.0 * std::sin(bearing)});
    int seen_by = 0;
    for (const CameraImage& image : images) {
      const auto p = Project(image, ToEgo(snapshot.ego, {at.x, at.y, 1.6}));
      if (!p || !Inside(image, *p)) continue;
      seen_by +=
          image.semantic[Index(image, static_cast<int>(p->column), static_cast<int>(p->row))] ==
          static_cast<std::uint8_t>(SemanticClass::kWall);
    }
    EXPECT_GE(seen_by, 1) << "no camera sees the post at " << bearing * 180.0 / std::numbers::pi
                          << " degrees";
  }
}

TEST(Camera, NightIsDarkerThanNoon) {
  const SceneSnapshot noon = BusyStreet(*Bench2DriveWeather(0));
  const SceneSnapshot night = BusyStreet(*Bench2DriveWeather(19));
  const std::vector<CameraImage> noon_images = Renderer().Render(noon, SmallRig());
  const std::vector<CameraImage> night_images = Renderer().Render(night, SmallRig());
  const double noon_luminance = MeanLuminance(noon_images);
  const double night_luminance = MeanLuminance(night_images);
  std::printf("mean luminance of the six cameras: noon %.1f, night %.1f (of 255)\n", noon_luminance,
              night_luminance);
  EXPECT_GT(noon_luminance, 60.0);
  EXPECT_LT(night_luminance, 0.4 * noon_luminance);
}

// The same stretch of road at night, 8 m ahead of the ego (CAM_FRONT) and 8 m behind it
// (CAM_BACK, the ego moved on 16 m): street lamps are the same, only the ego's headlights differ.
TEST(Camera, AtNightTheEgosHeadlightsLightTheRoadAhead) {
  const Point3 road{205.25, 108.0, 0.0};
  std::vector<CameraSpec> rig;
  for (const CameraSpec& camera : SmallRig()) {
    if (camera.id == "CAM_FRONT" || camera.id == "CAM_BACK") rig.push_back(camera);
  }
  ASSERT_EQ(rig.size(), 2u);
  auto luminance_at = [&](double ego_y, const std::string& id) {
    SceneSnapshot snapshot = EgoNorthbound(ego_y);
    snapshot.weather = *Bench2DriveWeather(19);
    for (const CameraImage& image : Renderer().Render(snapshot, rig)) {
      if (image.id != id) continue;
      const auto pixel = Project(image, ToEgo(snapshot.ego, road));
      EXPECT_TRUE(pixel && Inside(image, *pixel)) << id;
      if (!pixel || !Inside(image, *pixel)) return 0.0;
      double sum = 0.0;
      int n = 0;
      for (int dr = -2; dr <= 2; ++dr) {
        for (int dc = -2; dc <= 2; ++dc) {
          const int column = std::clamp(static_cast<int>(pixel->column) + dc, 0, image.width - 1);
          const int row = std::clamp(static_cast<int>(pixel->row) + dr, 0, image.height - 1);
          const std::size_t i = 4 * Index(image, column, row);
          sum += 0.114 * image.bgra[i] + 0.587 * image.bgra[i + 1] + 0.299 * image.bgra[i + 2];
          ++n;
        }
      }
      return sum / n;
    }
    return 0.0;
  };
  const double lit = luminance_at(100.0, "CAM_FRONT");
  const double unlit = luminance_at(116.0, "CAM_BACK");
  std::printf("road 8 m ahead at night: %.1f, 8 m behind: %.1f (of 255)\n", lit, unlit);
  EXPECT_GT(lit, unlit + 10.0);
}

TEST(Camera, StillsAreForRealInfractionsOnly) {
  for (const char* key :
       {"collisions_vehicle", "collisions_pedestrian", "collisions_layout", "red_light",
        "stop_infraction", "outside_route_lanes", "route_dev", "vehicle_blocked",
        "yield_emergency_vehicle_infractions", "scenario_timeouts", "route_timeout"}) {
    EXPECT_TRUE(InfractionWantsStill(key)) << key;
  }
  EXPECT_FALSE(InfractionWantsStill("min_speed_infractions"));
  EXPECT_FALSE(InfractionWantsStill(""));
}

TEST(Camera, EveryBench2DriveWeatherLooksDifferent) {
  const std::vector<int> ids = Bench2DriveWeatherIds();
  ASSERT_EQ(ids.size(), 23u);
  std::vector<CameraSpec> rig = SmallRig();
  rig.resize(1);
  std::vector<std::vector<std::uint8_t>> pictures;
  for (const int id : ids) {
    pictures.push_back(Renderer().Render(BusyStreet(*Bench2DriveWeather(id)), rig)[0].bgra);
  }
  for (std::size_t a = 0; a < pictures.size(); ++a) {
    for (std::size_t b = a + 1; b < pictures.size(); ++b) {
      double difference = 0.0;
      for (std::size_t i = 0; i < pictures[a].size(); ++i) {
        difference += std::abs(pictures[a][i] - pictures[b][i]);
      }
      difference /= static_cast<double>(pictures[a].size());
      EXPECT_GT(difference, 1.0) << "weathers " << ids[a] << " and " << ids[b];
    }
  }
}

TEST(Camera, TheSameSnapshotRendersToIdenticalBytes) {
  WeatherParameters rain = *Bench2DriveWeather(8);
  const SceneSnapshot snapshot = BusyStreet(rain);
  const std::vector<CameraImage> a = Renderer().Render(snapshot, SmallRig());
  const std::vector<CameraImage> b = Renderer().Render(snapshot, SmallRig());
  CameraRenderer second(Town(), {});
  const std::vector<CameraImage> c = second.Render(snapshot, SmallRig());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].bgra, b[i].bgra) << a[i].id;
    EXPECT_EQ(a[i].semantic, b[i].semantic) << a[i].id;
    EXPECT_EQ(a[i].depth, b[i].depth) << a[i].id;
    EXPECT_EQ(a[i].bgra, c[i].bgra) << a[i].id;
  }
}

// Where the ground and the sky dome cover every pixel the colour is not cleared: nothing of an
// earlier frame may show through. A renderer that cleared to another colour and drew a night
// scene elsewhere, with colour only, gives the same bytes for a noon frame as a fresh one; a camera
// 100 m up too (there the ground ends below the dome's rim, 400 m away: its colour must be
// cleared).
TEST(Camera, NothingOfAnEarlierFrameShowsThrough) {
  std::vector<CameraSpec> rig = SmallRig();
  rig[1].z = 100.0;
  rig[1].pitch = -15.0;
  const SceneSnapshot noon = BusyStreet(*Bench2DriveWeather(0));
  SceneSnapshot elsewhere = BusyStreet(*Bench2DriveWeather(19));
  elsewhere.ego.pose = {{201.75, 196.0}, 2.5};
  std::vector<CameraSpec> colour_only = rig;
  for (CameraSpec& camera : colour_only) camera.semantic = camera.depth = false;
  CameraRenderer used(Town(), {});
  (void)used.RenderClearOnly(rig);  // every pixel in another colour
  (void)used.Render(elsewhere, colour_only);
  (void)used.Render(elsewhere, rig);
  const std::vector<CameraImage> after = used.Render(noon, rig);
  CameraRenderer fresh(Town(), {});
  const std::vector<CameraImage> first = fresh.Render(noon, rig);
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_TRUE(after[i].bgra == first[i].bgra) << first[i].id;
    EXPECT_TRUE(after[i].semantic == first[i].semantic) << first[i].id;
    EXPECT_TRUE(after[i].depth == first[i].depth) << first[i].id;
  }
}

// No ground is drawn under the roads, yet nothing below the horizon shows the sky: no crack
// between the ground's pieces, and no ray passing under a road's edge into the cut-out (those
// rays graze the ground far off, so the cameras are full size). Egos on and beside the roads,
// looking along, across and obliquely over road edges and kerbs.
TEST(Camera, NoSkyShowsThroughTheGroundBelowTheHorizon) {
  std::vector<CameraSpec> rig = Bench2DriveCameraRig();
  for (CameraSpec& camera : rig) camera.semantic = true;
  const Pose2 poses[] = {{{205.25, 100.0}, kHalfPi},
                         {{203.5, 150.0}, kHalfPi + 0.4},
                         {{200.0, 200.0}, 0.8},
                         {{160.0, 205.25}, 0.1},
                         {{207.0, 120.0}, -kHalfPi + 0.25},
                         {{194.75, 230.0}, -kHalfPi - 0.6}};
  std::vector<CameraImage> images;
  for (const Pose2& pose : poses) {
    SceneSnapshot snapshot;
    snapshot.ego.pose = pose;
    Renderer().Render(snapshot, rig, images);
    for (const CameraImage& image : images) {
      // Level cameras: the horizon is the principal point's row; 8 rows below it the ground
      // is at most 230 m away (the terrain reaches 250 m past the roads, the view 400 m).
      const int first_row = static_cast<int>(image.intrinsics[5]) + 8;
      int sky = 0;
      for (int row = first_row; row < image.height; ++row) {
        for (int column = 0; column < image.width; ++column) {
          sky += image.semantic[Index(image, column, row)] ==
                 static_cast<std::uint8_t>(SemanticClass::kSky);
        }
      }
      EXPECT_EQ(sky, 0) << image.id << " at (" << pose.position.x << ", " << pose.position.y << ")";
    }
  }
}

// The one-layer bound of the benchmarks draws every pixel exactly once, in the quad's colour.
TEST(Camera, FlatLayerCoversEveryPixelOnce) {
  std::vector<CameraImage> images;
  Renderer().RenderFlatLayer(SmallRig(), images);
  ASSERT_EQ(images.size(), SmallRig().size());
  for (const CameraImage& image : images) {
    ASSERT_EQ(image.bgra.size(), 4u * kWidth * kHeight);
    std::size_t other = 0;
    for (std::size_t i = 0; i < image.bgra.size(); i += 4) {
      const bool quad = image.bgra[i] == 160 && image.bgra[i + 1] == 140 &&
                        image.bgra[i + 2] == 120 && image.bgra[i + 3] == 255;
      other += quad ? 0 : 1;
    }
    EXPECT_EQ(other, 0u) << image.id;
  }
}

// Occlusion culling leaves out only what building walls hide: the same pictures, depth and
// semantics byte for byte as drawing everything in view, with fewer triangles.
TEST(Camera, OcclusionCullingChangesNoPixelAndDrawsLess) {
  CameraRenderer everything(Town(), {.occlusion_culling = false});
  SceneSnapshot down_the_street = BusyStreet(*Bench2DriveWeather(19));  // night: light pools
  SceneSnapshot at_the_junction = BusyStreet(*Bench2DriveWeather(0));
  at_the_junction.ego.pose = {{201.75, 196.0}, 0.3};
  SceneSnapshot between_blocks = EgoNorthbound(60.0);
  between_blocks.ego.pose.heading = 2.0;
  // Larger than the other tests' images: slivers seen through the gaps between buildings
  // are a pixel or two wide.
  std::vector<CameraSpec> rig = SmallRig();
  for (CameraSpec& camera : rig) {
    camera.width = 800;
    camera.height = 450;
  }
  for (const SceneSnapshot& snapshot : {down_the_street, at_the_junction, between_blocks}) {
    const std::vector<CameraImage> culled = Renderer().Render(snapshot, rig);
    const std::size_t culled_triangles = Renderer().drawn_triangle_count();
    const std::vector<CameraImage> all = everything.Render(snapshot, rig);
    EXPECT_LT(culled_triangles, everything.drawn_triangle_count());
    for (std::size_t i = 0; i < all.size(); ++i) {
      // Compared whole (EXPECT_TRUE, not EXPECT_EQ: a failure would print 1.4 MB of bytes).
      EXPECT_TRUE(culled[i].bgra == all[i].bgra) << all[i].id;
      EXPECT_TRUE(culled[i].semantic == all[i].semantic) << all[i].id;
      EXPECT_TRUE(culled[i].depth == all[i].depth) << all[i].id;
    }
  }
}

// A vehicle's body is an occluder too: a car in the same lane behind a bus is in view but not
// drawn, and the pictures are those of drawing everything.
TEST(Camera, ABusHidesTheCarBehindIt) {
  SceneSnapshot bus_only = EgoNorthbound(100.0);
  ActorView bus = Car(5, {205.25, 112.0}, kHalfPi);  // its rear 6 m ahead of the ego
  bus.length = 12.0;
  bus.width = 2.5;
  bus_only.actors.push_back(bus);
  SceneSnapshot bus_and_car = bus_only;
  bus_and_car.actors.push_back(Car(1, {205.25, 130.0}, kHalfPi));
  CameraRenderer everything(Town(), {.occlusion_culling = false});
  const std::vector<CameraSpec> rig = SmallRig();
  everything.Render(bus_only, rig);
  const std::size_t all_bus = everything.drawn_triangle_count();
  const std::vector<CameraImage> all = everything.Render(bus_and_car, rig);
  EXPECT_GT(everything.drawn_triangle_count(), all_bus);  // the car is in view
  Renderer().Render(bus_only, rig);
  const std::size_t culled_bus = Renderer().drawn_triangle_count();
  const std::vector<CameraImage> culled = Renderer().Render(bus_and_car, rig);
  EXPECT_EQ(Renderer().drawn_triangle_count(), culled_bus);  // but hidden
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_TRUE(culled[i].bgra == all[i].bgra) << all[i].id;
    EXPECT_TRUE(culled[i].semantic == all[i].semantic) << all[i].id;
    EXPECT_TRUE(culled[i].depth == all[i].depth) << all[i].id;
  }
}

TEST(Camera, WritesTheSamplePictureSet) {
  const SceneSnapshot noon = BusyStreet(*Bench2DriveWeather(0));
  MaybeWriteSamples("noon", noon, Renderer().Render(noon, SmallRig()));
  const SceneSnapshot night = BusyStreet(*Bench2DriveWeather(19));
  MaybeWriteSamples("night", night, Renderer().Render(night, SmallRig()));
  if (std::getenv("LOOPBENCH_CAMERA_SAMPLES") == nullptr) {
    GTEST_SKIP() << "set LOOPBENCH_CAMERA_SAMPLES to a folder to write the sample pictures";
  }
}

std::string RefusalOf(const std::vector<CameraSpec>& rig) {
  try {
    CheckRig(rig);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(Camera, BadRigsAreRefusedWithAMessage) {
  auto one = [](auto change) {
    std::vector<CameraSpec> rig = SmallRig();
    change(rig[2]);
    return rig;
  };
  EXPECT_NE(RefusalOf(one([](CameraSpec& c) { c.width = 0; })).find("must be positive"),
            std::string::npos);
  EXPECT_NE(RefusalOf(one([](CameraSpec& c) { c.height = -5; })).find("CAM_FRONT_RIGHT"),
            std::string::npos);
  EXPECT_NE(RefusalOf(one([](CameraSpec& c) { c.width = 100000; })).find("above the limit"),
            std::string::npos);
  EXPECT_NE(RefusalOf(one([](CameraSpec& c) { c.fov = 0.0; })).find("outside (0, 180)"),
            std::string::npos);
  EXPECT_NE(RefusalOf(one([](CameraSpec& c) { c.fov = 180.0; })).find("outside (0, 180)"),
            std::string::npos);
  EXPECT_NE(RefusalOf(one([](CameraSpec& c) { c.fov = std::nan(""); })).find("field of view"),
            std::string::npos);
  EXPECT_NE(RefusalOf(one([](CameraSpec& c) {
              c.yaw = std::numeric_limits<double>::infinity();
            })).find("not finite"),
            std::string::npos);
  std::vector<CameraSpec> nine = SmallRig();
  nine.insert(nine.end(), nine.begin(), nine.begin() + 3);
  EXPECT_NE(RefusalOf(nine).find("9 cameras requested, at most 8"), std::string::npos);
  EXPECT_NE(RefusalOf({}).find("no camera"), std::string::npos);
  EXPECT_EQ(RefusalOf(SmallRig()), "");
  EXPECT_EQ(RefusalOf(Bench2DriveCameraRig()), "");
  // The renderer refuses the same rigs before drawing anything.
  EXPECT_THROW(Renderer().SetRig(nine), InputError);
  EXPECT_THROW(Renderer().Render(EgoNorthbound(), one([](CameraSpec& c) { c.fov = 200.0; })),
               InputError);
}

TEST(Camera, WeatherTableMatchesBench2DrivesFile) {
  const std::filesystem::path file =
      std::filesystem::path(LOOPBENCH_SHARED_DATA) / "bench2drive" / "weather.xml";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is absent";
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  const std::string xml = text.str();
  const std::regex case_re(R"re(<case weather_id="(\d+)">\s*<weather([^>]*)/>)re");
  auto attribute = [](const std::string& attributes, const std::string& name) {
    const std::regex re(name + R"re(="([-0-9.]+)")re");
    std::smatch match;
    EXPECT_TRUE(std::regex_search(attributes, match, re)) << name;
    return std::stod(match[1]);
  };
  int cases = 0;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), case_re);
       it != std::sregex_iterator(); ++it) {
    ++cases;
    const int id = std::stoi((*it)[1]);
    const std::string attributes = (*it)[2];
    const auto weather = Bench2DriveWeather(id);
    ASSERT_TRUE(weather.has_value()) << id;
    EXPECT_EQ(weather->cloudiness, attribute(attributes, "cloudiness")) << id;
    EXPECT_EQ(weather->precipitation, attribute(attributes, "precipitation")) << id;
    EXPECT_EQ(weather->precipitation_deposits, attribute(attributes, "precipitation_deposits"));
    EXPECT_EQ(weather->wetness, attribute(attributes, "wetness")) << id;
    EXPECT_EQ(weather->wind_intensity, attribute(attributes, "wind_intensity")) << id;
    EXPECT_EQ(weather->sun_azimuth_angle, attribute(attributes, "sun_azimuth_angle")) << id;
    EXPECT_EQ(weather->sun_altitude_angle, attribute(attributes, "sun_altitude_angle")) << id;
    EXPECT_EQ(weather->fog_density, attribute(attributes, "fog_density")) << id;
  }
  EXPECT_EQ(cases, 23);
}

TEST(Camera, MosaicTilesSixCamerasAndTheBev) {
  std::vector<CameraSpec> rig = SmallRig();
  const std::vector<CameraImage> images = Renderer().Render(EgoNorthbound(), rig);
  const BgrImage bev{100, 100, std::vector<std::uint8_t>(100 * 100 * 3, 200)};
  const BgrImage mosaic = ComposeMosaic(images, bev, {}, {320, MosaicLayout{}.order});
  EXPECT_EQ(mosaic.width, 3 * 320 + 2 * 180);
  EXPECT_EQ(mosaic.height, 2 * 180);
  // CAM_FRONT is the middle top tile: its bottom-middle pixel is the road ahead.
  const std::size_t road =
      3 * (static_cast<std::size_t>(170) * static_cast<std::size_t>(mosaic.width) + 480);
  const std::size_t front = 4 * Index(images[0], 160, 170);
  EXPECT_NEAR(mosaic.bgr[road], images[0].bgra[front], 12);
  const std::filesystem::path video = std::filesystem::temp_directory_path() /
                                      ("loopbench_mosaic_" + std::to_string(getpid()) + ".avi");
  {
    VideoWriter writer(video, 20.0);
    writer.Write(mosaic);
    writer.Write(mosaic);
    EXPECT_EQ(writer.frames(), 2);
    EXPECT_THROW(writer.Write(bev), std::invalid_argument);
  }
  EXPECT_GT(std::filesystem::file_size(video), 1000u);
  std::filesystem::remove(video);
}

}  // namespace
}  // namespace loopbench::render
