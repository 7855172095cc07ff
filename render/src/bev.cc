// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/render/bev.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "opencv_headers.h"

namespace loopbench::render {
namespace {

// Vertices are passed to OpenCV in fixed point with this many fractional bits, so that shapes
// keep sub-pixel precision while drawing stays integer (and so deterministic).
constexpr int kShift = 3;
constexpr double kFixedScale = 1 << kShift;
// Pixel coordinates are clamped to this range before conversion, so far-away or huge
// coordinates cannot overflow OpenCV's ints; culling keeps such shapes from being drawn.
constexpr double kMaxPixel = 1.0e6;
// No anti-aliasing: every drawn pixel has exactly one palette colour.
constexpr int kLineType = cv::LINE_8;
// Real-world widths of the thin features, m.
constexpr double kStopLineWidth = 0.5;
constexpr double kHeadingTickBeyondFront = 1.0;
// The largest image side accepted, pixels.
constexpr int kMaxSide = 1 << 14;

cv::Scalar ToScalar(Bgr colour) { return cv::Scalar(colour.b, colour.g, colour.r); }

bool IsFinite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// Draws into one frame's image; world points go through the frame's projection.
class Canvas {
 public:
  Canvas(const BevRenderer& renderer, Vec2 centre, cv::Mat& image)
      : renderer_(renderer), centre_(centre), image_(image) {}

  Vec2 Pixel(Vec2 world) const { return renderer_.ToPixel(centre_, world); }

  cv::Point Fixed(Vec2 world) const {
    const Vec2 p = Pixel(world);
    const double x = std::clamp(p.x, -kMaxPixel, kMaxPixel);
    const double y = std::clamp(p.y, -kMaxPixel, kMaxPixel);
    return {static_cast<int>(std::lround(x * kFixedScale)),
            static_cast<int>(std::lround(y * kFixedScale))};
  }

  // True when the pixel bounding box of `points` (grown by `margin` pixels) meets the image.
  bool Visible(const std::vector<Vec2>& points, double margin) const {
    double min_x = kMaxPixel;
    double min_y = kMaxPixel;
    double max_x = -kMaxPixel;
    double max_y = -kMaxPixel;
    for (const Vec2& world : points) {
      if (!IsFinite(world)) return false;
      const Vec2 p = Pixel(world);
      min_x = std::min(min_x, p.x);
      min_y = std::min(min_y, p.y);
      max_x = std::max(max_x, p.x);
      max_y = std::max(max_y, p.y);
    }
    return !points.empty() && max_x >= -margin && max_y >= -margin &&
           min_x <= image_.cols + margin && min_y <= image_.rows + margin;
  }

  void FillPolygon(const std::vector<Vec2>& world, Bgr colour) {
    if (world.size() < 3 || !Visible(world, 1.0)) return;
    std::vector<cv::Point> points;
    points.reserve(world.size());
    for (const Vec2& p : world) points.push_back(Fixed(p));
    const cv::Point* data = points.data();
    const int count = static_cast<int>(points.size());
    cv::fillPoly(image_, &data, &count, 1, ToScalar(colour), kLineType, kShift);
  }

  void FillDisc(Vec2 world_centre, double radius_m, Bgr colour) {
    const double radius_px = radius_m / renderer_.params().metres_per_pixel;
    if (!std::isfinite(radius_px) || radius_px <= 0.0) return;
    if (!Visible({world_centre}, radius_px + 1.0)) return;
    const int radius = static_cast<int>(std::lround(std::min(radius_px, kMaxPixel) * kFixedScale));
    cv::circle(image_, Fixed(world_centre), radius, ToScalar(colour), cv::FILLED, kLineType,
               kShift);
  }

