// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/render/camera_renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "loopbench/common/error.h"

#include "camera_view.h"
#include "gl_headers.h"
#include "gl_program.h"
#include "scene_geometry.h"

namespace loopbench::render {
namespace {

using detail::CameraView;
using detail::InView;
using detail::kNearPlane;
using detail::Mat4;

// True when the eye is behind the plane that all of the range's triangles lie in and face out
// of (by more than a centimetre, for the panes' rounding), so that back-face culling would
// drop every one of them after their vertices were shaded.
bool FacesAway(const CameraView& view, const detail::DrawRange& range) {
  const std::array<float, 4>& f = range.facing;
  constexpr double kMargin = 0.01;  // m
  return (f[0] != 0.0f || f[1] != 0.0f || f[2] != 0.0f) &&
         f[0] * view.eye.x + f[1] * view.eye.y + f[2] * view.eye.z < f[3] - kMargin;
}

// Squared distance from the eye to the nearest point of the box, m^2.
double NearestDistance2(const CameraView& view, const detail::Bounds& b) {
  const double dx = std::max({b.min[0] - view.eye.x, 0.0, view.eye.x - b.max[0]});
  const double dy = std::max({b.min[1] - view.eye.y, 0.0, view.eye.y - b.max[1]});
  const double dz = std::max({b.min[2] - view.eye.z, 0.0, view.eye.z - b.max[2]});
  return dx * dx + dy * dy + dz * dz;
}

double CentreDistance2(const CameraView& view, const detail::Bounds& b) {
  const double dx = 0.5 * (b.min[0] + b.max[0]) - view.eye.x;
  const double dy = 0.5 * (b.min[1] + b.max[1]) - view.eye.y;
  return dx * dx + dy * dy;
}

// A coarse, conservative depth map of the buildings one camera sees: each cell holds the
// farthest depth of a building face that covers the whole cell (or +inf). A box whose every
// cell it touches lies behind such faces is hidden and need not be drawn. Conservative: cells
// count only when fully inside a face's projection, faces count at their farthest corner, and
// boxes at their nearest, so nothing visible is culled.
class OcclusionMap {
 public:
  static constexpr int kColumns = 96;
  static constexpr int kRows = 54;
  static constexpr double kOccluderRange = 160.0;  // m; farther buildings hide little.

  void Build(const CameraView& view, const std::vector<detail::Occluder>& occluders) {
    depth_.fill(std::numeric_limits<float>::infinity());
    any_ = false;
    Add(view, occluders);
  }

  // Adds more occluders to the map Build made.
  void Add(const CameraView& view, const std::vector<detail::Occluder>& occluders) {
    const double range2 = kOccluderRange * kOccluderRange;
    for (const detail::Occluder& o : occluders) {
      const double cx =
          0.25 * (o.corners[0][0] + o.corners[1][0] + o.corners[2][0] + o.corners[3][0]);
      const double cy =
          0.25 * (o.corners[0][1] + o.corners[1][1] + o.corners[2][1] + o.corners[3][1]);
      const double dx = cx - view.eye.x, dy = cy - view.eye.y;
      if (dx * dx + dy * dy > range2) continue;
      // Corners run counter-clockwise: an eye inside the footprint sees the walls from within,
      // which the renderer culls, so they hide nothing.
      bool inside = true;
      for (std::size_t k = 0; k < 4 && inside; ++k) {
        const auto& a = o.corners[k];
        const auto& b = o.corners[(k + 1) % 4];
        inside = (view.eye.x - a[0]) * (b[1] - a[1]) - (view.eye.y - a[1]) * (b[0] - a[0]) <= 0.0;
      }
      if (inside) continue;
      // The box's eight corners in clip space, each projected once (not once per wall).
      std::array<Homogeneous, 8> box{};
      for (std::size_t k = 0; k < 4; ++k) {
        box[k] = ToClip(view, o.corners[k][0], o.corners[k][1], o.base);
        box[k + 4] = ToClip(view, o.corners[k][0], o.corners[k][1], o.height);
      }
      // A box wholly beyond one side of the frustum covers no cell (every point of its walls,
      // cut at the near plane or not, lies beyond that side too): most boxes in range are
      // outside a camera's field of view.
      if (OutsideFrustum(box)) continue;
      // Boxes have no bottom face: from below one, a back wall is seen from inside, culled,
      // through the open bottom, so it hides nothing; only the walls facing the eye count.
      const bool below = view.eye.z < o.base;
      for (std::size_t k = 0; k < 4; ++k) {
        const std::size_t k1 = (k + 1) % 4;
        if (below) {
          const auto& a = o.corners[k];
          const auto& b = o.corners[k1];
          if ((view.eye.x - a[0]) * (b[1] - a[1]) - (view.eye.y - a[1]) * (b[0] - a[0]) <= 0.0) {
            continue;
          }
        }
        // The wall cut at the near plane (a wall beside the camera reaching behind it hides
        // the most), then projected.
        const std::array<Homogeneous, 4> wall{box[k], box[k1], box[k1 + 4], box[k + 4]};
        std::array<Clip, 8> q{};
        std::size_t n = 0;
        for (std::size_t i = 0; i < 4; ++i) {
          const Homogeneous& p = wall[i];
          const Homogeneous& r = wall[(i + 1) % 4];
          const bool p_in = p.w > kMinW, r_in = r.w > kMinW;
          if (p_in) q[n++] = {p.x / p.w, p.y / p.w, p.w};
          if (p_in != r_in) {
            const double t = (kMinW - p.w) / (r.w - p.w);
            const double x = p.x + t * (r.x - p.x), y = p.y + t * (r.y - p.y);
            q[n++] = {x / kMinW, y / kMinW, kMinW};
          }
        }
        if (n < 3) continue;
        float far = 0.0f;
        std::array<Point, kMaxCorners> corners{};
        for (std::size_t i = 0; i < n; ++i) {
          far = std::max(far, static_cast<float>(q[i].w));
          corners[i] = {ToColumn(q[i].x), ToRow(q[i].y)};
        }
        Polygon(corners, n, far);
      }
    }
  }

