// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "loopbench/common/camera.h"

namespace loopbench::render {

/// A BGR picture, row-major, height x width x 3 bytes (what BevRenderer and WritePng use).
struct BgrImage {
  int width{0};
  int height{0};
  std::vector<std::uint8_t> bgr;
};

/// What is written over a mosaic frame, top left.
struct FrameOverlay {
  double time{0.0};     ///< s of game time.
  double speed{0.0};    ///< m/s, shown in km/h.
  std::string command;  ///< e.g. "LANEFOLLOW".
  std::string planner;  ///< Shown when not empty.
  /// Infractions so far, newest last (e.g. "collision vehicle @ 12.3 s"); the last four show.
  std::vector<std::string> infractions;
  bool infraction_now{false};  ///< Draws a red frame around the picture.
};

/// How the six Bench2Drive cameras and the BEV are tiled.
struct MosaicLayout {
  int tile_width{480};  ///< pixels per camera tile; tiles keep each camera's aspect ratio.
  /// Top row left to right, then bottom row; cameras of other ids follow in a third row.
  std::vector<std::string> order{"CAM_FRONT_LEFT", "CAM_FRONT", "CAM_FRONT_RIGHT",
                                 "CAM_BACK_LEFT",  "CAM_BACK",  "CAM_BACK_RIGHT"};
};

/// Tiles camera images (3 per row, in layout order) with the BEV to their right, scaled to
/// the height of the camera rows, and writes the overlay. Cameras missing from `cameras` leave
/// a black tile. `bev` may be empty. Deterministic.
BgrImage ComposeMosaic(const std::vector<CameraImage>& cameras, const BgrImage& bev,
                       const FrameOverlay& overlay, const MosaicLayout& layout = {});

/// A camera's BGRA image as BGR.
BgrImage ToBgr(const CameraImage& camera);
/// A camera's semantic image in CARLA's CityScapes palette (the image must have semantics).
BgrImage SemanticToBgr(const CameraImage& camera);
/// A camera's depth as grey, log-scaled like CARLA's LogarithmicDepth (the image must have
/// depth): white near, black at 1000 m.
BgrImage DepthToBgr(const CameraImage& camera);

/// Writes a BGR image as a PNG. @throws std::runtime_error naming the file when it fails.
void WritePng(const std::filesystem::path& file, const BgrImage& image);

/// Whether an infraction of this Bench2Drive key deserves a still: collisions, red lights, stop
/// signs, off-road driving, route deviation, blocked, yield to emergency vehicles and timeouts;
/// not the periodic "min_speed_infractions" entries.
bool InfractionWantsStill(std::string_view key);

/// Writes an AVI, one frame per Write; every frame must have the size of the first. MPEG-4
/// Part 2 (XviD) through OpenCV's FFmpeg backend (about 20 kB per 1320x360 mosaic), or
/// Motion-JPEG with OpenCV's own encoder (several times that) where FFmpeg is missing.
class VideoWriter {
 public:
  /// @throws std::runtime_error naming the file when it cannot be opened.
  VideoWriter(const std::filesystem::path& file, double frames_per_second = 20.0);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// @throws std::invalid_argument when the size differs from the first frame's.
  void Write(const BgrImage& frame);
  /// Finishes the file (also done by the destructor).
  void Close();
  int frames() const { return frames_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int frames_{0};
};

}  // namespace loopbench::render