  // A thin open polyline; non-finite points break it into pieces.
  void Polyline(const std::vector<Vec2>& world, Bgr colour, int thickness) {
    std::vector<cv::Point> run;
    std::vector<Vec2> run_world;
    auto flush = [&]() {
      if (run.size() >= 2 && Visible(run_world, thickness + 1.0)) {
        cv::polylines(image_, run, false, ToScalar(colour), thickness, kLineType, kShift);
      }
      run.clear();
      run_world.clear();
    };
    for (const Vec2& p : world) {
      if (!IsFinite(p)) {
        flush();
        continue;
      }
      run.push_back(Fixed(p));
      run_world.push_back(p);
    }
    flush();
  }

  void Line(Vec2 a, Vec2 b, Bgr colour, int thickness) { Polyline({a, b}, colour, thickness); }

  // A strip of `width` m along `shape`: one quad per segment, discs at the inner joints so
  // bends have no gaps.
  void Strip(const std::vector<Vec2>& shape, double width, Bgr colour) {
    const double half = 0.5 * width;
    for (std::size_t k = 1; k < shape.size(); ++k) {
      const Vec2 a = shape[k - 1];
      const Vec2 b = shape[k];
      const double length = Distance(a, b);
      if (!(length > 1e-9)) continue;
      const Vec2 offset = LeftNormal((b - a) * (1.0 / length)) * half;
      FillPolygon({a + offset, b + offset, b - offset, a - offset}, colour);
    }
    for (std::size_t k = 1; k + 1 < shape.size(); ++k) FillDisc(shape[k], half, colour);
  }

  // A rectangle of `length` x `width` m centred on `pose`, long side along its heading.
  void Box(const Pose2& pose, double length, double width, Bgr colour) {
    const double hl = 0.5 * length;
    const double hw = 0.5 * width;
    FillPolygon({pose.ToWorld({hl, hw}), pose.ToWorld({-hl, hw}), pose.ToWorld({-hl, -hw}),
                 pose.ToWorld({hl, -hw})},
                colour);
  }

  int PixelsFor(double metres) const {
    const double px = metres / renderer_.params().metres_per_pixel;
    return static_cast<int>(std::clamp(std::lround(px), 1L, 64L));
  }

 private:
  const BevRenderer& renderer_;
  Vec2 centre_;
  cv::Mat& image_;
};

Bgr LaneColour(const routes::Lane& lane) {
  if (lane.crossing) return palette::kCrossing;
  if (lane.walking_area) return palette::kSidewalk;
  switch (lane.type) {
    case routes::LaneType::kDriving:
      return palette::kDrivingLane;
    case routes::LaneType::kSidewalk:
      return palette::kSidewalk;
    default:
      return palette::kOtherLane;
  }
}

// Painter's order: walking surfaces and minor lanes first, then roads, then junction lanes,
// then crossings on top of the road they cross.
int LaneLayer(const routes::Lane& lane) {
  if (lane.crossing) return 3;
  if (lane.type == routes::LaneType::kDriving) return lane.internal ? 2 : 1;
  return 0;
}

Bgr SignalColour(SignalState state) {
  switch (state) {
    case SignalState::kRed:
      return palette::kSignalRed;
    case SignalState::kYellow:
      return palette::kSignalYellow;
    case SignalState::kGreen:
      return palette::kSignalGreen;
    case SignalState::kOff:
      break;
  }
  return palette::kSignalOff;
}

Bgr ActorColour(ActorKind kind) {
  switch (kind) {
    case ActorKind::kVehicle:
      return palette::kVehicle;
    case ActorKind::kPedestrian:
      return palette::kPedestrian;
    case ActorKind::kStatic:
      return palette::kStatic;
  }
  return palette::kVehicle;
}

}  // namespace

BevRenderer::BevRenderer(const routes::RoadNetwork& network, const BevParams& params)
    : network_(&network), params_(params) {
  if (!(std::isfinite(params.metres_per_pixel) && params.metres_per_pixel > 0.0)) {
    throw std::invalid_argument("BevParams: metres_per_pixel must be positive, got " +
                                std::to_string(params.metres_per_pixel));
  }
  if (params.width <= 0 || params.height <= 0 || params.width > kMaxSide ||
      params.height > kMaxSide) {
    throw std::invalid_argument(
        "BevParams: width and height must be in [1, " + std::to_string(kMaxSide) + "], got " +
        std::to_string(params.width) + " x " + std::to_string(params.height));
  }
}

Vec2 BevRenderer::ToPixel(Vec2 centre, Vec2 world) const {
  const double scale = 1.0 / params_.metres_per_pixel;
  return {0.5 * params_.width + (world.x - centre.x) * scale,
          0.5 * params_.height - (world.y - centre.y) * scale};
}

std::vector<std::uint8_t> BevRenderer::Render(const BevFrame& frame) const {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(params_.width) *
                                  static_cast<std::size_t>(params_.height) * 3);
  cv::Mat image(params_.height, params_.width, CV_8UC3, bytes.data());
  image.setTo(ToScalar(palette::kBackground));
  Canvas canvas(*this, frame.centre, image);