  // True when every cell the box's projection touches is covered by a nearer face.
  bool Hidden(const CameraView& view, const detail::Bounds& b) const {
    if (!any_) return false;
    double x0 = 1e30, x1 = -1e30, y0 = 1e30, y1 = -1e30, near = 1e30;
    for (int k = 0; k < 8; ++k) {
      const Clip c =
          Project(view, (k & 1) != 0 ? b.max[0] : b.min[0], (k & 2) != 0 ? b.max[1] : b.min[1],
                  (k & 4) != 0 ? b.max[2] : b.min[2]);
      if (c.w <= kNearPlane) return false;
      x0 = std::min(x0, c.x);
      x1 = std::max(x1, c.x);
      y0 = std::min(y0, c.y);
      y1 = std::max(y1, c.y);
      near = std::min(near, c.w);
    }
    x0 = ToColumn(x0);
    x1 = ToColumn(x1);
    y0 = ToRow(y0);
    y1 = ToRow(y1);
    // Off screen: the frustum test decides.
    if (x1 < 0.0 || y1 < 0.0 || x0 >= kColumns || y0 >= kRows) return false;
    const int i0 = Floor(x0, kColumns), i1 = Floor(x1, kColumns);
    const int j0 = Floor(y0, kRows), j1 = Floor(y1, kRows);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        if (!(depth_[static_cast<std::size_t>(j * kColumns + i)] < near)) return false;
      }
    }
    return true;
  }

 private:
  struct Clip {
    double x, y, w;  // normalised device x, y; w = depth along the camera axis (m)
  };
  struct Homogeneous {
    double x, y, w;  // clip coordinates (no z: depth is w)
  };
  // Walls are cut a little in front of the near plane, where their projection stays finite.
  static constexpr double kMinW = 2.0 * kNearPlane;
  static Homogeneous ToClip(const CameraView& view, double x, double y, double z) {
    const Mat4& m = view.view_projection;
    return {m[0] * x + m[1] * y + m[2] * z + m[3], m[4] * x + m[5] * y + m[6] * z + m[7],
            m[12] * x + m[13] * y + m[14] * z + m[15]};
  }
  // True when all the points lie beyond one of the frustum's four sides or behind the plane
  // where walls are cut (clip-space tests, linear in the points, so they hold for every point
  // between them too).
  static bool OutsideFrustum(const std::array<Homogeneous, 8>& points) {
    bool left = true, right = true, below = true, above = true, behind = true;
    for (const Homogeneous& p : points) {
      left = left && p.x < -p.w;
      right = right && p.x > p.w;
      below = below && p.y < -p.w;
      above = above && p.y > p.w;
      behind = behind && p.w <= kMinW;
    }
    return left || right || below || above || behind;
  }
  static Clip Project(const CameraView& view, double x, double y, double z) {
    const Mat4& m = view.view_projection;
    const double cx = m[0] * x + m[1] * y + m[2] * z + m[3];
    const double cy = m[4] * x + m[5] * y + m[6] * z + m[7];
    const double cw = m[12] * x + m[13] * y + m[14] * z + m[15];
    if (cw <= kNearPlane) return {0.0, 0.0, cw};
    return {cx / cw, cy / cw, cw};
  }
  static double ToColumn(double x) { return 0.5 * (x + 1.0) * kColumns; }
  static double ToRow(double y) { return 0.5 * (y + 1.0) * kRows; }
  // floor(v) or ceil(v) as a cell index, within [0, cells - 1] (casting stays defined for any
  // camera, however far off the grid a corner projects).
  static int Floor(double v, int cells) {
    return static_cast<int>(std::floor(std::clamp(v, 0.0, cells - 1.0)));
  }
  static int Ceil(double v, int cells) {
    return static_cast<int>(std::ceil(std::clamp(v, 0.0, cells - 1.0)));
  }

  struct Point {
    double x, y;  // grid units: columns, rows
  };
  static constexpr std::size_t kMaxCorners = 8;

