// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Triangle geometry of the camera scene, without any GL: the static town and per-frame objects.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "loopbench/render/camera_renderer.h"

namespace loopbench::render::detail {

/// How a vertex is lit (stored in the colour's alpha byte).
enum class Shading : std::uint8_t {
  kLit = 0,          ///< Ambient + sun, fogged.
  kLightPool = 32,   ///< Light thrown on the ground at night: added, scaled by night and fog.
  kEmissive = 64,    ///< Own colour, fogged (lamps that are on).
  kNightGlow = 128,  ///< Lit by day, glows with its own colour at night (lamp heads).
  kWindow = 192,     ///< Lit by day, warm light at night (lit windows).
  kSky = 255,        ///< Own colour, no fog, drawn at the far plane.
};

/// How small a static feature is, for levels of detail: a camera leaves out, per tile, the
/// features that would be narrower than a pixel there.
enum class Detail : std::uint8_t {
  kAny = 0,    ///< Always drawn.
  kThin = 1,   ///< About kThinSize across (painted lines, kerbs).
  kSmall = 2,  ///< About kSmallSize across (roof caps, tree trunks).
};
inline constexpr double kThinSize = 0.15;  ///< m.
inline constexpr double kSmallSize = 0.3;  ///< m.

/// One vertex as the GL buffers hold it: 32 bytes.
struct Vertex {
  float x, y, z;
  float nx, ny, nz;
  std::uint8_t r, g, b, shading;
  std::uint8_t semantic;
  Detail detail;
  std::uint8_t pad1, pad2;
};
static_assert(sizeof(Vertex) == 32);

struct Rgb {
  std::uint8_t r{0}, g{0}, b{0};
};

/// An axis-aligned box, metres.
struct Bounds {
  float min[3]{1e30f, 1e30f, 1e30f};
  float max[3]{-1e30f, -1e30f, -1e30f};
  void Add(float x, float y, float z);
  bool empty() const { return min[0] > max[0]; }
};

/// Appends triangles; every primitive takes the colour, class and shading set last.
class MeshBuilder {
 public:
  void SetMaterial(Rgb colour, SemanticClass semantic, Shading shading = Shading::kLit,
                   Detail detail = Detail::kAny) {
    colour_ = colour;
    semantic_ = semantic;
    shading_ = shading;
    detail_ = detail;
  }
  void Triangle(const Point3& a, const Point3& b, const Point3& c);
  /// a, b, c, d in order around the quad.
  void Quad(const Point3& a, const Point3& b, const Point3& c, const Point3& d);
  /// An oriented box on `pose` (footprint centre, heading), from z0 to z1, no bottom face, and
  /// no top face unless `top` (leave it out where it lies inside what stands on it).
  void Box(const Pose2& pose, double length, double width, double z0, double z1, bool top = true);
  /// A vertical wall from a to b, z0 to z1, facing `normal` (horizontal).
  void Wall(Vec2 a, Vec2 b, Vec2 normal, double z0, double z1);
  /// A box given in `frame`'s local coordinates (x forward, y left) centred at (cx, cy).
  void LocalBox(const Pose2& frame, double cx, double cy, double length, double width, double z0,
                double z1, bool top = true);
  /// A flat strip along `line` at height z, from `left` metres left of it to `right` metres
  /// right of it (signed offsets: left of the line positive).
  void Ribbon(const std::vector<Vec2>& line, double left_offset, double right_offset, double z);
  /// Vertical faces along `line` at `offset` (left positive) from z0 to z1.
  void Curtain(const std::vector<Vec2>& line, double offset, double z0, double z1);
  /// A flat triangle facing up, coloured `a_colour` at a and the material's colour at b and c.
  void FadedTriangle(const Point3& a, Rgb a_colour, const Point3& b, const Point3& c);
  /// A flat quad facing up with a colour per corner.
  void FadedQuad(const std::array<Point3, 4>& corners, const std::array<Rgb, 4>& colours);
  /// A flat convex polygon facing `normal` (a unit vector): four corners as two triangles, more
  /// fanned from their centroid (a wall with vertices along its edges where others meet it).
  void Fan(const std::vector<Point3>& rim, const Point3& normal);
  /// A flat polygon (fan from its centroid) at height z.
  void Polygon(const std::vector<Vec2>& outline, double z);

  std::vector<Vertex>& vertices() { return vertices_; }
  const std::vector<Vertex>& vertices() const { return vertices_; }
  void Clear() { vertices_.clear(); }