  // The map.
  const std::vector<routes::Lane>& lanes = network_->lanes();
  for (int layer = 0; layer <= 3; ++layer) {
    for (const routes::Lane& lane : lanes) {
      if (LaneLayer(lane) != layer) continue;
      if (lane.walking_area) {
        canvas.FillPolygon(lane.shape, LaneColour(lane));
      } else {
        canvas.Strip(lane.shape, lane.width, LaneColour(lane));
      }
    }
  }
  for (const routes::Lane& lane : lanes) {
    if (lane.type == routes::LaneType::kDriving && !lane.internal) {
      canvas.Polyline(lane.shape, palette::kCentreLine, 1);
    }
  }

  // Stop lines, by signal state.
  const int stop_line_px = canvas.PixelsFor(kStopLineWidth);
  for (std::size_t i = 0; i < frame.stop_lines.size(); ++i) {
    const SignalState state = i < frame.signals.size() ? frame.signals[i] : SignalState::kOff;
    canvas.Line(frame.stop_lines[i].left, frame.stop_lines[i].right, SignalColour(state),
                stop_line_px);
  }

  // Route and trail.
  if (frame.route != nullptr) {
    std::vector<Vec2> route;
    route.reserve(frame.route->points.size());
    for (const RoutePoint& point : frame.route->points) route.push_back(point.pose.position);
    canvas.Polyline(route, palette::kRoute, 1);
  }
  canvas.Polyline(frame.ego_trail, palette::kEgoTrail, 1);

  // Actors, then the ego on top.
  for (const ActorView& actor : frame.actors) {
    canvas.Box(actor.pose, actor.length, actor.width, ActorColour(actor.kind));
  }
  const Pose2& ego = frame.ego.pose;
  canvas.Box(ego, frame.ego.length, frame.ego.width, palette::kEgo);
  canvas.Line(ego.position, ego.ToWorld({0.5 * frame.ego.length + kHeadingTickBeyondFront, 0.0}),
              palette::kEgoHeading, 1);
  return bytes;
}

void WritePng(const std::filesystem::path& file, const std::vector<std::uint8_t>& bgr, int width,
              int height) {
  if (width <= 0 || height <= 0 ||
      bgr.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3) {
    throw std::invalid_argument("WritePng " + file.string() + ": " + std::to_string(bgr.size()) +
                                " bytes is not " + std::to_string(width) + " x " +
                                std::to_string(height) + " x 3");
  }
  // imwrite only reads the pixels; the header needs a non-const pointer.
  const cv::Mat image(height, width, CV_8UC3, const_cast<std::uint8_t*>(bgr.data()));
  bool written = false;
  std::string reason = "the PNG encoder failed (missing folder or no permission?)";
  try {
    written = cv::imwrite(file.string(), image);
  } catch (const cv::Exception& error) {
    reason = error.what();
  }
  if (!written) throw std::runtime_error("cannot write PNG " + file.string() + ": " + reason);
}

}  // namespace loopbench::render