  // Marks the cells lying wholly inside the convex polygon (corners in grid units, in order
  // either way round) with `far` if nearer. A whole polygon rather than a fan of triangles:
  // cells across a fan's inner edges count too.
  void Polygon(const std::array<Point, kMaxCorners>& p, std::size_t n, float far) {
    double area = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const Point& a = p[k];
      const Point& b = p[(k + 1) % n];
      area += a.x * b.y - b.x * a.y;
    }
    if (std::abs(area) < 1e-9) return;
    const double s = area > 0.0 ? 1.0 : -1.0;
    auto inside = [&](double px, double py) {
      for (std::size_t k = 0; k < n; ++k) {
        const Point& a = p[k];
        const Point& b = p[(k + 1) % n];
        if (!(s * ((b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x)) >= 0.0)) return false;
      }
      return true;
    };
    double x_min = p[0].x, x_max = p[0].x, y_min = p[0].y, y_max = p[0].y;
    for (std::size_t k = 1; k < n; ++k) {
      x_min = std::min(x_min, p[k].x);
      x_max = std::max(x_max, p[k].x);
      y_min = std::min(y_min, p[k].y);
      y_max = std::max(y_max, p[k].y);
    }
    const int i0 = Floor(x_min, kColumns);
    const int i1 = Ceil(x_max, kColumns);
    const int j0 = Floor(y_min, kRows);
    const int j1 = Ceil(y_max, kRows);
    // The grid points inside a convex polygon form one run per grid row. Each row's run is
    // found from where the row crosses the edges and then settled with the exact test above
    // at its two ends only, so a large face costs its rows, not its cells (the same cells as
    // testing every point: compared map for map on the tests' and the benchmarks' views).
    for (int j = j0; j <= j1 + 1; ++j) {
      const double py = j;
      double lo = i0, hi = i1 + 1;
      bool empty = false;
      for (std::size_t k = 0; k < n; ++k) {
        const Point& a = p[k];
        const Point& b = p[(k + 1) % n];
        const double c = s * ((b.x - a.x) * (py - a.y));
        const double d = s * (b.y - a.y);
        if (d == 0.0) {
          empty = empty || c < 0.0;
        } else if (d > 0.0) {
          hi = std::min(hi, a.x + c / d);
        } else {
          lo = std::max(lo, a.x + c / d);
        }
      }
      int first = 1, last = 0;  // an empty run
      if (!empty && lo <= hi + 2.0) {
        first = static_cast<int>(std::ceil(std::clamp(lo, i0 - 1.0, i1 + 2.0)));
        last = static_cast<int>(std::floor(std::clamp(hi, i0 - 1.0, i1 + 2.0)));
        first = std::clamp(first, i0, i1 + 1);
        last = std::clamp(last, i0, i1 + 1);
        while (first > i0 && inside(first - 1, py)) --first;
        const int stop = std::min(std::max(last, first) + 2, i1 + 1);
        while (first <= stop && !inside(first, py)) ++first;
        if (first > stop) {
          first = 1;
          last = 0;
        } else {
          last = std::max(last, first);
          while (last < i1 + 1 && inside(last + 1, py)) ++last;
          while (last > first && !inside(last, py)) --last;
        }
      }
      run_first_[static_cast<std::size_t>(j - j0)] = first;
      run_last_[static_cast<std::size_t>(j - j0)] = last;
    }
    // A cell is covered when its four corners are inside: its two columns in both runs.
    for (int j = j0; j <= j1; ++j) {
      const auto r = static_cast<std::size_t>(j - j0);
      const int from = std::max(run_first_[r], run_first_[r + 1]);
      const int to = std::min(run_last_[r], run_last_[r + 1]);
      for (int i = from; i < to; ++i) {
        float& cell = depth_[static_cast<std::size_t>(j * kColumns + i)];
        cell = std::min(cell, far);
        any_ = true;
      }
    }
  }

  std::array<float, kColumns * kRows> depth_{};
  std::array<int, kRows + 1> run_first_{};  // Triangle's scratch: each grid row's run
  std::array<int, kRows + 1> run_last_{};
  bool any_{false};
};

