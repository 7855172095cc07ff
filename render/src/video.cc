// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/render/video.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <stdexcept>

#include "loopbench/render/bev.h"
#include "loopbench/render/camera_renderer.h"

#include "opencv_headers.h"

namespace loopbench::render {
namespace {

cv::Mat Wrap(const BgrImage& image) {
  // OpenCV only reads through this header; its constructor wants a non-const pointer.
  return cv::Mat(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.bgr.data()));
}

BgrImage FromMat(const cv::Mat& mat) {
  BgrImage image{mat.cols, mat.rows, {}};
  image.bgr.assign(mat.data, mat.data + mat.total() * 3);
  return image;
}

void Text(cv::Mat& canvas, const std::string& text, int x, int y, double scale,
          const cv::Scalar& colour) {
  // A dark outline keeps the text readable on sky and on road.
  cv::putText(canvas, text, {x, y}, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), 4,
              cv::LINE_8);
  cv::putText(canvas, text, {x, y}, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_8);
}

}  // namespace

BgrImage ToBgr(const CameraImage& camera) {
  if (camera.bgra.size() !=
      static_cast<std::size_t>(camera.width) * static_cast<std::size_t>(camera.height) * 4) {
    throw std::invalid_argument("ToBgr: camera '" + camera.id + "' has no BGRA image");
  }
  BgrImage image{camera.width, camera.height, {}};
  image.bgr.resize(camera.bgra.size() / 4 * 3);
  for (std::size_t i = 0, j = 0; i < camera.bgra.size(); i += 4, j += 3) {
    image.bgr[j] = camera.bgra[i];
    image.bgr[j + 1] = camera.bgra[i + 1];
    image.bgr[j + 2] = camera.bgra[i + 2];
  }
  return image;
}

BgrImage SemanticToBgr(const CameraImage& camera) {
  if (camera.semantic.empty()) {
    throw std::invalid_argument("SemanticToBgr: camera '" + camera.id + "' has no semantics");
  }
  BgrImage image{camera.width, camera.height,
                 std::vector<std::uint8_t>(camera.semantic.size() * 3)};
  for (std::size_t i = 0; i < camera.semantic.size(); ++i) {
    const std::uint32_t rgb = SemanticPaletteRgb(camera.semantic[i]);
    image.bgr[3 * i] = static_cast<std::uint8_t>(rgb & 0xFF);
    image.bgr[3 * i + 1] = static_cast<std::uint8_t>((rgb >> 8) & 0xFF);
    image.bgr[3 * i + 2] = static_cast<std::uint8_t>((rgb >> 16) & 0xFF);
  }
  return image;
}

BgrImage DepthToBgr(const CameraImage& camera) {
  if (camera.depth.empty()) {
    throw std::invalid_argument("DepthToBgr: camera '" + camera.id + "' has no depth");
  }
  BgrImage image{camera.width, camera.height, std::vector<std::uint8_t>(camera.depth.size() * 3)};
  for (std::size_t i = 0; i < camera.depth.size(); ++i) {
    // CARLA's logarithmic depth: 1 + log(d / 1000) / 5.70378, clamped to [0, 1].
    const double d = std::max(static_cast<double>(camera.depth[i]), 0.01);
    const double v = std::clamp(1.0 + std::log(d / 1000.0) / 5.70378, 0.0, 1.0);
    const auto grey = static_cast<std::uint8_t>(std::lround(255.0 * v));
    image.bgr[3 * i] = image.bgr[3 * i + 1] = image.bgr[3 * i + 2] = grey;
  }
  return image;
}

