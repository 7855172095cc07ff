// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "loopbench/common/route.h"
#include "loopbench/common/vec2.h"
#include "loopbench/common/world_view.h"
#include "loopbench/routes/road_network.h"

namespace loopbench::render {

/// Size and scale of a bird's-eye view. The view is centred on a given world point, north up:
/// image x (columns) grows to the east, image y (rows) grows to the south.
struct BevParams {
  double metres_per_pixel{0.25};  ///< m per pixel, > 0.
  int width{800};                 ///< pixels, > 0.
  int height{800};                ///< pixels, > 0.
};

/// What one bird's-eye frame shows, in the world frame (metres, radians).
struct BevFrame {
  Vec2 centre;                       ///< World point drawn at pixel (width / 2, height / 2).
  EgoState ego;                      ///< Drawn as a green rectangle with a heading tick.
  std::vector<ActorView> actors;     ///< Vehicles orange, pedestrians magenta, static yellow.
  std::vector<StopLine> stop_lines;  ///< Coloured by the matching entry of `signals`.
  /// signals[i] is the state of stop_lines[i]; missing entries count as SignalState::kOff.
  std::vector<SignalState> signals;
  const DenseRoute* route{nullptr};  ///< Drawn as a thin blue polyline when not null.
  std::vector<Vec2> ego_trail;       ///< Past ego positions, drawn as a thin cyan polyline.
};

/// A colour as the renderer writes it: one byte each of blue, green, red.
struct Bgr {
  std::uint8_t b{0};
  std::uint8_t g{0};
  std::uint8_t r{0};
  constexpr bool operator==(const Bgr&) const = default;
};

/// The exact colours the renderer draws with (no anti-aliasing, so every drawn pixel has one
/// of these values).
namespace palette {
inline constexpr Bgr kBackground{40, 40, 40};
inline constexpr Bgr kDrivingLane{100, 100, 100};  ///< Driving lanes, junction-internal too.
inline constexpr Bgr kSidewalk{150, 150, 150};     ///< Sidewalks and walking areas.
inline constexpr Bgr kCrossing{185, 185, 185};     ///< Pedestrian crossings.
inline constexpr Bgr kOtherLane{75, 75, 75};       ///< Bike, parking, shoulder and other lanes.
inline constexpr Bgr kCentreLine{130, 130, 130};   ///< Driving-lane centre lines.
inline constexpr Bgr kRoute{255, 90, 20};          ///< Blue.
inline constexpr Bgr kEgoTrail{255, 255, 0};       ///< Cyan.
inline constexpr Bgr kSignalRed{0, 0, 255};
inline constexpr Bgr kSignalYellow{0, 255, 255};
inline constexpr Bgr kSignalGreen{0, 255, 0};
inline constexpr Bgr kSignalOff{220, 220, 220};
inline constexpr Bgr kVehicle{0, 140, 255};       ///< Orange.
inline constexpr Bgr kPedestrian{255, 0, 255};    ///< Magenta.
inline constexpr Bgr kStatic{40, 210, 230};       ///< Yellow.
inline constexpr Bgr kEgo{60, 200, 40};           ///< Green.
inline constexpr Bgr kEgoHeading{255, 255, 255};  ///< The ego's heading tick.
}  // namespace palette

/// Draws top-down, north-up images of a road network with the ego, actors, stop lines, route
/// and ego trail. Deterministic: the same frame always gives the same bytes.
class BevRenderer {
 public:
  /// Keeps a reference to `network`, which must outlive the renderer.
  /// @throws std::invalid_argument when the params are not positive.
  explicit BevRenderer(const routes::RoadNetwork& network, const BevParams& params = {});

  /// BGR, row-major, height x width x 3 bytes.
  std::vector<std::uint8_t> Render(const BevFrame& frame) const;

  /// Image width in pixels.
  int width() const { return params_.width; }
  /// Image height in pixels.
  int height() const { return params_.height; }
  const BevParams& params() const { return params_; }

  /// Where a world point falls in the image of a frame centred on `centre`, in pixels
  /// (column, row; pixel centres at integers, not rounded, may lie outside the image).
  Vec2 ToPixel(Vec2 centre, Vec2 world) const;

 private:
  const routes::RoadNetwork* network_;
  BevParams params_;
};

/// Writes a BGR, row-major, height x width x 3 image as a PNG.
/// @throws std::invalid_argument when the buffer's size does not match width x height x 3.
/// @throws std::runtime_error naming the file when it cannot be written.
void WritePng(const std::filesystem::path& file, const std::vector<std::uint8_t>& bgr, int width,
              int height);

}  // namespace loopbench::render