// Both shaders are compiled twice: with WITH_SEMANTIC 1 for cameras that ask for semantics
// (the id in alpha), with 0 for colour-only ones, whose fragments then carry one varying less
// (10 % of a frame at 800x450: llvmpipe pays per pixel for every varying).
constexpr const char* kVertexShader = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_colour;
layout(location = 3) in float a_semantic;
uniform mat4 u_view_projection;
uniform vec3 u_eye;
uniform vec3 u_sun_direction;
uniform vec3 u_sun_colour;
uniform vec3 u_ambient;
uniform vec3 u_fog_colour;
uniform vec3 u_sky_reflection;
uniform float u_fog_density;
uniform float u_night;
uniform float u_wetness;
out vec3 v_colour;
#if WITH_SEMANTIC
flat out float v_semantic;
#endif
void main() {
  vec4 clip = u_view_projection * vec4(a_position, 1.0);
  float shading = a_colour.a;
  if (shading > 0.9) clip.z = clip.w;  // the sky sits on the far plane
  gl_Position = clip;
#if WITH_SEMANTIC
  v_semantic = a_semantic;
#endif
  vec3 albedo = a_colour.rgb;
  if (shading > 0.9) { v_colour = albedo; return; }
  vec3 to_eye = u_eye - a_position;
  float d = length(to_eye);
  if (shading > 0.1 && shading < 0.15) {  // light thrown on the ground, added at night
    v_colour = albedo * (u_night * exp(-u_fog_density * d));
    return;
  }
  vec3 c;
  if (shading > 0.2 && shading < 0.3) {
    c = albedo;
  } else {
    float diffuse = max(dot(a_normal, u_sun_direction), 0.0);
    c = albedo * (u_ambient + u_sun_colour * diffuse);
    if (shading > 0.4 && shading < 0.6) c = mix(c, albedo, u_night);
    if (shading > 0.7) c = mix(c, vec3(0.95, 0.78, 0.45), u_night);
  }
  if (a_semantic == 1.0 || a_semantic == 24.0) {
    // Wet roads: darker, and they reflect the sky at grazing angles.
    float grazing = 1.0 - clamp(to_eye.z / max(d, 0.001), 0.0, 1.0);
    float fresnel = grazing * grazing * grazing * grazing;
    c = mix(c * (1.0 - 0.45 * u_wetness), u_sky_reflection, 0.6 * u_wetness * fresnel);
  }
  v_colour = mix(c, u_fog_colour, 1.0 - exp(-u_fog_density * d));
}
)";

constexpr const char* kFragmentShader = R"(
in vec3 v_colour;
#if WITH_SEMANTIC
flat in float v_semantic;
#endif
out vec4 frag;
// Written as B, G, R into the RGBA8 buffer, so that reading it back as GL_RGBA (Mesa's memcpy
// path) gives CARLA's BGRA bytes. Alpha carries the semantic id when semantics are asked for
// (split off after read-back: no second pass), else 1.
void main() {
#if WITH_SEMANTIC
  frag = vec4(v_colour.bgr, v_semantic / 255.0);
#else
  frag = vec4(v_colour.bgr, 1.0);
#endif
}
)";

[[noreturn]] void GlFailure(const std::string& what) {
  throw std::runtime_error("camera renderer (OSMesa/llvmpipe): " + what);
}

}  // namespace

struct CameraRenderer::Impl {
  CameraRendererOptions options;
  std::vector<CameraSpec> rig;
  OSMesaContext context{nullptr};
  std::vector<std::uint8_t> default_buffer = std::vector<std::uint8_t>(4 * 16 * 16);
  struct Uniforms {
    GLint view_projection, eye, sun_direction, sun_colour, ambient, fog_colour, sky_reflection,
        fog_density, night, wetness;
  };
  struct Program {
    GLuint id{0};
    Uniforms u{};
  };
  Program colour_program, semantic_program;
  detail::VertexBuffer static_buffer, dynamic_buffer;
  detail::VertexBuffer flat_buffer;  ///< RenderFlatLayer's quad, made on first use.
  // One framebuffer per image size in use: a viewport that fills its framebuffer is cleared by
  // llvmpipe's fast tile clear, a smaller one by drawing a quad.
  struct Target {
    int width{0}, height{0};
    GLuint framebuffer{0}, colour{0}, depth{0};
  };
  std::vector<Target> targets;
  detail::StaticScene scene;
  detail::DynamicScene dynamic;
  std::vector<detail::Vertex> sky;
  std::vector<detail::DrawRange> sky_patches;  ///< Of `sky`: each dome quad, then the sun.
  std::vector<float> depth_scratch;
  OcclusionMap occlusion;
  std::size_t drawn_vertices{0};  ///< by the last Render
  std::vector<std::pair<double, const detail::DrawRange*>> visible;
  /// Per camera: beyond these distances (m) a detail::kThinSize / kSmallSize feature is less
  /// than a pixel across.
  double thin_reach{0.0}, small_reach{0.0};
  /// Set only during RenderInto: where camera c's colour goes instead of CameraImage::bgra.
  std::span<const std::span<std::byte>> colour_targets;
  std::vector<GLint> firsts;
  std::vector<GLsizei> counts;

  void MakeCurrent() {
    if (OSMesaGetCurrentContext() == context) return;
    if (OSMesaMakeCurrent(context, default_buffer.data(), GL_UNSIGNED_BYTE, 16, 16) == GL_FALSE) {
      GlFailure("OSMesaMakeCurrent failed");
    }
  }