 private:
  void Emit(const Point3& p, const Point3& n);
  /// Two triangles (0, 1, 2) and (0, 2, 3) of a quad with one normal.
  void EmitQuad(const std::array<Point3, 4>& p, const Point3& n);
  std::vector<Vertex> vertices_;
  Rgb colour_{200, 200, 200};
  SemanticClass semantic_{SemanticClass::kUnlabeled};
  Shading shading_{Shading::kLit};
  Detail detail_{Detail::kAny};
};

/// A contiguous run of vertices and the box around it.
struct DrawRange {
  std::size_t first{0};
  std::size_t count{0};
  Bounds bounds;
  /// Static tiles: the range starts with `thin` vertices of Detail::kThin, then `small` of
  /// Detail::kSmall, so that leaving them out keeps the rest contiguous.
  std::size_t thin{0};
  std::size_t small{0};
  /// A plane (unit normal x, y, z, then offset, m) that every triangle of the range lies in
  /// and faces out of: the range is seen only from where normal . eye > offset. A zero normal:
  /// from anywhere.
  std::array<float, 4> facing{0.0f, 0.0f, 0.0f, 0.0f};
};

/// Winds every triangle of vertices[first, end) counter-clockwise seen from the side its
/// normal points to, so that back faces can be culled (GL_CULL_FACE).
void OrientTriangles(std::vector<Vertex>& vertices, std::size_t first, std::size_t end);

/// A solid box, as an occluder (a building's main box, a vehicle's body): footprint corners
/// counter-clockwise (seen from above), from z = `base` to `height`.
struct Occluder {
  std::array<std::array<float, 2>, 4> corners{};
  float height{0.0f};
  float base{0.0f};  ///< m; a vehicle's body stands on its wheels
};

/// The town, built once: vertices grouped into square tiles, each one draw range.
struct StaticScene {
  std::vector<Occluder> occluders;  ///< Building boxes, for per-camera occlusion culling.
  std::vector<Vertex> vertices;
  std::vector<DrawRange> tiles;
  /// Each tile's objects (trees): drawn before the buildings they stand in front of.
  std::vector<DrawRange> tile_objects;
  /// One per building (its roof cap first, as `small`): culled one by one, drawn before the
  /// tiles so that what they hide is depth-rejected.
  std::vector<DrawRange> buildings;
  /// Lamps per tile and each building's windows: drawn only near the camera.
  std::vector<DrawRange> detail_tiles;
  std::vector<DrawRange> light_tiles;  ///< Street lamps' pools (kLightPool), night only.
  Bounds ground;                       ///< Where the terrain is (empty when there is none).
};
StaticScene BuildStaticScene(const routes::RoadNetwork& network, std::uint64_t seed);

/// Per-frame objects: actors, traffic lights, props, rain. Each object is one draw range.
struct DynamicScene {
  std::vector<Vertex> vertices;
  std::vector<DrawRange> objects;
  DrawRange rain;  ///< Not in `objects`.
  /// Headlight pools (kLightPool) of the ego and the vehicles, only at night; not in `objects`.
  std::vector<DrawRange> lights;
  /// The solid bodies of the vehicles (a car's lower body, a bus's or truck's boxes), which
  /// hide what is behind them like the buildings do.
  std::vector<Occluder> occluders;
};
void BuildDynamicScene(const SceneSnapshot& snapshot, DynamicScene& out);

/// Sky dome and sun around `centre`, coloured for the weather: first the dome, kSkyDomeVertices
/// vertices, quads of 6 (7 rings of 48), then the sun's triangles if it shows.
inline constexpr std::size_t kSkyDomeVertices = 7 * 48 * 6;
void BuildSky(const WeatherParameters& weather, Point3 centre, std::vector<Vertex>& out);

/// Light and fog of a weather, as the shader uses them (colours 0..1).
struct Lighting {
  std::array<float, 3> sun_direction{0.0f, 0.0f, 1.0f};  ///< Towards the sun.
  std::array<float, 3> sun_colour{0.6f, 0.6f, 0.6f};
  std::array<float, 3> ambient{0.4f, 0.4f, 0.4f};
  std::array<float, 3> fog_colour{0.7f, 0.75f, 0.8f};
  std::array<float, 3> sky_reflection{0.6f, 0.7f, 0.8f};
  float fog_density{0.0f};  ///< 1/m.
  float night{0.0f};        ///< 0 day .. 1 night: how much kNightGlow glows.
  float wetness{0.0f};      ///< 0..1.
};
Lighting LightingFor(const WeatherParameters& weather);

}  // namespace loopbench::render::detail