BgrImage ComposeMosaic(const std::vector<CameraImage>& cameras, const BgrImage& bev,
                       const FrameOverlay& overlay, const MosaicLayout& layout) {
  std::vector<const CameraImage*> placed(layout.order.size(), nullptr);
  std::vector<const CameraImage*> extra;
  for (const CameraImage& camera : cameras) {
    const auto it = std::find(layout.order.begin(), layout.order.end(), camera.id);
    if (it != layout.order.end()) {
      placed[static_cast<std::size_t>(it - layout.order.begin())] = &camera;
    } else {
      extra.push_back(&camera);
    }
  }
  placed.insert(placed.end(), extra.begin(), extra.end());
  // Tile height from the first camera's aspect ratio (Bench2Drive's are all 16:9).
  double aspect = 9.0 / 16.0;
  for (const CameraImage* camera : placed) {
    if (camera != nullptr && camera->width > 0) {
      aspect = static_cast<double>(camera->height) / camera->width;
      break;
    }
  }
  const int tile_w = std::max(layout.tile_width, 16);
  const int tile_h = static_cast<int>(std::lround(tile_w * aspect));
  const int rows = static_cast<int>((placed.size() + 2) / 3);
  const int cameras_h = std::max(rows, 1) * tile_h;
  const int bev_side = bev.bgr.empty() ? 0 : cameras_h;
  cv::Mat canvas(cameras_h, 3 * tile_w + bev_side, CV_8UC3, cv::Scalar(0, 0, 0));
  for (std::size_t i = 0; i < placed.size(); ++i) {
    if (placed[i] == nullptr || placed[i]->bgra.empty()) continue;
    const CameraImage& camera = *placed[i];
    const cv::Mat bgra(camera.height, camera.width, CV_8UC4,
                       const_cast<std::uint8_t*>(camera.bgra.data()));
    cv::Mat bgr;
    cv::cvtColor(bgra, bgr, cv::COLOR_BGRA2BGR);
    const cv::Rect cell(static_cast<int>(i % 3) * tile_w, static_cast<int>(i / 3) * tile_h, tile_w,
                        tile_h);
    cv::resize(bgr, canvas(cell), cell.size(), 0.0, 0.0, cv::INTER_AREA);
    Text(canvas, camera.id, cell.x + 6, cell.y + cell.height - 8, 0.45, cv::Scalar(230, 230, 230));
  }
  if (bev_side > 0) {
    const cv::Rect cell(3 * tile_w, 0, bev_side, bev_side);
    cv::resize(Wrap(bev), canvas(cell), cell.size(), 0.0, 0.0, cv::INTER_AREA);
  }
  char line[128];
  std::snprintf(line, sizeof(line), "t %.2f s   %.1f km/h   %s", overlay.time, overlay.speed * 3.6,
                overlay.command.c_str());
  Text(canvas, line, 10, 26, 0.7, cv::Scalar(255, 255, 255));
  int y = 52;
  if (!overlay.planner.empty()) {
    Text(canvas, overlay.planner, 10, y, 0.55, cv::Scalar(220, 220, 220));
    y += 24;
  }
  const std::size_t shown = std::min<std::size_t>(overlay.infractions.size(), 4);
  for (std::size_t i = overlay.infractions.size() - shown; i < overlay.infractions.size(); ++i) {
    Text(canvas, overlay.infractions[i], 10, y, 0.55, cv::Scalar(60, 60, 255));
    y += 22;
  }
  if (overlay.infraction_now) {
    cv::rectangle(canvas, {0, 0}, {canvas.cols - 1, canvas.rows - 1}, cv::Scalar(0, 0, 255), 6);
  }
  return FromMat(canvas);
}

bool InfractionWantsStill(std::string_view key) {
  static constexpr std::string_view kKeys[] = {
      "collisions_layout", "collisions_pedestrian", "collisions_vehicle",
      "red_light",         "stop_infraction",       "outside_route_lanes",
      "route_dev",         "vehicle_blocked",       "yield_emergency_vehicle_infractions",
      "scenario_timeouts", "route_timeout"};
  return std::find(std::begin(kKeys), std::end(kKeys), key) != std::end(kKeys);
}

void WritePng(const std::filesystem::path& file, const BgrImage& image) {
  WritePng(file, image.bgr, image.width, image.height);
}

struct VideoWriter::Impl {
  std::filesystem::path file;
  double fps{20.0};
  cv::VideoWriter writer;
  int width{0};
  int height{0};
};

VideoWriter::VideoWriter(const std::filesystem::path& file, double frames_per_second)
    : impl_(std::make_unique<Impl>()) {
  impl_->file = file;
  impl_->fps = frames_per_second;
  if (!(frames_per_second > 0.0)) {
    throw std::invalid_argument("VideoWriter " + file.string() + ": frame rate must be positive");
  }
}

VideoWriter::~VideoWriter() { Close(); }

void VideoWriter::Write(const BgrImage& frame) {
  if (frame.bgr.size() !=
          static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height) * 3 ||
      frame.width <= 0) {
    throw std::invalid_argument("VideoWriter " + impl_->file.string() + ": malformed frame");
  }
  if (!impl_->writer.isOpened()) {
    if (frames_ > 0) throw std::runtime_error("VideoWriter " + impl_->file.string() + ": closed");
    impl_->width = frame.width;
    impl_->height = frame.height;
    // MPEG-4 Part 2 (XviD) in AVI through OpenCV's FFmpeg backend: about a seventh of the
    // Motion-JPEG size and faster to encode; Motion-JPEG (OpenCV's own encoder) without FFmpeg.
    const cv::Size size(frame.width, frame.height);
    bool opened = impl_->writer.open(impl_->file.string(), cv::CAP_FFMPEG,
                                     cv::VideoWriter::fourcc('X', 'V', 'I', 'D'), impl_->fps, size);
    if (!opened) {
      opened = impl_->writer.open(impl_->file.string(), cv::CAP_OPENCV_MJPEG,
                                  cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), impl_->fps, size);
    }
    if (!opened) {
      throw std::runtime_error("cannot write video " + impl_->file.string() +
                               " (missing folder or no permission?)");
    }
  }
  if (frame.width != impl_->width || frame.height != impl_->height) {
    throw std::invalid_argument("VideoWriter " + impl_->file.string() + ": frame is " +
                                std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                                ", the video is " + std::to_string(impl_->width) + "x" +
                                std::to_string(impl_->height));
  }
  impl_->writer.write(Wrap(frame));
  ++frames_;
}

void VideoWriter::Close() {
  if (impl_ != nullptr && impl_->writer.isOpened()) impl_->writer.release();
}

}  // namespace loopbench::render