  // The benchmarks' references (the floor and the one flat layer): the whole target cleared.
  void BindAndClearForBenchmark(const CameraSpec& camera) {
    BindTarget(camera.width, camera.height);
    glViewport(0, 0, camera.width, camera.height);
    glScissor(0, 0, camera.width, camera.height);
    glClearColor(0.5f, 0.6f, 0.7f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }

  // Binds the framebuffer of exactly width x height, made on first use.
  void BindTarget(int width, int height) {
    for (const Target& target : targets) {
      if (target.width == width && target.height == height) {
        glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
        return;
      }
    }
    Target target{width, height, 0, 0, 0};
    glGenFramebuffers(1, &target.framebuffer);
    glGenRenderbuffers(1, &target.colour);
    glGenRenderbuffers(1, &target.depth);
    glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
    glBindRenderbuffer(GL_RENDERBUFFER, target.colour);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, target.colour);
    glBindRenderbuffer(GL_RENDERBUFFER, target.depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, target.depth);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      GlFailure("the " + std::to_string(width) + "x" + std::to_string(height) +
                " framebuffer is incomplete");
    }
    targets.push_back(target);
  }

  // Sets the weather's light on both programs (once per frame).
  void SetLighting(const detail::Lighting& light) {
    for (const Program* program : {&colour_program, &semantic_program}) {
      const Uniforms& u = program->u;
      glUseProgram(program->id);
      glUniform3fv(u.sun_direction, 1, light.sun_direction.data());
      glUniform3fv(u.sun_colour, 1, light.sun_colour.data());
      glUniform3fv(u.ambient, 1, light.ambient.data());
      glUniform3fv(u.fog_colour, 1, light.fog_colour.data());
      glUniform3fv(u.sky_reflection, 1, light.sky_reflection.data());
      glUniform1f(u.fog_density, light.fog_density);
      glUniform1f(u.night, light.night);
      glUniform1f(u.wetness, light.wetness);
    }
  }

  // Uses the program for the camera and sets its view.
  void SetView(const CameraView& view, bool semantic) {
    const Program& program = semantic ? semantic_program : colour_program;
    glUseProgram(program.id);
    glUniformMatrix4fv(program.u.view_projection, 1, GL_FALSE,
                       detail::ColumnMajor(view.view_projection).data());
    glUniform3f(program.u.eye, static_cast<float>(view.eye.x), static_cast<float>(view.eye.y),
                static_cast<float>(view.eye.z));
  }

  // Draws the visible objects and tiles, nearest first so that the depth test rejects most
  // hidden fragments before shading.
  // Visible ranges, nearest first, drawn with one call.
  void DrawRanges(const CameraView& view, const std::vector<detail::DrawRange>& ranges,
                  double max_distance, const OcclusionMap* hidden = nullptr) {
    visible.clear();
    for (const detail::DrawRange& range : ranges) {
      if (!FacesAway(view, range) && InView(view, range.bounds, max_distance) &&
          (hidden == nullptr || !hidden->Hidden(view, range.bounds))) {
        visible.emplace_back(CentreDistance2(view, range.bounds), &range);
      }
    }
    if (visible.empty()) return;
    std::stable_sort(visible.begin(), visible.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    firsts.clear();
    counts.clear();
    for (const auto& [distance, range] : visible) {
      // Levels of detail: a tile's thin and small features are left out where even its
      // nearest point is so far that they would be narrower than a pixel.
      const double reach2 = NearestDistance2(view, range->bounds);
      std::size_t skip = 0;
      if (reach2 > small_reach * small_reach) {
        skip = range->thin + range->small;
      } else if (reach2 > thin_reach * thin_reach) {
        skip = range->thin;
      }
      if (skip == range->count) continue;
      firsts.push_back(static_cast<GLint>(range->first + skip));
      counts.push_back(static_cast<GLsizei>(range->count - skip));
      drawn_vertices += range->count - skip;
    }
    if (firsts.empty()) return;
    glMultiDrawArrays(GL_TRIANGLES, firsts.data(), counts.data(),
                      static_cast<GLsizei>(firsts.size()));
  }

  // The sky's patches (quads of the dome, then the sun) that the camera sees and that nearer
  // building walls do not wholly hide, in buffer order, contiguous ones in one run. The sky
  // sits behind everything, so a hidden patch would only cost depth-rejected fragments,
  // which llvmpipe pays for almost as much as for drawn ones.
  void DrawSky(const CameraView& view, std::size_t sky_first, const OcclusionMap* hidden) {
    firsts.clear();
    counts.clear();
    constexpr double kAnywhere = 1e9;  // m; the dome is beyond max_view_distance
    for (const detail::DrawRange& patch : sky_patches) {
      if (!InView(view, patch.bounds, kAnywhere) ||
          (hidden != nullptr && hidden->Hidden(view, patch.bounds))) {
        continue;
      }
      const auto first = static_cast<GLint>(sky_first + patch.first);
      if (!firsts.empty() && static_cast<std::size_t>(firsts.back() + counts.back()) ==
                                 static_cast<std::size_t>(first)) {
        counts.back() += static_cast<GLsizei>(patch.count);
      } else {
        firsts.push_back(first);
        counts.push_back(static_cast<GLsizei>(patch.count));
      }
      drawn_vertices += patch.count;
    }
    if (firsts.empty()) return;
    glMultiDrawArrays(GL_TRIANGLES, firsts.data(), counts.data(),
                      static_cast<GLsizei>(firsts.size()));
  }

  // Draws the visible objects and tiles, nearest first so that the depth test rejects most
  // hidden fragments before shading.
  void DrawScene(const CameraView& view, std::size_t sky_first, bool with_sky, bool lights) {
    glEnable(GL_CULL_FACE);  // every scene triangle is wound to face out (OrientTriangles)
    // Tiles and objects that the buildings nearer to the camera hide are not drawn at all:
    // llvmpipe pays for every triangle and for depth-rejected fragments too.
    const OcclusionMap* hidden = nullptr;
    if (options.occlusion_culling) {
      occlusion.Build(view, scene.occluders);
      occlusion.Add(view, dynamic.occluders);
      hidden = &occlusion;
    }
    glBindVertexArray(dynamic_buffer.vao);
    DrawRanges(view, dynamic.objects, options.max_view_distance, hidden);
    glBindVertexArray(static_buffer.vao);
    DrawRanges(view, scene.detail_tiles, options.detail_distance, hidden);
    DrawRanges(view, scene.tile_objects, options.max_view_distance, hidden);
    DrawRanges(view, scene.buildings, options.max_view_distance, hidden);
    DrawRanges(view, scene.tiles, options.max_view_distance, hidden);
    if (lights) {
      // Pools of light, added onto what is drawn: no depth, no semantic id (alpha) written.
      glEnable(GL_BLEND);
      glBlendFunc(GL_ONE, GL_ONE);
      glDepthMask(GL_FALSE);
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
      DrawRanges(view, scene.light_tiles, options.detail_distance, hidden);
      glBindVertexArray(dynamic_buffer.vao);
      DrawRanges(view, dynamic.lights, options.detail_distance);
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      glDepthMask(GL_TRUE);
      glDisable(GL_BLEND);
    }
    glDisable(GL_CULL_FACE);
    if (with_sky) {
      glBindVertexArray(dynamic_buffer.vao);
      DrawSky(view, sky_first, hidden);
      drawn_vertices += dynamic.rain.count;
      if (dynamic.rain.count > 0) {
        // Rain writes neither depth nor the semantic id in alpha.
        glDepthMask(GL_FALSE);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
        glDrawArrays(GL_TRIANGLES, static_cast<GLint>(dynamic.rain.first),
                     static_cast<GLsizei>(dynamic.rain.count));
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthMask(GL_TRUE);
      }
    }
  }

  // True when the ground and the sky dome between them cover every pixel of the camera, so that
  // its colour need not be cleared (llvmpipe's tile clears are a tenth of a frame): the dome,
  // centred on the ego, reaches 3 degrees below the horizon; the ground must then reach 19
  // camera heights in every direction (25 are asked for) and be drawn that far.
  bool EveryPixelDrawn(const CameraSpec& camera, const CameraView& view) const {
    const double height = camera.z;
    const double reach = 25.0 * height;
    const detail::Bounds& g = scene.ground;
    return !g.empty() && height >= 0.5 && reach <= options.max_view_distance &&
           std::hypot(camera.x, camera.y) < 10.0 && view.eye.x - reach >= g.min[0] &&
           view.eye.x + reach <= g.max[0] && view.eye.y - reach >= g.min[1] &&
           view.eye.y + reach <= g.max[1];
  }

  // Names the image and sizes its buffers for `camera` (kept when they already fit).
  void Start(const CameraSpec& camera, CameraImage& image) const {
    image.id = camera.id;
    image.width = camera.width;
    image.height = camera.height;
    CameraIntrinsics(camera, image.intrinsics);
    CameraExtrinsics(camera, image.extrinsics);
    const std::size_t pixels =
        static_cast<std::size_t>(camera.width) * static_cast<std::size_t>(camera.height);
    if (!camera.depth) image.depth.clear();
    if (!camera.semantic) image.semantic.clear();
    if (colour_targets.empty()) {
      image.bgra.resize(4 * pixels);
    } else {
      image.bgra.clear();
    }
  }

  // Camera c's colour, into its image or (RenderInto) into colour_targets[c]: BGRA bytes (the
  // shader writes them swizzled, see kFragmentShader), alpha as written.
  std::uint8_t* ReadColour(CameraImage& image, std::size_t c) {
    std::uint8_t* out = colour_targets.empty()
                            ? image.bgra.data()
                            : reinterpret_cast<std::uint8_t*>(colour_targets[c].data());
    glReadPixels(0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, out);
    return out;
  }
};

CameraRenderer::CameraRenderer(const routes::RoadNetwork& network,
                               const CameraRendererOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.options = options;
  m.context = detail::CreateCoreContext(OSMESA_BGRA);
  if (m.context == nullptr) {
    GlFailure(
        "OSMesaCreateContextAttribs could not create an OpenGL 3.3 core context; no camera "
        "images can be rendered (is Mesa's libosmesa6 with llvmpipe installed?)");
  }
  m.MakeCurrent();
  auto build = [](bool semantic) -> Impl::Program {
    const std::string prefix =
        std::string("#version 330 core\n#define WITH_SEMANTIC ") + (semantic ? "1" : "0") + "\n";
    Impl::Program program;
    program.id = detail::BuildProgram((prefix + kVertexShader).c_str(),
                                      (prefix + kFragmentShader).c_str(), "camera renderer");
    auto at = [&](const char* name) { return glGetUniformLocation(program.id, name); };
    program.u = {at("u_view_projection"), at("u_eye"),         at("u_sun_direction"),
                 at("u_sun_colour"),      at("u_ambient"),     at("u_fog_colour"),
                 at("u_sky_reflection"),  at("u_fog_density"), at("u_night"),
                 at("u_wetness")};
    return program;
  };
  m.colour_program = build(false);
  m.semantic_program = build(true);

  m.scene = detail::BuildStaticScene(network, options.seed);
  m.static_buffer = detail::MakeVertexBuffer(detail::VertexAttributes::kAll);
  detail::Upload(m.static_buffer, m.scene.vertices, GL_STATIC_DRAW);
  m.dynamic_buffer = detail::MakeVertexBuffer(detail::VertexAttributes::kAll);
  if (glGetError() != GL_NO_ERROR) GlFailure("setting up the vertex buffers failed");
}

CameraRenderer::~CameraRenderer() {
  if (impl_ == nullptr || impl_->context == nullptr) return;
  OSMesaDestroyContext(impl_->context);
}

void CameraRenderer::SetRig(const std::vector<CameraSpec>& rig) {
  CheckRig(rig, impl_->options);
  impl_->rig = rig;
}

const std::vector<CameraSpec>& CameraRenderer::rig() const { return impl_->rig; }

std::vector<CameraImage> CameraRenderer::Render(const SceneSnapshot& snapshot) {
  if (impl_->rig.empty()) {
    throw InputError("sensor request", "cameras", "no rig set (call SetRig first)");
  }
  return Render(snapshot, impl_->rig);
}

std::vector<CameraImage> CameraRenderer::Render(const SceneSnapshot& snapshot,
                                                const std::vector<CameraSpec>& rig) {
  std::vector<CameraImage> images;
  Render(snapshot, rig, images);
  return images;
}

void CameraRenderer::Render(const SceneSnapshot& snapshot, const std::vector<CameraSpec>& rig,
                            std::vector<CameraImage>& images) {
  CheckRig(rig, impl_->options);
  Impl& m = *impl_;
  m.MakeCurrent();

  m.drawn_vertices = 0;
  // Per-frame geometry: objects, then the sky around the ego, in one stream buffer.
  detail::BuildDynamicScene(snapshot, m.dynamic);
  m.sky.clear();
  detail::BuildSky(snapshot.weather,
                   {snapshot.ego.pose.position.x, snapshot.ego.pose.position.y, 0.0}, m.sky);
  // Each quad of the dome its own patch, the sun's triangles after them one more.
  m.sky_patches.clear();
  for (std::size_t first = 0; first < m.sky.size();) {
    const std::size_t count = first < detail::kSkyDomeVertices ? 6 : m.sky.size() - first;
    detail::DrawRange patch{first, count, {}};
    for (std::size_t i = first; i < first + count; ++i) {
      patch.bounds.Add(m.sky[i].x, m.sky[i].y, m.sky[i].z);
    }
    m.sky_patches.push_back(patch);
    first += count;
  }
  const std::size_t sky_first = m.dynamic.vertices.size();
  m.dynamic.vertices.insert(m.dynamic.vertices.end(), m.sky.begin(), m.sky.end());
  detail::Upload(m.dynamic_buffer, m.dynamic.vertices, GL_STREAM_DRAW);

  const detail::Lighting light = detail::LightingFor(snapshot.weather);
  m.SetLighting(light);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glCullFace(GL_BACK);
  glFrontFace(GL_CW);  // the projection flips rows, which turns counter-clockwise into clockwise
  glDisable(GL_BLEND);
  glDisable(GL_DITHER);
  glEnable(GL_SCISSOR_TEST);

  images.resize(rig.size());
  for (std::size_t c = 0; c < rig.size(); ++c) {
    const CameraSpec& camera = rig[c];
    CameraImage& image = images[c];
    m.Start(camera, image);
    const CameraView view = detail::MakeCameraView(snapshot.ego, camera);
    m.BindTarget(camera.width, camera.height);
    glViewport(0, 0, camera.width, camera.height);
    glScissor(0, 0, camera.width, camera.height);
    m.SetView(view, camera.semantic);
    const double focal =
        camera.width / (2.0 * std::tan(0.5 * camera.fov * std::numbers::pi / 180.0));
    m.thin_reach = focal * detail::kThinSize;  // 1 px
    m.small_reach = focal * detail::kSmallSize;
    const float sky_id = static_cast<float>(SemanticClass::kSky) / 255.0f;
    glClearColor(light.fog_colour[2], light.fog_colour[1], light.fog_colour[0],
                 camera.semantic ? sky_id : 1.0f);
    glClear(m.EveryPixelDrawn(camera, view) ? GL_DEPTH_BUFFER_BIT
                                            : GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    m.DrawScene(view, sky_first, true, light.night > 0.3f);
    std::uint8_t* bgra = m.ReadColour(image, c);
    const std::size_t pixels =
        static_cast<std::size_t>(camera.width) * static_cast<std::size_t>(camera.height);
    if (camera.semantic) {
      image.semantic.resize(pixels);
      for (std::size_t i = 0; i < pixels; ++i) {
        image.semantic[i] = bgra[4 * i + 3];
        bgra[4 * i + 3] = 255;
      }
    }
    if (camera.depth) {
      m.depth_scratch.resize(pixels);
      glReadPixels(0, 0, camera.width, camera.height, GL_DEPTH_COMPONENT, GL_FLOAT,
                   m.depth_scratch.data());
      image.depth.resize(pixels);
      for (std::size_t i = 0; i < pixels; ++i) {
        image.depth[i] = static_cast<float>(detail::DepthFromBuffer(m.depth_scratch[i]));
      }
    }
  }
  if (glGetError() != GL_NO_ERROR) GlFailure("a GL call failed while rendering");
}

void CameraRenderer::RenderInto(const SceneSnapshot& snapshot, const std::vector<CameraSpec>& rig,
                                std::span<const std::span<std::byte>> bgra,
                                std::vector<CameraImage>& images) {
  LOOPBENCH_DEMAND(bgra.size() == rig.size());
  for (std::size_t c = 0; c < rig.size(); ++c) {
    LOOPBENCH_DEMAND(rig[c].width > 0 && rig[c].height > 0 &&
                     bgra[c].size() >= static_cast<std::size_t>(rig[c].width) *
                                           static_cast<std::size_t>(rig[c].height) * 4);
  }
  // Render reads back into the targets while they are set; unset them on every way out.
  struct Unset {
    Impl& m;
    ~Unset() { m.colour_targets = {}; }
  } unset{*impl_};
  impl_->colour_targets = bgra;
  Render(snapshot, rig, images);
}

std::vector<CameraImage> CameraRenderer::RenderClearOnly(const std::vector<CameraSpec>& rig) {
  std::vector<CameraImage> images;
  RenderClearOnly(rig, images);
  return images;
}

void CameraRenderer::RenderClearOnly(const std::vector<CameraSpec>& rig,
                                     std::vector<CameraImage>& images) {
  CheckRig(rig, impl_->options);
  Impl& m = *impl_;
  m.MakeCurrent();
  glEnable(GL_SCISSOR_TEST);
  images.resize(rig.size());
  for (std::size_t c = 0; c < rig.size(); ++c) {
    const CameraSpec& camera = rig[c];
    m.Start(camera, images[c]);
    m.BindAndClearForBenchmark(camera);
    m.ReadColour(images[c], c);
  }
}

void CameraRenderer::RenderFlatLayer(const std::vector<CameraSpec>& rig,
                                     std::vector<CameraImage>& images) {
  CheckRig(rig, impl_->options);
  Impl& m = *impl_;
  m.MakeCurrent();
  if (m.flat_buffer.vao == 0) {
    // Two triangles over the whole of clip space, in the sky's shading (own colour, at the far
    // plane, where the cleared depth lets them pass the GL_LEQUAL test).
    std::vector<detail::Vertex> quad;
    const float corners[6][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, -1}, {1, 1}, {-1, 1}};
    for (const auto& c : corners) {
      quad.push_back({c[0], c[1], 0.0f, 0.0f, 0.0f, 1.0f, 120, 140, 160,
                      static_cast<std::uint8_t>(detail::Shading::kSky),
                      static_cast<std::uint8_t>(SemanticClass::kSky), detail::Detail::kAny, 0, 0});
    }
    m.flat_buffer = detail::MakeVertexBuffer(detail::VertexAttributes::kAll);
    detail::Upload(m.flat_buffer, quad, GL_STATIC_DRAW);
  }
  const std::array<float, 16> identity{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  glUseProgram(m.colour_program.id);
  glUniformMatrix4fv(m.colour_program.u.view_projection, 1, GL_FALSE, identity.data());
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glEnable(GL_SCISSOR_TEST);
  glBindVertexArray(m.flat_buffer.vao);
  images.resize(rig.size());
  for (std::size_t c = 0; c < rig.size(); ++c) {
    const CameraSpec& camera = rig[c];
    m.Start(camera, images[c]);
    m.BindAndClearForBenchmark(camera);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    m.ReadColour(images[c], c);
  }
  glBindVertexArray(0);
  if (glGetError() != GL_NO_ERROR) GlFailure("a GL call failed while drawing the flat layer");
}

std::size_t CameraRenderer::static_triangle_count() const {
  return impl_->scene.vertices.size() / 3;
}

std::size_t CameraRenderer::drawn_triangle_count() const { return impl_->drawn_vertices / 3; }

}  // namespace loopbench::render
