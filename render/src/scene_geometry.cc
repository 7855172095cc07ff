// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "scene_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <tuple>
#include <utility>

#include "loopbench/common/random.h"

namespace loopbench::render::detail {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTileSize = 20.0;       // m, the static scene's culling unit.
constexpr double kMaxSegment = 16.0;     // m, long edges are split (culling, per-vertex fog).
constexpr double kGroundMargin = 250.0;  // m of terrain around the network.
constexpr double kGroundZ = -0.10;       // m, below the road so far depth cannot fight.
constexpr long kGroundBlock = 4;         // tiles a side: plain grass far from roads, one piece.
constexpr double kCutMargin = 0.25;      // m, ground kept under a road's edge.
constexpr double kMarkingZ = 0.03;       // m above the road.
constexpr double kJunctionZ = -0.005;    // m, junction areas: under the lanes that meet there.
constexpr double kKerbHeight = 0.15;     // m.
constexpr double kLineWidth = 0.15;      // m, painted lines.
constexpr double kDash = 3.0;            // m painted, then
constexpr double kDashGap = 6.0;         // m not.
constexpr int kBaysPerPane = 3;  // window bays glazed as one quad (a third of the triangles).

// Materials, sRGB.
constexpr Rgb kAsphalt{68, 68, 70};
constexpr Rgb kOtherLaneAsphalt{84, 82, 80};
constexpr Rgb kSidewalkGrey{150, 148, 142};
constexpr Rgb kKerbGrey{175, 172, 165};
constexpr Rgb kGrass{86, 108, 60};
constexpr Rgb kWhitePaint{225, 225, 220};
constexpr Rgb kYellowPaint{220, 180, 40};
constexpr Rgb kGlass{38, 48, 60};
constexpr Rgb kTyre{24, 24, 26};
constexpr Rgb kPoleGrey{95, 98, 100};
constexpr Rgb kHousing{30, 32, 30};
constexpr Rgb kLampOff{45, 45, 42};

Point3 P(Vec2 v, double z) { return {v.x, v.y, z}; }

Point3 Normalised(Point3 v) {
  const double n = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  if (n <= 0.0) return {0.0, 0.0, 1.0};
  return {v.x / n, v.y / n, v.z / n};
}

Point3 CrossP(Point3 a, Point3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

Point3 Sub(Point3 a, Point3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }

// Splits segments longer than kMaxSegment.
std::vector<Vec2> Densify(const std::vector<Vec2>& line) {
  std::vector<Vec2> out;
  if (line.empty()) return out;
  out.push_back(line.front());
  for (std::size_t i = 1; i < line.size(); ++i) {
    const Vec2 a = line[i - 1];
    const Vec2 b = line[i];
    const double length = Distance(a, b);
    if (length < 1e-6) continue;
    const int pieces = std::max(1, static_cast<int>(std::ceil(length / kMaxSegment)));
    for (int k = 1; k <= pieces; ++k)
      out.push_back(a + (b - a) * (static_cast<double>(k) / pieces));
  }
  return out;
}

// Left normals at each vertex of a polyline, mitred (length grows at bends, capped).
std::vector<Vec2> MitredNormals(const std::vector<Vec2>& line) {
  std::vector<Vec2> normals(line.size());
  const std::size_t n = line.size();
  auto segment_normal = [&](std::size_t i) {
    const Vec2 d = line[i + 1] - line[i];
    const double length = Norm(d);
    return length > 0.0 ? LeftNormal(d * (1.0 / length)) : Vec2{0.0, 0.0};
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 0) {
      normals[i] = segment_normal(0);
    } else if (i == n - 1) {
      normals[i] = segment_normal(n - 2);
    } else {
      const Vec2 a = segment_normal(i - 1);
      const Vec2 b = segment_normal(i);
      Vec2 m = a + b;
      const double length = Norm(m);
      if (length < 1e-6) {
        normals[i] = b;
        continue;
      }
      m = m * (1.0 / length);
      const double cosine = std::max(Dot(m, b), 0.5);  // cap the mitre at 2x
      normals[i] = m * (1.0 / cosine);
    }
  }
  return normals;
}

// The pose at arc length s along a polyline.
Pose2 PoseAt(const std::vector<Vec2>& line, double s) {
  for (std::size_t i = 1; i < line.size(); ++i) {
    const Vec2 d = line[i] - line[i - 1];
    const double length = Norm(d);
    if (s <= length || i + 1 == line.size()) {
      const double t = length > 0.0 ? std::clamp(s / length, 0.0, 1.0) : 0.0;
      return {line[i - 1] + d * t, std::atan2(d.y, d.x)};
    }
    s -= length;
  }
  return {line.empty() ? Vec2{} : line.front(), 0.0};
}

double PolylineLength(const std::vector<Vec2>& line) {
  double total = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i) total += Distance(line[i - 1], line[i]);
  return total;
}

// The part of a polyline between arc lengths s0 and s1.
std::vector<Vec2> SubLine(const std::vector<Vec2>& line, double s0, double s1) {
  std::vector<Vec2> out;
  out.push_back(PoseAt(line, s0).position);
  double s = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i) {
    s += Distance(line[i - 1], line[i]);
    if (s > s0 && s < s1) out.push_back(line[i]);
  }
  out.push_back(PoseAt(line, s1).position);
  return out;
}

std::vector<Vec2> ConvexHull(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(),
            [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (points.size() < 3) return points;
  std::vector<Vec2> hull(2 * points.size());
  std::size_t k = 0;
  for (const Vec2 p : points) {
    while (k >= 2 && Cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0.0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    const Vec2 p = points[i];
    while (k >= lower && Cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0.0) --k;
    hull[k++] = p;
  }
  hull.resize(k - 1);
  return hull;
}

double SignedArea(const std::vector<Vec2>& polygon) {
  double area = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    area += Cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  }
  return 0.5 * area;
}

// An axis-aligned rectangle on the ground, metres.
struct Rect {
  double x0, y0, x1, y1;
  double z{0.0};  ///< Of the road surface over it.
  /// For a piece clipped from a larger rectangle: which sides (-y, +x, +y, -x) are the
  /// larger one's own.
  std::array<bool, 4> own{true, true, true, true};
};

// Merges rectangles at the same height that share a whole edge (lanes side by side, segments
// end to end), so that the ground cut under them has few edges.
std::vector<Rect> MergeRects(std::vector<Rect> rects) {
  constexpr double kSame = 1e-9;
  for (int pass = 0; pass < 2; ++pass) {
    for (const bool along_y : {true, false}) {
      // Runs with the same extent across, touching along.
      std::sort(rects.begin(), rects.end(), [&](const Rect& a, const Rect& b) {
        const auto key = [&](const Rect& r) {
          return along_y ? std::tie(r.z, r.x0, r.x1, r.y0) : std::tie(r.z, r.y0, r.y1, r.x0);
        };
        return key(a) < key(b);
      });
      std::vector<Rect> merged;
      for (const Rect& r : rects) {
        if (!merged.empty()) {
          Rect& m = merged.back();
          const bool same =
              m.z == r.z &&
              (along_y ? std::abs(m.x0 - r.x0) < kSame && std::abs(m.x1 - r.x1) < kSame
                       : std::abs(m.y0 - r.y0) < kSame && std::abs(m.y1 - r.y1) < kSame);
          const bool touching = along_y ? r.y0 <= m.y1 + kSame : r.x0 <= m.x1 + kSame;
          if (same && touching) {
            if (along_y) {
              m.y1 = std::max(m.y1, r.y1);
            } else {
              m.x1 = std::max(m.x1, r.x1);
            }
            continue;
          }
        }
        merged.push_back(r);
      }
      rects.swap(merged);
    }
  }
  return rects;
}

// The largest rectangle centred on the box centre, scaled from the box, that lies inside the
// convex polygon (within 1 %), or nothing.
std::optional<Rect> InscribedRect(const std::vector<Vec2>& polygon) {
  if (polygon.size() < 3) return std::nullopt;
  Rect box{1e300, 1e300, -1e300, -1e300};
  for (const Vec2 p : polygon) {
    box = {std::min(box.x0, p.x), std::min(box.y0, p.y), std::max(box.x1, p.x),
           std::max(box.y1, p.y)};
  }
  const double sign = SignedArea(polygon) >= 0.0 ? 1.0 : -1.0;
  auto inside = [&](Vec2 q) {
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Vec2 a = polygon[i];
      const Vec2 b = polygon[(i + 1) % polygon.size()];
      if (sign * Cross(b - a, q - a) < 0.0) return false;
    }
    return true;
  };
  const Vec2 c{0.5 * (box.x0 + box.x1), 0.5 * (box.y0 + box.y1)};
  const double hx = 0.5 * (box.x1 - box.x0), hy = 0.5 * (box.y1 - box.y0);
  auto fits = [&](double k) {
    return inside({c.x - k * hx, c.y - k * hy}) && inside({c.x + k * hx, c.y - k * hy}) &&
           inside({c.x + k * hx, c.y + k * hy}) && inside({c.x - k * hx, c.y + k * hy});
  };
  if (!fits(0.0)) return std::nullopt;
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 30; ++i) {
    const double mid = 0.5 * (lo + hi);
    (fits(mid) ? lo : hi) = mid;
  }
  if (lo < 0.01) return std::nullopt;
  return Rect{c.x - lo * hx, c.y - lo * hy, c.x + lo * hx, c.y + lo * hy};
}

// A rectangle on the ground, for building placement.
struct Footprint {
  Pose2 pose;
  double length{0.0};
  double width{0.0};
  bool Contains(Vec2 p) const {
    const Vec2 local = pose.ToLocal(p);
    return std::abs(local.x) <= 0.5 * length && std::abs(local.y) <= 0.5 * width;
  }
  std::vector<Vec2> Samples(double step) const {
    std::vector<Vec2> out;
    const int nx = std::max(1, static_cast<int>(std::ceil(length / step)));
    const int ny = std::max(1, static_cast<int>(std::ceil(width / step)));
    for (int i = 0; i <= nx; ++i) {
      for (int j = 0; j <= ny; ++j) {
        out.push_back(pose.ToWorld({(static_cast<double>(i) / nx - 0.5) * length,
                                    (static_cast<double>(j) / ny - 0.5) * width}));
      }
    }
    return out;
  }
};

Rgb Pick(RandomStream& random, std::initializer_list<Rgb> colours) {
  const auto i = random.UniformInt(0, static_cast<std::int64_t>(colours.size()) - 1);
  return *(colours.begin() + i);
}

Rgb Scaled(Rgb c, double f) {
  auto s = [f](std::uint8_t v) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(v * f), 0L, 255L));
  };
  return {s(c.r), s(c.g), s(c.b)};
}

// A round pool of light on the ground: `colour` at the centre fading to nothing at `radius`.
void LightPool(MeshBuilder& mesh, Vec2 centre, double radius, Rgb colour, double z) {
  constexpr int kSides = 10;
  for (int i = 0; i < kSides; ++i) {
    const double a0 = 2.0 * kPi * i / kSides;
    const double a1 = 2.0 * kPi * (i + 1) / kSides;
    mesh.SetMaterial({0, 0, 0}, SemanticClass::kUnlabeled, Shading::kLightPool);
    mesh.FadedTriangle(P(centre, z), colour, P(centre + UnitVector(a0) * radius, z),
                       P(centre + UnitVector(a1) * radius, z));
  }
}

// Layers: drawn in this order inside a tile, nearest-first for early depth rejection.
// kDetail (windows, lamps) goes into separate tiles that are drawn only near the camera.
// kLight (the lamps' pools of light) goes into tiles drawn, blended, at night only.
enum Layer { kObjects, kMarkings, kSidewalks, kRoads, kGround, kDetail, kLight, kLayerCount };

class StaticBuilder {
 public:
  StaticBuilder(const routes::RoadNetwork& network, std::uint64_t seed)
      : network_(network), random_(MixSeed(seed, "town dressing")) {}

  StaticScene Build() {
    Roads();
    StraightRoads();
    Junctions();
    Sidewalks();
    Markings();
    Buildings();
    StreetFurniture();
    Ground();
    return Tiled();
  }

 private:
  MeshBuilder& At(Layer layer) { return layers_[layer]; }

  // The road surface's axis-aligned quads of a ribbon, as Ribbon builds them: the ground
  // under them is cut out.
  void CutUnder(const std::vector<Vec2>& line, double half) {
    const std::vector<Vec2> normals = MitredNormals(line);
    for (std::size_t i = 1; i < line.size(); ++i) {
      const Vec2 q[4] = {line[i - 1] - normals[i - 1] * half, line[i] - normals[i] * half,
                         line[i] + normals[i] * half, line[i - 1] + normals[i - 1] * half};
      Rect r{1e300, 1e300, -1e300, -1e300};
      for (const Vec2 p : q)
        r = {std::min(r.x0, p.x), std::min(r.y0, p.y), std::max(r.x1, p.x), std::max(r.y1, p.y)};
      // Only a quad that is its own bounding box (each corner on one of the box's corners).
      bool box = true;
      for (const Vec2 p : q) {
        box = box && (p.x == r.x0 || p.x == r.x1) && (p.y == r.y0 || p.y == r.y1);
      }
      if (box && r.x1 - r.x0 > 0.5 && r.y1 - r.y0 > 0.5) cuts_.push_back(r);
    }
  }

  void Roads() {
    for (const routes::Lane& lane : network_.lanes()) {
      if (lane.shape.size() < 2) continue;
      const std::vector<Vec2> line = Densify(lane.shape);
      const double half = 0.5 * lane.width;
      MeshBuilder& mesh = At(kRoads);
      if (lane.type == routes::LaneType::kDriving) {
        // A straight lane goes with its edge's others (StraightRoads); an internal one lies
        // inside its junction's area (Junctions), the road surface there: a ribbon of its own
        // would only add triangles and depth-rejected pixels.
        if (Straight(lane) || lane.internal) continue;
        mesh.SetMaterial(kAsphalt, SemanticClass::kRoad);
        mesh.Ribbon(line, half, -half, 0.0);
        CutUnder(line, half);
      } else if (lane.crossing) {
        mesh.SetMaterial(kAsphalt, SemanticClass::kRoad);
        mesh.Ribbon(line, half, -half, 0.0);
        CutUnder(line, half);
        // Zebra bars, 0.5 m wide with 0.5 m gaps across the road.
        MeshBuilder& paint = At(kMarkings);
        paint.SetMaterial(kWhitePaint, SemanticClass::kRoadLine);
        const double length = PolylineLength(lane.shape);
        for (double s = 0.6; s + 0.5 < length - 0.4; s += 1.0) {
          paint.Ribbon(SubLine(lane.shape, s, s + 0.5), half - 0.2, -(half - 0.2), kMarkingZ);
        }
      } else if (lane.type == routes::LaneType::kBike || lane.type == routes::LaneType::kParking ||
                 lane.type == routes::LaneType::kShoulder) {
        mesh.SetMaterial(kOtherLaneAsphalt, SemanticClass::kRoad);
        mesh.Ribbon(line, half, -half, 0.0);
        CutUnder(line, half);
      }
    }
  }

  // A straight driving lane outside the junctions: drawn with its edge's neighbours.
  static bool Straight(const routes::Lane& lane) {
    return lane.type == routes::LaneType::kDriving && !lane.internal && !lane.crossing &&
           lane.shape.size() == 2;
  }

  // The straight driving lanes of each edge: neighbours that lie exactly side by side, one
  // ribbon across them all (one lane a ribbon gave each edge's asphalt, one colour, twice or
  // more the triangles, and llvmpipe pays per triangle).
  void StraightRoads() {
    std::map<std::string, std::vector<const routes::Lane*>> edges;
    for (const routes::Lane& lane : network_.lanes()) {
      if (Straight(lane)) edges[lane.edge_id].push_back(&lane);
    }
    MeshBuilder& mesh = At(kRoads);
    mesh.SetMaterial(kAsphalt, SemanticClass::kRoad);
    for (auto& [edge_id, lanes] : edges) {
      std::sort(lanes.begin(), lanes.end(),
                [](const routes::Lane* a, const routes::Lane* b) { return a->index < b->index; });
      for (std::size_t first = 0; first < lanes.size();) {
        // The rightmost lane's line, and how far left of it the group's last lane reaches.
        const routes::Lane& base = *lanes[first];
        const Vec2 along = base.shape[1] - base.shape[0];
        const Vec2 left = LeftNormal(along * (1.0 / Norm(along)));
        double reach = 0.5 * base.width;
        std::size_t end = first + 1;
        for (; end < lanes.size(); ++end) {
          const routes::Lane& next = *lanes[end];
          const double offset = reach + 0.5 * next.width;
          const bool beside = Distance(next.shape[0], base.shape[0] + left * offset) < 1e-3 &&
                              Distance(next.shape[1], base.shape[1] + left * offset) < 1e-3;
          if (!beside) break;
          reach = offset + 0.5 * next.width;
        }
        const std::vector<Vec2> line = Densify(base.shape);
        mesh.Ribbon(line, reach, -0.5 * base.width, 0.0);
        // The cut-out under it, as CutUnder takes it: symmetric about a line `centre` left.
        const double centre = 0.5 * (reach - 0.5 * base.width);
        std::vector<Vec2> middle = line;
        for (Vec2& p : middle) p = p + left * centre;
        CutUnder(middle, reach - centre);
        first = end;
      }
    }
  }

  // Junction areas: the convex hull of each junction's internal driving lanes.
  void Junctions() {
    std::map<std::string, std::vector<Vec2>> corners;
    for (const routes::Lane& lane : network_.lanes()) {
      if (!lane.internal || lane.type != routes::LaneType::kDriving || lane.shape.size() < 2) {
        continue;
      }
      // Internal edge ids are ":<junction>_<n>".
      const std::size_t underscore = lane.edge_id.rfind('_');
      const std::string junction = lane.edge_id.substr(1, underscore - 1);
      const std::vector<Vec2> normals = MitredNormals(lane.shape);
      for (std::size_t i = 0; i < lane.shape.size(); ++i) {
        corners[junction].push_back(lane.shape[i] + normals[i] * (0.5 * lane.width));
        corners[junction].push_back(lane.shape[i] - normals[i] * (0.5 * lane.width));
      }
    }
    MeshBuilder& mesh = At(kRoads);
    mesh.SetMaterial(kAsphalt, SemanticClass::kRoad);
    for (auto& [junction, points] : corners) {
      const std::vector<Vec2> hull = ConvexHull(points);
      if (hull.size() >= 3) {
        mesh.Polygon(hull, kJunctionZ);
        if (auto r = InscribedRect(hull)) {
          r->z = kJunctionZ;
          cuts_.push_back(*r);
        }
      }
    }
  }

  void Sidewalks() {
    MeshBuilder& mesh = At(kSidewalks);
    for (const routes::Lane& lane : network_.lanes()) {
      if (lane.shape.size() < 2) continue;
      if (lane.type == routes::LaneType::kSidewalk) {
        const std::vector<Vec2> line = Densify(lane.shape);
        const double half = 0.5 * lane.width;
        mesh.SetMaterial(kSidewalkGrey, SemanticClass::kSidewalk);
        mesh.Ribbon(line, half, -half, kKerbHeight);
        mesh.SetMaterial(kKerbGrey, SemanticClass::kSidewalk, Shading::kLit, Detail::kThin);
        mesh.Curtain(line, half, 0.0, kKerbHeight);
        mesh.Curtain(line, -half, 0.0, kKerbHeight);
      } else if (lane.walking_area && lane.shape.size() >= 3) {
        std::vector<Vec2> outline = lane.shape;
        if (SignedArea(outline) < 0.0) std::reverse(outline.begin(), outline.end());
        mesh.SetMaterial(kSidewalkGrey, SemanticClass::kSidewalk);
        mesh.Polygon(outline, kKerbHeight);
        // Counter-clockwise outline: the outside is to the right of each edge.
        outline.push_back(outline.front());
        mesh.SetMaterial(kKerbGrey, SemanticClass::kSidewalk, Shading::kLit, Detail::kThin);
        mesh.Curtain(outline, 0.0, 0.0, kKerbHeight);
      }
    }
  }

  // The lane that lies just beyond `point` runs the other way: a centre line.
  bool OppositeTrafficAt(Vec2 point, double heading, const std::string& edge_id) const {
    const auto nearest = network_.NearestLane({point, heading}, routes::LaneType::kDriving);
    if (!nearest) return false;
    const routes::Lane& other = network_.lanes()[static_cast<std::size_t>(nearest->lane)];
    return other.edge_id != edge_id && nearest->distance < 0.5 * other.width &&
           std::abs(nearest->heading_difference) > 2.5;
  }

  void Line(const std::vector<Vec2>& line, double offset, bool dashed) {
    MeshBuilder& paint = At(kMarkings);
    const double half = 0.5 * kLineWidth;
    if (!dashed) {
      paint.Ribbon(Densify(line), offset + half, offset - half, kMarkingZ);
      return;
    }
    const double length = PolylineLength(line);
    for (double s = 0.0; s < length; s += kDash + kDashGap) {
      paint.Ribbon(SubLine(line, s, std::min(s + kDash, length)), offset + half, offset - half,
                   kMarkingZ);
    }
  }

  void Markings() {
    std::map<std::string, std::vector<const routes::Lane*>> edges;
    for (const routes::Lane& lane : network_.lanes()) {
      if (!lane.internal && lane.type == routes::LaneType::kDriving && lane.shape.size() >= 2) {
        edges[lane.edge_id].push_back(&lane);
      }
    }
    MeshBuilder& paint = At(kMarkings);
    for (auto& [edge_id, lanes] : edges) {
      std::sort(lanes.begin(), lanes.end(),
                [](const routes::Lane* a, const routes::Lane* b) { return a->index < b->index; });
      for (std::size_t i = 0; i < lanes.size(); ++i) {
        const routes::Lane& lane = *lanes[i];
        const double half = 0.5 * lane.width;
        paint.SetMaterial(kWhitePaint, SemanticClass::kRoadLine);
        if (i == 0) Line(lane.shape, -(half - 0.25), false);
        if (i + 1 < lanes.size()) {
          Line(lane.shape, half, true);
          continue;
        }
        // The leftmost lane: a yellow centre line when traffic comes the other way (each
        // direction paints its own, giving a double line), else a white edge line.
        const Pose2 middle = PoseAt(lane.shape, 0.5 * lane.length);
        const bool centre =
            OppositeTrafficAt(middle.ToWorld({0.0, half + 0.6}), middle.heading, edge_id);
        if (centre) {
          paint.SetMaterial(kYellowPaint, SemanticClass::kRoadLine);
          Line(lane.shape, half - 0.15, false);
        } else {
          Line(lane.shape, half - 0.25, false);
        }
      }
    }
    // Stop lines, one per approaching lane, 0.4 m deep.
    paint.SetMaterial(kWhitePaint, SemanticClass::kRoadLine);
    std::map<std::string, bool> done;
    for (const StopLine& line : network_.StopLines()) {
      if (done[line.lane_id]) continue;
      done[line.lane_id] = true;
      const Vec2 back = UnitVector(line.lane_heading) * -0.4;
      paint.Quad(P(line.left, kMarkingZ), P(line.right, kMarkingZ), P(line.right + back, kMarkingZ),
                 P(line.left + back, kMarkingZ));
    }
  }

  // True when a point is on or within `margin` of any lane (road, sidewalk, crossing).
  bool NearLanes(Vec2 p, double margin) const {
    for (const routes::LaneType type :
         {routes::LaneType::kDriving, routes::LaneType::kSidewalk, routes::LaneType::kOther,
          routes::LaneType::kBike, routes::LaneType::kShoulder, routes::LaneType::kParking}) {
      const auto nearest = network_.NearestLane({p, 0.0}, type);
      if (!nearest) continue;
      const routes::Lane& lane = network_.lanes()[static_cast<std::size_t>(nearest->lane)];
      const double reach = lane.walking_area ? 6.0 : 0.5 * lane.width;
      if (nearest->distance < reach + margin) return true;
    }
    return false;
  }

  // A building in a row along a sidewalk, in the row's frame (x along the street from the
  // row's start, y to its left: the building lies at negative y).
  struct Placed {
    Pose2 row;
    double x0{0.0}, x1{0.0}, y0{0.0}, y1{0.0};
    double floors{0.0}, height{0.0};
    bool abuts_previous{false};  ///< Starts where the one before it ends (same row).
  };

  // True when the footprint keeps clear of the lanes and of the buildings placed so far.
  bool Clear(const Footprint& footprint) const {
    for (const Vec2 p : footprint.Samples(2.0)) {
      if (NearLanes(p, 0.8)) return false;
      for (const Footprint& other : buildings_) {
        if (other.Contains(p)) return false;
      }
    }
    return true;
  }

  // Buildings in gapless rows: along a straight stretch of sidewalk each one starts where the
  // one before it ends, with the row's depth and setback, so that the end walls between
  // neighbours are not built (seen through the gaps or hidden behind the neighbour, they were
  // about 0.4 of a depth-rejected layer at 1600x900).
  void Buildings() {
    for (const routes::Lane& lane : network_.lanes()) {
      if (lane.type != routes::LaneType::kSidewalk || lane.internal || lane.length < 12.0) {
        continue;
      }
      std::vector<Placed> row;
      bool previous_placed = false;
      double s = random_.Uniform(2.0, 8.0);
      while (s < lane.length - 4.0) {
        const double frontage = random_.Uniform(9.0, 18.0);
        const double depth = random_.Uniform(9.0, 16.0);
        const double floors = static_cast<double>(random_.UniformInt(2, 9));
        const double setback = random_.Uniform(2.5, 6.0);
        const Pose2 at = PoseAt(lane.shape, s + 0.5 * frontage);
        s += frontage;
        const bool abuts =
            previous_placed && !row.empty() && std::abs(at.heading - row.back().row.heading) < 1e-9;
        Placed b;
        if (abuts) {
          // The row goes on: its frame, depth and setback, from where the last one ends.
          b = row.back();
          b.x0 = row.back().x1;
          b.x1 = b.x0 + frontage;
        } else {
          const double near = 0.5 * lane.width + setback;
          b.row = {at.ToWorld({-0.5 * frontage, 0.0}), at.heading};
          b.x0 = 0.0;
          b.x1 = frontage;
          b.y0 = -(near + depth);
          b.y1 = -near;
        }
        b.floors = floors;
        b.height = floors * 3.2 + 0.6;
        b.abuts_previous = abuts;
        const Footprint footprint = FootprintOf(b);
        // Tested a little shorter along the street, so that the neighbour it abuts is not in
        // its way.
        previous_placed = Clear({footprint.pose, footprint.length - 0.1, footprint.width});
        if (!previous_placed) continue;
        buildings_.push_back(footprint);
        row.push_back(b);
      }
      for (std::size_t i = 0; i < row.size(); ++i) {
        const bool next = i + 1 < row.size() && row[i + 1].abuts_previous;
        Building(row[i], row[i].abuts_previous ? row[i - 1].height : 0.0,
                 next ? row[i + 1].height : 0.0);
        // Two neighbours together hide what is behind their joint: one occluder over both,
        // as high as the lower one (wholly inside the two).
        if (next) {
          Placed both = row[i];
          both.x1 = row[i + 1].x1;
          AddOccluder(both, std::min(row[i].height, row[i + 1].height));
        }
      }
    }
  }

  static Footprint FootprintOf(const Placed& b) {
    return {{b.row.ToWorld({0.5 * (b.x0 + b.x1), 0.5 * (b.y0 + b.y1)}), b.row.heading},
            b.x1 - b.x0,
            b.y1 - b.y0};
  }

  void AddOccluder(const Placed& b, double height) {
    Occluder occluder;
    occluder.height = static_cast<float>(height);
    const Vec2 local[4] = {{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}};
    for (std::size_t k = 0; k < 4; ++k) {
      const Vec2 w = b.row.ToWorld(local[k]);
      occluder.corners[k] = {static_cast<float>(w.x), static_cast<float>(w.y)};
    }
    occluders_.push_back(occluder);
  }

  // One building, its own draw range (roof cap first: a kSmall feature) and its windows
  // another, so that a camera culls the buildings that nearer ones hide one by one. `before`
  // and `after` are the heights of the neighbours it abuts at its start and end (0: none): an
  // end wall is built only above its neighbour, and the side walls get a vertex at that height
  // where the end wall or the neighbour's roof meets them, so that every edge is shared whole
  // (a T-junction would let single pixels of what is behind through). The corners are computed
  // in the row's frame, so that neighbours share them bit for bit.
  void Building(const Placed& b, double before, double after) {
    MeshBuilder& mesh = building_mesh_;
    BuildingRanges ranges;
    ranges.first = mesh.vertices().size();
    ranges.windows_first = window_mesh_.vertices().size();
    const double height = b.height;
    const Footprint footprint = FootprintOf(b);
    const Rgb facade = Pick(random_, {{170, 160, 145},
                                      {150, 120, 100},
                                      {190, 185, 175},
                                      {120, 110, 105},
                                      {165, 140, 110},
                                      {140, 150, 155}});
    mesh.SetMaterial(Scaled(facade, 0.7), SemanticClass::kBuilding, Shading::kLit, Detail::kSmall);
    mesh.Box(footprint.pose, footprint.length - 0.6, footprint.width - 0.6, height, height + 0.4);
    ranges.small = mesh.vertices().size() - ranges.first;
    mesh.SetMaterial(facade, SemanticClass::kBuilding);
    auto at = [&](double x, double y, double z) { return P(b.row.ToWorld({x, y}), z); };
    const Vec2 forward = b.row.Forward(), left = b.row.Left();
    // End walls, above the neighbour.
    if (before < height) {
      mesh.Wall(b.row.ToWorld({b.x0, b.y1}), b.row.ToWorld({b.x0, b.y0}), -forward, before, height);
    }
    if (after < height) {
      mesh.Wall(b.row.ToWorld({b.x1, b.y0}), b.row.ToWorld({b.x1, b.y1}), forward, after, height);
    }
    // Side walls, with a vertex where a lower neighbour's roof meets their ends.
    for (const double y : {b.y0, b.y1}) {
      std::vector<Point3> rim{at(b.x0, y, 0.0), at(b.x1, y, 0.0)};
      if (after > 0.0 && after < height) rim.push_back(at(b.x1, y, after));
      rim.push_back(at(b.x1, y, height));
      rim.push_back(at(b.x0, y, height));
      if (before > 0.0 && before < height) rim.push_back(at(b.x0, y, before));
      const Vec2 normal = y > b.y0 ? left : -left;
      mesh.Fan(rim, {normal.x, normal.y, 0.0});
    }
    mesh.Quad(at(b.x0, b.y0, height), at(b.x1, b.y0, height), at(b.x1, b.y1, height),
              at(b.x0, b.y1, height));
    AddOccluder(b, height);
    Windows(footprint, b.floors, before, after);
    ranges.count = mesh.vertices().size() - ranges.first;
    ranges.windows_count = window_mesh_.vertices().size() - ranges.windows_first;
    building_ranges_.push_back(ranges);
  }

  // One window band per floor and face; some glow at night. An end face (its start or end
  // along the street) has panes only above the neighbour it abuts there (`before`, `after`).
  // The panes are emitted face by face, so that each face is one draw range that a camera
  // behind its plane leaves out; which pane is lit is drawn floor by floor as before, so that
  // the town placed after the windows is unchanged.
  void Windows(const Footprint& footprint, double floors, double before, double after) {
    MeshBuilder& mesh = window_mesh_;
    const Pose2& pose = footprint.pose;
    struct Face {
      double along, across;  // half extents: along the face, and the face's offset
      Vec2 axis, normal;     // local
    };
    const double hl = 0.5 * footprint.length;
    const double hw = 0.5 * footprint.width;
    const Face faces[4] = {{hl, hw + 0.03, {1, 0}, {0, 1}},
                           {hl, hw + 0.03, {-1, 0}, {0, -1}},
                           {hw, hl + 0.03, {0, -1}, {1, 0}},
                           {hw, hl + 0.03, {0, 1}, {-1, 0}}};
    // 2.4 m bays centred on the face, glazed kBaysPerPane bays a pane.
    auto bays_of = [](const Face& face) {
      return static_cast<int>((2.0 * face.along - 1.0) / 2.4);
    };
    std::vector<bool> lit;
    for (int floor = 0; floor < static_cast<int>(floors); ++floor) {
      for (const Face& face : faces) {
        const int bays = bays_of(face);
        for (int bay = 0; bay < bays; bay += kBaysPerPane) {
          const int last = std::min(bay + kBaysPerPane, bays) - 1;
          lit.push_back(random_.Uniform(0.0, 1.0) < 0.4);
          // One draw per bay as before.
          for (int other = bay + 1; other <= last; ++other) (void)random_.Uniform(0.0, 1.0);
        }
      }
    }
    std::size_t panes_per_floor = 0;
    for (const Face& face : faces)
      panes_per_floor += (bays_of(face) + kBaysPerPane - 1) / kBaysPerPane;
    std::size_t face_first = 0;  // the face's first pane within a floor
    for (const Face& face : faces) {
      const int bays = bays_of(face);
      const double neighbour = face.normal.x > 0.5 ? after : face.normal.x < -0.5 ? before : 0.0;
      const Vec2 c = face.normal * face.across;
      for (int floor = 0; floor < static_cast<int>(floors); ++floor) {
        // Panes as tall as 1.4 m windows in 2.4 m bays would have the same glass (and light at
        // night): 1.3 m * 1.4 / 2.4.
        const double z0 = floor * 3.2 + 1.3;
        const double z1 = z0 + 0.76;
        if (z0 < neighbour) continue;
        std::size_t pane = static_cast<std::size_t>(floor) * panes_per_floor + face_first;
        for (int bay = 0; bay < bays; bay += kBaysPerPane, ++pane) {
          const int last = std::min(bay + kBaysPerPane, bays) - 1;
          const double from = (bay - 0.5 * (bays - 1)) * 2.4 - 0.7;
          const double to = (last - 0.5 * (bays - 1)) * 2.4 + 0.7;
          mesh.SetMaterial(kGlass, SemanticClass::kBuilding,
                           lit[pane] ? Shading::kWindow : Shading::kLit);
          const Vec2 a = pose.ToWorld(c + face.axis * from);
          const Vec2 b = pose.ToWorld(c + face.axis * to);
          mesh.Quad(P(b, z0), P(a, z0), P(a, z1), P(b, z1));  // wound to face out
        }
      }
      face_first += static_cast<std::size_t>((bays + kBaysPerPane - 1) / kBaysPerPane);
    }
  }

  void StreetFurniture() {
    MeshBuilder& mesh = At(kObjects);
    for (const routes::Lane& lane : network_.lanes()) {
      if (lane.type != routes::LaneType::kSidewalk || lane.internal || lane.length < 10.0) {
        continue;
      }
      const double half = 0.5 * lane.width;
      for (double s = random_.Uniform(4.0, 10.0); s < lane.length - 4.0;
           s += random_.Uniform(12.0, 20.0)) {
        const Pose2 at = PoseAt(lane.shape, s);
        if (random_.Uniform(0.0, 1.0) < 0.6) {
          // A tree at the outer edge of the sidewalk.
          const Pose2 trunk{at.ToWorld({0.0, -(half - 0.45)}), at.heading};
          const double height = random_.Uniform(4.5, 7.0);
          const double crown = random_.Uniform(2.2, 3.2);
          mesh.SetMaterial({85, 65, 45}, SemanticClass::kVegetation, Shading::kLit, Detail::kSmall);
          mesh.Box(trunk, 0.3, 0.3, kKerbHeight, height - crown + 0.3, false);  // top in crown
          const Rgb leaves = Pick(random_, {{60, 100, 45}, {75, 115, 50}, {55, 90, 50}});
          mesh.SetMaterial(leaves, SemanticClass::kVegetation);
          const Pose2 top{trunk.position, at.heading + random_.Uniform(0.0, 1.5)};
          mesh.Box(top, crown, crown, height - crown, height);
          mesh.SetMaterial(Scaled(leaves, 1.15), SemanticClass::kVegetation);
          mesh.Box({trunk.position, top.heading + 0.785}, 0.7 * crown, 0.7 * crown, height,
                   height + 0.6);
        } else {
          // A street lamp at the kerb, its arm over the road. Pole, arm and head are all
          // about kThinSize across: a thin feature for the levels of detail.
          MeshBuilder& lamp = At(kDetail);
          const Pose2 pole{at.ToWorld({0.0, half - 0.35}), at.heading};
          lamp.SetMaterial(kPoleGrey, SemanticClass::kPole, Shading::kLit, Detail::kThin);
          lamp.Box(pole, 0.16, 0.16, kKerbHeight, 6.6);
          lamp.LocalBox(pole, 0.0, 0.8, 0.1, 1.6, 6.45, 6.55);
          lamp.SetMaterial({200, 200, 190}, SemanticClass::kPole, Shading::kNightGlow,
                           Detail::kThin);
          lamp.LocalBox(pole, 0.0, 1.45, 0.3, 0.6, 6.3, 6.45);
          // Its pool of light, just above the sidewalk so that the kerb does not cut it.
          LightPool(At(kLight), pole.ToWorld({0.0, 1.45}), 8.0, {72, 56, 34}, kKerbHeight + 0.02);
        }
      }
    }
  }

  // The terrain, one quad per tile, except that no ground is drawn under the roads' own
  // rectangles (a whole depth-rejected layer under much of each picture's lower half).
  // Watertight: a tile with cut-outs is a grid whose lines are its own cut-outs' edges, and
  // every piece on a tile's border takes the points where its neighbour's lines meet the
  // shared edge too (fanned), so that no vertex lies on another piece's edge (lines through a
  // whole tile column and row, as before the fifth round, cost twice the triangles); the
  // cut-outs lie under road
  // surface, and a wall (skirt) round each from the ground up to the road stops every ray that
  // would pass under the road's edge into the hole.
  void Ground() {
    double min_x = 1e300, min_y = 1e300, max_x = -1e300, max_y = -1e300;
    for (const routes::Lane& lane : network_.lanes()) {
      for (const Vec2 p : lane.shape) {
        min_x = std::min(min_x, p.x);
        min_y = std::min(min_y, p.y);
        max_x = std::max(max_x, p.x);
        max_y = std::max(max_y, p.y);
      }
    }
    if (min_x > max_x) return;
    const double x0 = std::floor((min_x - kGroundMargin) / kTileSize) * kTileSize;
    const double y0 = std::floor((min_y - kGroundMargin) / kTileSize) * kTileSize;
    const long columns = static_cast<long>(std::ceil((max_x + kGroundMargin - x0) / kTileSize));
    const long rows = static_cast<long>(std::ceil((max_y + kGroundMargin - y0) / kTileSize));
    // Each cut-out kCutMargin inside the road's edge, so that its skirt, up to the road
    // surface, meets that surface inside it rather than along its edge.
    std::vector<Rect> cuts;
    for (Rect r : MergeRects(cuts_)) {
      r = {r.x0 + kCutMargin, r.y0 + kCutMargin, r.x1 - kCutMargin, r.y1 - kCutMargin, r.z};
      if (r.x1 - r.x0 > 0.5 && r.y1 - r.y0 > 0.5) cuts.push_back(r);
    }
    // Per tile, the cut-outs clipped to it and their edges inside it (x and y lines).
    std::map<std::pair<long, long>, std::vector<Rect>> clipped;
    std::map<std::pair<long, long>, std::vector<double>> xs, ys;
    for (const Rect& r : cuts) {
      const long i0 = std::max(0L, static_cast<long>(std::floor((r.x0 - x0) / kTileSize)));
      const long i1 = std::min(columns - 1, static_cast<long>(std::floor((r.x1 - x0) / kTileSize)));
      const long j0 = std::max(0L, static_cast<long>(std::floor((r.y0 - y0) / kTileSize)));
      const long j1 = std::min(rows - 1, static_cast<long>(std::floor((r.y1 - y0) / kTileSize)));
      for (long i = i0; i <= i1; ++i) {
        for (long j = j0; j <= j1; ++j) {
          const double tx0 = x0 + static_cast<double>(i) * kTileSize;
          const double ty0 = y0 + static_cast<double>(j) * kTileSize;
          Rect c{std::max(r.x0, tx0), std::max(r.y0, ty0), std::min(r.x1, tx0 + kTileSize),
                 std::min(r.y1, ty0 + kTileSize)};
          c.z = r.z;
          c.own = {c.y0 == r.y0, c.x1 == r.x1, c.y1 == r.y1, c.x0 == r.x0};
          if (c.x1 - c.x0 < 1e-6 || c.y1 - c.y0 < 1e-6) continue;
          clipped[{i, j}].push_back(c);
          for (const double x : {c.x0, c.x1}) {
            if (x > tx0 && x < tx0 + kTileSize) xs[{i, j}].push_back(x);
          }
          for (const double y : {c.y0, c.y1}) {
            if (y > ty0 && y < ty0 + kTileSize) ys[{i, j}].push_back(y);
          }
        }
      }
    }
    for (auto* lines : {&xs, &ys}) {
      for (auto& [index, v] : *lines) {
        std::sort(v.begin(), v.end());
        v.erase(std::unique(v.begin(), v.end()), v.end());
      }
    }
    auto cut = [&](long i, long j) { return clipped.count({i, j}) > 0; };
    auto lines_of = [](const std::map<std::pair<long, long>, std::vector<double>>& m, long i,
                       long j) {
      const auto it = m.find({i, j});
      return it == m.end() ? std::vector<double>{} : it->second;
    };
    MeshBuilder& mesh = At(kGround);
    mesh.SetMaterial(kGrass, SemanticClass::kTerrain);
    // Away from the roads, kGroundBlock x kGroundBlock tiles without cut-outs are one piece:
    // along a side whose neighbour is not such a block too, with every tile's corner and the
    // points where the neighbours' lines meet it, so that the pieces there meet it vertex to
    // vertex. Far off, a tile's quad covers a few pixels but costs a triangle's set-up (half
    // the ground's triangles lay beyond 150 m).
    auto plain_block = [&](long bi, long bj) {
      if (bi < 0 || bj < 0 || (bi + 1) * kGroundBlock > columns || (bj + 1) * kGroundBlock > rows) {
        return false;
      }
      for (long i = bi * kGroundBlock; i < (bi + 1) * kGroundBlock; ++i) {
        for (long j = bj * kGroundBlock; j < (bj + 1) * kGroundBlock; ++j) {
          if (cut(i, j)) return false;
        }
      }
      return true;
    };
    for (long bi = 0; bi * kGroundBlock < columns; ++bi) {
      for (long bj = 0; bj * kGroundBlock < rows; ++bj) {
        if (!plain_block(bi, bj)) continue;
        const double size = kGroundBlock * kTileSize;
        const double bx0 = x0 + static_cast<double>(bi) * size;
        const double by0 = y0 + static_cast<double>(bj) * size;
        std::vector<Point3> rim;
        // From corner (cx, cy) along (dx, dy); the tiles outside it along that side start at
        // (i, j) and go on by (di, dj).
        auto side = [&](double cx, double cy, double dx, double dy, long i, long j, long di,
                        long dj, bool block) {
          for (long k = 0; k < (block ? 1 : kGroundBlock); ++k) {
            const double t = static_cast<double>(k) * kTileSize;
            rim.push_back({cx + dx * t, cy + dy * t, kGroundZ});
            if (block) continue;
            // The neighbour's lines across this edge, in the side's direction.
            std::vector<double> at = lines_of(dx != 0.0 ? xs : ys, i + k * di, j + k * dj);
            if (dx < 0.0 || dy < 0.0) std::reverse(at.begin(), at.end());
            for (const double v : at) {
              rim.push_back(dx != 0.0 ? Point3{v, cy, kGroundZ} : Point3{cx, v, kGroundZ});
            }
          }
        };
        const long i0 = bi * kGroundBlock, j0 = bj * kGroundBlock, n = kGroundBlock;
        side(bx0, by0, 1.0, 0.0, i0, j0 - 1, 1, 0, plain_block(bi, bj - 1));
        side(bx0 + size, by0, 0.0, 1.0, i0 + n, j0, 0, 1, plain_block(bi + 1, bj));
        side(bx0 + size, by0 + size, -1.0, 0.0, i0 + n - 1, j0 + n, -1, 0, plain_block(bi, bj + 1));
        side(bx0, by0 + size, 0.0, -1.0, i0 - 1, j0 + n - 1, 0, -1, plain_block(bi - 1, bj));
        if (rim.size() == 4) {
          mesh.Quad(rim[0], rim[1], rim[2], rim[3]);
          continue;
        }
        const Point3 centre{bx0 + 0.5 * size, by0 + 0.5 * size, kGroundZ};
        for (std::size_t k = 0; k < rim.size(); ++k) {
          mesh.Triangle(centre, rim[k], rim[(k + 1) % rim.size()]);
        }
      }
    }
    for (long i = 0; i < columns; ++i) {
      for (long j = 0; j < rows; ++j) {
        const double tx0 = x0 + static_cast<double>(i) * kTileSize;
        const double ty0 = y0 + static_cast<double>(j) * kTileSize;
        const double tx1 = tx0 + kTileSize, ty1 = ty0 + kTileSize;
        ground_.Add(static_cast<float>(tx0), static_cast<float>(ty0), static_cast<float>(kGroundZ));
        ground_.Add(static_cast<float>(tx1), static_cast<float>(ty1), static_cast<float>(kGroundZ));
        if (plain_block(i / kGroundBlock, j / kGroundBlock)) continue;
        // Where the neighbours' lines meet this tile's edges: below, right, above, left.
        const std::vector<double> below = lines_of(xs, i, j - 1), right = lines_of(ys, i + 1, j),
                                  above = lines_of(xs, i, j + 1), left = lines_of(ys, i - 1, j);
        // A piece of ground from (ax, ay) to (bx, by): a quad, or fanned through the points of
        // `below` ... `left` that lie inside those of its sides that are on the tile's border.
        auto piece = [&](double ax, double ay, double bx, double by) {
          std::vector<Point3> rim;
          auto side = [&](Point3 from, bool border, const std::vector<double>& at, bool x,
                          bool down) {
            rim.push_back(from);
            if (!border) return;
            const double lo = x ? std::min(ax, bx) : std::min(ay, by);
            const double hi = x ? std::max(ax, bx) : std::max(ay, by);
            const std::size_t first = rim.size();
            for (const double v : at) {
              if (v <= lo || v >= hi) continue;
              rim.push_back(x ? Point3{v, from.y, kGroundZ} : Point3{from.x, v, kGroundZ});
            }
            if (down) std::reverse(rim.begin() + static_cast<std::ptrdiff_t>(first), rim.end());
          };
          side({ax, ay, kGroundZ}, ay == ty0, below, true, false);
          side({bx, ay, kGroundZ}, bx == tx1, right, false, false);
          side({bx, by, kGroundZ}, by == ty1, above, true, true);
          side({ax, by, kGroundZ}, ax == tx0, left, false, true);
          if (rim.size() == 4) {
            mesh.Quad(rim[0], rim[1], rim[2], rim[3]);
            return;
          }
          const Point3 centre{0.5 * (ax + bx), 0.5 * (ay + by), kGroundZ};
          for (std::size_t k = 0; k < rim.size(); ++k) {
            mesh.Triangle(centre, rim[k], rim[(k + 1) % rim.size()]);
          }
        };
        if (!cut(i, j)) {
          // An uncut tile: one quad, or a fan through the lines of its cut neighbours.
          piece(tx0, ty0, tx1, ty1);
          continue;
        }
        std::vector<double> gx = lines_of(xs, i, j), gy = lines_of(ys, i, j);
        gx.insert(gx.begin(), tx0);
        gx.push_back(tx1);
        gy.insert(gy.begin(), ty0);
        gy.push_back(ty1);
        const std::vector<Rect>& holes = clipped[{i, j}];
        for (std::size_t a = 0; a + 1 < gx.size(); ++a) {
          for (std::size_t b = 0; b + 1 < gy.size(); ++b) {
            const double cx = 0.5 * (gx[a] + gx[a + 1]), cy = 0.5 * (gy[b] + gy[b + 1]);
            const bool hole = std::any_of(holes.begin(), holes.end(), [&](const Rect& h) {
              return cx > h.x0 && cx < h.x1 && cy > h.y0 && cy < h.y1;
            });
            if (!hole) piece(gx[a], gy[b], gx[a + 1], gy[b + 1]);
          }
        }
        // Skirts: each hole's walls face out of it, from the ground up to the road (not where
        // it goes on into the next tile).
        for (const Rect& h : holes) {
          const Vec2 c[4] = {{h.x0, h.y0}, {h.x1, h.y0}, {h.x1, h.y1}, {h.x0, h.y1}};
          const Vec2 n[4] = {{0, -1}, {1, 0}, {0, 1}, {-1, 0}};
          for (std::size_t k = 0; k < 4; ++k) {
            if (h.own[k]) mesh.Wall(c[k], c[(k + 1) % 4], n[k], kGroundZ, h.z);
          }
        }
      }
    }
  }

  // Sorts triangles into tiles (by centroid), layers in order within each tile.
  StaticScene Tiled() {
    struct Key {
      long tx, ty;
      int layer;
      bool operator<(const Key& o) const {
        return std::tie(tx, ty, layer) < std::tie(o.tx, o.ty, o.layer);
      }
    };
    std::map<Key, std::vector<Vertex>> buckets;
    for (int layer = 0; layer < kLayerCount; ++layer) {
      const std::vector<Vertex>& v = layers_[layer].vertices();
      for (std::size_t i = 0; i + 2 < v.size(); i += 3) {
        const double cx = (v[i].x + v[i + 1].x + v[i + 2].x) / 3.0;
        const double cy = (v[i].y + v[i + 1].y + v[i + 2].y) / 3.0;
        const Key key{static_cast<long>(std::floor(cx / kTileSize)),
                      static_cast<long>(std::floor(cy / kTileSize)), layer};
        auto& bucket = buckets[key];
        bucket.insert(bucket.end(), v.begin() + static_cast<std::ptrdiff_t>(i),
                      v.begin() + static_cast<std::ptrdiff_t>(i + 3));
      }
    }
    StaticScene scene;
    scene.occluders = occluders_;
    scene.ground = ground_;
    // Each tile: its thin features, then its small ones, then the rest, layers in order within
    // each (painted lines are all thin).
    auto detail_of = [](const Key& key, const Vertex& v) {
      return key.layer == kMarkings ? Detail::kThin : v.detail;
    };
    for (auto first = buckets.begin(); first != buckets.end();) {
      auto end = first;
      while (end != buckets.end() && end->first.tx == first->first.tx &&
             end->first.ty == first->first.ty) {
        ++end;
      }
      // Two ranges per tile: its objects (trees), then the flat rest (roads, paint, sidewalks,
      // ground), whose low box nearer buildings hide far more often than the tile's whole box.
      for (const bool objects : {true, false}) {
        DrawRange tile{scene.vertices.size(), 0, {}};
        for (const Detail detail : {Detail::kThin, Detail::kSmall, Detail::kAny}) {
          for (auto it = first; it != end; ++it) {
            const auto& [key, vertices] = *it;
            if (key.layer == kDetail || key.layer == kLight) continue;
            if ((key.layer == kObjects) != objects) continue;
            for (std::size_t i = 0; i + 2 < vertices.size(); i += 3) {
              if (detail_of(key, vertices[i]) != detail) continue;
              for (std::size_t k = i; k < i + 3; ++k) {
                scene.vertices.push_back(vertices[k]);
                scene.vertices.back().detail = detail;
                tile.bounds.Add(vertices[k].x, vertices[k].y, vertices[k].z);
              }
              tile.count += 3;
              if (detail == Detail::kThin) tile.thin += 3;
              if (detail == Detail::kSmall) tile.small += 3;
            }
          }
        }
        if (tile.count > 0) (objects ? scene.tile_objects : scene.tiles).push_back(tile);
      }
      first = end;
    }
    for (const auto& [key, vertices] : buckets) {
      if (key.layer != kDetail) continue;
      // Thin features (the lamps) first, as in the other tiles.
      DrawRange tile{scene.vertices.size(), vertices.size(), {}};
      for (const bool thin : {true, false}) {
        for (std::size_t i = 0; i + 2 < vertices.size(); i += 3) {
          if ((vertices[i].detail == Detail::kThin) != thin) continue;
          for (std::size_t k = i; k < i + 3; ++k) {
            tile.bounds.Add(vertices[k].x, vertices[k].y, vertices[k].z);
            scene.vertices.push_back(vertices[k]);
          }
          if (thin) tile.thin += 3;
        }
      }
      scene.detail_tiles.push_back(tile);
    }
    const std::vector<Vertex>& walls = building_mesh_.vertices();
    const std::vector<Vertex>& panes = window_mesh_.vertices();
    for (const BuildingRanges& b : building_ranges_) {
      DrawRange building{scene.vertices.size(), b.count, {}};
      building.small = b.small;
      for (std::size_t i = b.first; i < b.first + b.count; ++i) {
        Vertex vertex = walls[i];
        vertex.detail = i < b.first + b.small ? Detail::kSmall : Detail::kAny;
        building.bounds.Add(vertex.x, vertex.y, vertex.z);
        scene.vertices.push_back(vertex);
      }
      scene.buildings.push_back(building);
      // Its windows, a range per face (the panes of a face share their normal and plane).
      const std::size_t end = b.windows_first + b.windows_count;
      for (std::size_t i = b.windows_first; i < end;) {
        const Vertex& v = panes[i];
        DrawRange windows{scene.vertices.size(), 0, {}};
        windows.facing = {v.nx, v.ny, v.nz, v.nx * v.x + v.ny * v.y + v.nz * v.z};
        for (; i < end && panes[i].nx == v.nx && panes[i].ny == v.ny && panes[i].nz == v.nz; ++i) {
          windows.bounds.Add(panes[i].x, panes[i].y, panes[i].z);
          scene.vertices.push_back(panes[i]);
          ++windows.count;
        }
        scene.detail_tiles.push_back(windows);
      }
    }
    for (const auto& [key, vertices] : buckets) {
      if (key.layer != kLight) continue;
      DrawRange tile{scene.vertices.size(), vertices.size(), {}};
      for (const Vertex& vertex : vertices) tile.bounds.Add(vertex.x, vertex.y, vertex.z);
      scene.vertices.insert(scene.vertices.end(), vertices.begin(), vertices.end());
      scene.light_tiles.push_back(tile);
    }
    return scene;
  }

  const routes::RoadNetwork& network_;
  RandomStream random_;
  MeshBuilder layers_[kLayerCount];
  std::vector<Footprint> buildings_;
  std::vector<Rect> cuts_;  ///< Road surface under which no ground is drawn.
  struct BuildingRanges {
    std::size_t first{0}, count{0}, small{0};        // of building_mesh_
    std::size_t windows_first{0}, windows_count{0};  // of window_mesh_
  };
  MeshBuilder building_mesh_, window_mesh_;
  std::vector<BuildingRanges> building_ranges_;
  std::vector<Occluder> occluders_;
  Bounds ground_;
};

// ---- Per-frame objects ----

Rgb VehicleColour(ActorId id) {
  static constexpr Rgb kPaints[] = {{180, 30, 30},   {30, 60, 150}, {200, 200, 205}, {25, 25, 28},
                                    {120, 125, 130}, {30, 110, 60}, {215, 170, 40},  {90, 40, 110},
                                    {240, 240, 240}, {150, 75, 35}};
  return kPaints[MixSeed(0xCA5, id.value) % std::size(kPaints)];
}

Rgb ClothesColour(ActorId id, std::uint64_t part) {
  static constexpr Rgb kClothes[] = {{40, 40, 60}, {120, 30, 30}, {30, 80, 120},  {200, 190, 170},
                                     {60, 90, 50}, {30, 30, 30},  {180, 120, 40}, {100, 100, 110}};
  return kClothes[MixSeed(part, id.value) % std::size(kClothes)];
}

// A vehicle lamp: one upright quad `x` metres along the frame (facing forward where x > 0, back
// where x < 0), `width` wide round y = cy. The thin box it replaces showed little more than
// this face but cost five faces of per-triangle rasteriser work.
void Lamp(MeshBuilder& mesh, const Pose2& frame, double x, double cy, double width, double z0,
          double z1) {
  const Vec2 a = frame.ToWorld({x, cy - 0.5 * width});
  const Vec2 b = frame.ToWorld({x, cy + 0.5 * width});
  mesh.Wall(a, b, frame.Forward() * (x > 0.0 ? 1.0 : -1.0), z0, z1);
}

// A wheel: a box of `diameter` x `diameter` standing on the road, `width` wide, at (cx, cy) in
// the frame, without its top face, which lies inside the body above it.
void Wheel(MeshBuilder& mesh, const Pose2& frame, double cx, double cy, double diameter,
           double width) {
  mesh.LocalBox(frame, cx, cy, diameter, width, 0.0, diameter, false);
}

// Beacons on the roof of an emergency vehicle with its lights on: red and blue, swapping
// every 5 ticks.
void Beacons(MeshBuilder& mesh, const Pose2& pose, double x, double width, double top,
             SemanticClass cls, std::uint64_t frame) {
  const bool phase = (frame / 5) % 2 == 0;
  mesh.SetMaterial(phase ? Rgb{255, 20, 20} : Rgb{30, 60, 255}, cls, Shading::kEmissive);
  mesh.LocalBox(pose, x, 0.25 * width, 0.25, 0.4, top, top + 0.16);
  mesh.SetMaterial(phase ? Rgb{30, 60, 255} : Rgb{255, 20, 20}, cls, Shading::kEmissive);
  mesh.LocalBox(pose, x, -0.25 * width, 0.25, 0.4, top, top + 0.16);
}

// A vehicle's solid box (centred `cx` ahead of the pose, `length` x `width`, from `z0` to
// `z1`) as an occluder, when `out` is given.
void BodyOccluder(std::vector<Occluder>* out, const Pose2& pose, double cx, double length,
                  double width, double z0, double z1) {
  if (out == nullptr) return;
  Occluder occluder;
  occluder.base = static_cast<float>(z0);
  occluder.height = static_cast<float>(z1);
  const double hl = 0.5 * length, hw = 0.5 * width;
  const Vec2 local[4] = {{cx - hl, -hw}, {cx + hl, -hw}, {cx + hl, hw}, {cx - hl, hw}};
  for (std::size_t k = 0; k < 4; ++k) {
    const Vec2 w = pose.ToWorld(local[k]);
    occluder.corners[k] = {static_cast<float>(w.x), static_cast<float>(w.y)};
  }
  out->push_back(occluder);
}

void Car(MeshBuilder& mesh, const ActorView& actor, SemanticClass cls, std::uint64_t frame,
         bool beacons, std::vector<Occluder>* occluders) {
  // An open door is part of the footprint: the body is the rest, shifted away from it.
  const double door = actor.door != DoorSide::kNone ? std::max(actor.door_extent, 0.0) : 0.0;
  const double side = actor.door == DoorSide::kLeft ? 1.0 : -1.0;
  const double w = std::max(actor.width - door, 0.8);
  const Pose2 pose{actor.pose.ToWorld({0.0, -side * 0.5 * door}), actor.pose.heading};
  const double l = actor.length;
  // Heights scale with the actor's (1.5 m is a saloon's roof).
  const double k = std::clamp(actor.height / 1.5, 0.7, 2.2);
  const Rgb paint =
      actor.subtype == ActorSubtype::kEmergency ? Rgb{235, 235, 235} : VehicleColour(actor.id);
  mesh.SetMaterial(kTyre, cls);
  for (const double fx : {0.5 * l - 0.85, -(0.5 * l - 0.85)}) {
    for (const double fy : {0.5 * w - 0.14, -(0.5 * w - 0.14)}) {
      Wheel(mesh, pose, fx, fy, 0.64, 0.26);
    }
  }
  mesh.SetMaterial(paint, cls);
  mesh.LocalBox(pose, 0.0, 0.0, l, w - 0.04, 0.28, 0.98 * k);
  BodyOccluder(occluders, pose, 0.0, l, w - 0.04, 0.28, 0.98 * k);
  mesh.SetMaterial(kGlass, cls);
  const double cabin = actor.subtype == ActorSubtype::kVan ? 0.75 : 0.5;
  mesh.LocalBox(pose, -0.06 * l, 0.0, cabin * l, w - 0.18, 0.98 * k, 1.40 * k);
  BodyOccluder(occluders, pose, -0.06 * l, cabin * l, w - 0.18, 0.98 * k, 1.40 * k);
  mesh.SetMaterial(paint, cls);
  mesh.LocalBox(pose, -0.07 * l, 0.0, (cabin - 0.06) * l, w - 0.22, 1.40 * k, 1.48 * k);
  if (door > 0.0) {
    // The front door, swung open about its front edge.
    mesh.LocalBox(pose, 0.12 * l - 0.35, side * (0.5 * w + 0.5 * door), 0.08, door, 0.35, 1.3 * k);
  }
  if (beacons) Beacons(mesh, pose, -0.07 * l, w, 1.48 * k, cls, frame);
  // Head lamps glow at night; tail lamps are bright while the car stands (held on its brakes).
  mesh.SetMaterial({225, 225, 210}, cls, Shading::kNightGlow);
  for (const double fy : {0.5 * w - 0.38, -(0.5 * w - 0.38)}) {
    Lamp(mesh, pose, 0.5 * l + 0.02, fy, 0.34, 0.68, 0.84);
  }
  const bool braking = Norm(actor.velocity) < 0.5;
  if (braking) {
    mesh.SetMaterial({255, 25, 20}, cls, Shading::kEmissive);
  } else {
    mesh.SetMaterial({130, 15, 12}, cls, Shading::kNightGlow);
  }
  for (const double fy : {0.5 * w - 0.3, -(0.5 * w - 0.3)}) {
    Lamp(mesh, pose, -(0.5 * l + 0.02), fy, 0.3, 0.74, 0.9);
  }
}

void LargeVehicle(MeshBuilder& mesh, const ActorView& actor, bool bus, std::uint64_t frame,
                  bool beacons, std::vector<Occluder>* occluders) {
  const Pose2& pose = actor.pose;
  const double l = actor.length;
  const double w = actor.width;
  const SemanticClass cls = bus ? SemanticClass::kBus : SemanticClass::kTruck;
  mesh.SetMaterial(kTyre, cls);
  for (const double fx : {0.5 * l - 1.4, -(0.5 * l - 1.6), -(0.5 * l - 2.9)}) {
    for (const double fy : {0.5 * w - 0.2, -(0.5 * w - 0.2)}) {
      Wheel(mesh, pose, fx, fy, 1.0, 0.34);
    }
  }
  const Rgb paint = VehicleColour(actor.id);
  if (bus) {
    mesh.SetMaterial(paint, cls);
    mesh.LocalBox(pose, 0.0, 0.0, l, w, 0.35, 3.1);
    BodyOccluder(occluders, pose, 0.0, l, w, 0.35, 3.1);
    mesh.SetMaterial(kGlass, cls, Shading::kWindow);
    mesh.LocalBox(pose, 0.1, 0.0, l - 0.4, w + 0.04, 1.5, 2.5);
  } else {
    mesh.SetMaterial(paint, cls);
    mesh.LocalBox(pose, 0.5 * l - 1.15, 0.0, 2.3, w, 0.5, 2.8);
    BodyOccluder(occluders, pose, 0.5 * l - 1.15, 2.3, w, 0.5, 2.8);
    mesh.SetMaterial(kGlass, cls);
    mesh.LocalBox(pose, 0.5 * l - 0.6, 0.0, 1.24, w + 0.02, 1.7, 2.6);
    mesh.SetMaterial({210, 210, 205}, cls);
    mesh.LocalBox(pose, -1.2, 0.0, l - 2.5, w, 0.9, 3.6);
    BodyOccluder(occluders, pose, -1.2, l - 2.5, w, 0.9, 3.6);
  }
  if (beacons) Beacons(mesh, pose, 0.5 * l - 1.15, w, bus ? 3.1 : 2.8, cls, frame);
  mesh.SetMaterial({225, 225, 210}, cls, Shading::kNightGlow);
  for (const double fy : {0.5 * w - 0.35, -(0.5 * w - 0.35)}) {
    Lamp(mesh, pose, 0.5 * l + 0.03, fy, 0.3, 0.7, 0.9);
  }
  mesh.SetMaterial({130, 15, 12}, cls, Shading::kNightGlow);
  for (const double fy : {0.5 * w - 0.3, -(0.5 * w - 0.3)}) {
    Lamp(mesh, pose, -(0.5 * l + 0.03), fy, 0.3, 0.8, 1.0);
  }
}

void Person(MeshBuilder& mesh, const Pose2& pose, ActorId id, SemanticClass cls, double base) {
  mesh.SetMaterial(ClothesColour(id, 1), cls);
  if (base == 0.0) {
    // Legs, their tops under the torso.
    for (const double fy : {0.1, -0.1}) mesh.LocalBox(pose, 0.0, fy, 0.18, 0.15, 0.0, 0.86, false);
  } else {
    for (const double fy : {0.13, -0.13}) {
      mesh.LocalBox(pose, 0.1, fy, 0.16, 0.12, base - 0.45, base + 0.05);
    }
  }
  const double hip = base == 0.0 ? 0.86 : base;
  // Torso and arms, one colour, as one box: the arms hung 1 cm off the torso, a gap no camera
  // resolves, and cost two boxes of small triangles.
  mesh.SetMaterial(ClothesColour(id, 2), cls);
  mesh.LocalBox(pose, 0.0, 0.0, 0.24, 0.64, hip, hip + 0.6);
  static constexpr Rgb kSkin[] = {{225, 185, 150}, {170, 120, 85}, {110, 75, 50}};
  mesh.SetMaterial(kSkin[MixSeed(3, id.value) % std::size(kSkin)], cls);
  mesh.LocalBox(pose, 0.0, 0.0, 0.2, 0.18, hip + 0.64, hip + 0.9);
}

void Bicycle(MeshBuilder& mesh, const ActorView& actor, SemanticClass cls) {
  const Pose2& pose = actor.pose;
  const double tyre = cls == SemanticClass::kMotorcycle ? 0.14 : 0.05;
  mesh.SetMaterial(kTyre, cls);
  for (const double fx : {0.52, -0.52}) mesh.LocalBox(pose, fx, 0.0, 0.66, tyre, 0.0, 0.66);
  mesh.SetMaterial(VehicleColour(actor.id), cls);
  if (cls == SemanticClass::kMotorcycle) mesh.LocalBox(pose, 0.0, 0.0, 0.9, 0.3, 0.35, 0.8);
  mesh.LocalBox(pose, 0.0, 0.0, 1.0, 0.06, 0.45, 0.75);
  mesh.LocalBox(pose, 0.45, 0.0, 0.06, 0.5, 0.95, 1.0);
  Person(mesh, {pose.ToWorld({-0.12, 0.0}), pose.heading}, actor.id, SemanticClass::kRider, 0.9);
}

// Vehicles by subtype; plain kCar (the default) by size, for sources that give no subtype.
void Vehicle(MeshBuilder& mesh, const ActorView& actor, std::uint64_t frame,
             std::vector<Occluder>* occluders) {
  const bool beacons = actor.subtype == ActorSubtype::kEmergency && actor.lights_on;
  switch (actor.subtype) {
    case ActorSubtype::kBus:
      LargeVehicle(mesh, actor, true, frame, beacons, occluders);
      return;
    case ActorSubtype::kTruck:
      LargeVehicle(mesh, actor, false, frame, beacons, occluders);
      return;
    case ActorSubtype::kBicycle:
      Bicycle(mesh, actor, SemanticClass::kBicycle);
      return;
    case ActorSubtype::kMotorbike:
      Bicycle(mesh, actor, SemanticClass::kMotorcycle);
      return;
    case ActorSubtype::kEmergency:
      if (actor.length >= 7.0) {
        LargeVehicle(mesh, actor, false, frame, beacons, occluders);
      } else {
        Car(mesh, actor, SemanticClass::kCar, frame, beacons, occluders);
      }
      return;
    case ActorSubtype::kVan:
      Car(mesh, actor, SemanticClass::kCar, frame, false, occluders);
      return;
    default:
      break;
  }
  if (actor.length >= 10.0) {
    LargeVehicle(mesh, actor, true, frame, false, occluders);
  } else if (actor.length >= 7.0) {
    LargeVehicle(mesh, actor, false, frame, false, occluders);
  } else if (actor.length < 2.5) {
    Bicycle(mesh, actor, SemanticClass::kBicycle);
  } else {
    Car(mesh, actor, SemanticClass::kCar, frame, false, occluders);
  }
}

void Cone(MeshBuilder& mesh, const Pose2& pose, double height) {
  const double k = height / 0.7;
  mesh.SetMaterial({30, 30, 30}, SemanticClass::kStatic);
  mesh.Box(pose, 0.4 * k, 0.4 * k, 0.0, 0.04 * k);
  mesh.SetMaterial({240, 100, 20}, SemanticClass::kStatic);
  mesh.Box(pose, 0.3 * k, 0.3 * k, 0.04 * k, 0.32 * k);
  mesh.SetMaterial({235, 235, 235}, SemanticClass::kStatic);
  mesh.Box(pose, 0.22 * k, 0.22 * k, 0.32 * k, 0.46 * k);
  mesh.SetMaterial({240, 100, 20}, SemanticClass::kStatic);
  mesh.Box(pose, 0.14 * k, 0.14 * k, 0.46 * k, 0.7 * k);
}

void Barrier(MeshBuilder& mesh, const Pose2& pose, double length, double width, double height) {
  mesh.SetMaterial({220, 220, 220}, SemanticClass::kStatic);
  mesh.Box(pose, length, width, 0.0, 0.5 * height);
  mesh.SetMaterial({200, 30, 30}, SemanticClass::kStatic);
  mesh.Box(pose, length, width, 0.5 * height, height);
}

void Sign(MeshBuilder& mesh, const Pose2& pose, bool stop) {
  mesh.SetMaterial(kPoleGrey, SemanticClass::kPole);
  mesh.Box(pose, 0.08, 0.08, 0.0, 2.2);
  const Vec2 face = pose.ToWorld({0.06, 0.0});
  const Vec2 side = pose.Left();
  const Point3 n{std::cos(pose.heading), std::sin(pose.heading), 0.0};
  if (stop) {
    mesh.SetMaterial({190, 20, 25}, SemanticClass::kTrafficSign);
    const double r = 0.38;
    const double zc = 2.2;
    for (int i = 0; i < 8; ++i) {
      const double a0 = kPi / 8.0 + i * kPi / 4.0;
      const double a1 = a0 + kPi / 4.0;
      const Point3 c = P(face, zc);
      const Point3 p0 = P(face + side * (r * std::cos(a0)), zc + r * std::sin(a0));
      const Point3 p1 = P(face + side * (r * std::cos(a1)), zc + r * std::sin(a1));
      mesh.Triangle(c, p0, p1);
    }
  } else {
    mesh.SetMaterial({235, 190, 30}, SemanticClass::kTrafficSign);
    const double r = 0.45;
    mesh.Triangle(P(face, 2.2 + r), P(face + side * r, 2.2 - 0.5 * r),
                  P(face - side * r, 2.2 - 0.5 * r));
  }
  (void)n;
}

void StaticActor(MeshBuilder& mesh, const ActorView& actor, std::uint64_t frame,
                 std::vector<Occluder>* occluders) {
  switch (actor.subtype) {
    case ActorSubtype::kCone:
      Cone(mesh, actor.pose, std::clamp(actor.height, 0.3, 1.2));
      return;
    case ActorSubtype::kBarrier:
      Barrier(mesh, actor.pose, actor.length, actor.width, std::clamp(actor.height, 0.5, 2.0));
      return;
    case ActorSubtype::kWarningSign:
      Sign(mesh, actor.pose, false);
      return;
    case ActorSubtype::kParkedCar: {
      ActorView parked = actor;
      parked.velocity = {};
      Car(mesh, parked, SemanticClass::kCar, frame, false, occluders);
      return;
    }
    case ActorSubtype::kAccident:
      // Debris: two tilted-looking boxes of wreck and a dark patch.
      mesh.SetMaterial({70, 70, 75}, SemanticClass::kStatic);
      mesh.Box({actor.pose.position, actor.pose.heading + 0.4}, 0.6 * actor.length,
               0.6 * actor.width, 0.0, 0.5);
      mesh.SetMaterial({120, 40, 30}, SemanticClass::kStatic);
      mesh.Box({actor.pose.ToWorld({0.3 * actor.length, 0.2}), actor.pose.heading - 0.3}, 0.8, 0.6,
               0.0, 0.35);
      return;
    default:
      break;
  }
  if (actor.length * actor.width < 0.6) {
    Cone(mesh, actor.pose, 0.7);
  } else {
    Barrier(mesh, actor.pose, actor.length, actor.width, std::clamp(actor.height, 0.5, 2.0));
  }
}

void TrafficLight(MeshBuilder& mesh, const StopLine& line, SignalState state) {
  const Vec2 forward = UnitVector(line.lane_heading);
  const Vec2 right = -LeftNormal(forward);
  const Vec2 base = line.right + right * 1.0;
  const Pose2 pole{base, line.lane_heading};
  mesh.SetMaterial(kPoleGrey, SemanticClass::kPole);
  mesh.Box(pole, 0.16, 0.16, 0.0, 3.0, false);  // its top inside the housing
  mesh.SetMaterial(kHousing, SemanticClass::kTrafficLight);
  mesh.Box(pole, 0.32, 0.4, 3.0, 4.15);
  struct Lamp {
    SignalState state;
    Rgb on;
  };
  const Lamp lamps[3] = {{SignalState::kRed, {255, 30, 20}},
                         {SignalState::kYellow, {255, 190, 0}},
                         {SignalState::kGreen, {30, 255, 90}}};
  for (const Lamp& lamp : lamps) {
    const Point3 c = TrafficLightLampPosition(line, lamp.state);
    if (state == lamp.state) {
      mesh.SetMaterial(lamp.on, SemanticClass::kTrafficLight, Shading::kEmissive);
    } else {
      mesh.SetMaterial(kLampOff, SemanticClass::kTrafficLight);
    }
    // A square facing the oncoming traffic (against the lane heading).
    const Vec2 centre{c.x, c.y};
    const Vec2 half = right * 0.12;
    mesh.Quad(P(centre - half, c.z - 0.12), P(centre + half, c.z - 0.12),
              P(centre + half, c.z + 0.12), P(centre - half, c.z + 0.12));
  }
}

void Rain(const SceneSnapshot& snapshot, MeshBuilder& mesh) {
  const double amount = std::clamp(snapshot.weather.precipitation / 100.0, 0.0, 1.0);
  const int streaks = static_cast<int>(std::lround(700.0 * amount));
  if (streaks == 0) return;
  RandomStream random(MixSeed(snapshot.frame, "rain"));
  mesh.SetMaterial({175, 180, 190}, SemanticClass::kUnlabeled);
  const Vec2 wind = UnitVector(0.6) * (0.004 * snapshot.weather.wind_intensity);
  for (int i = 0; i < streaks; ++i) {
    const Vec2 at =
        snapshot.ego.pose.position + Vec2{random.Uniform(-14.0, 14.0), random.Uniform(-14.0, 14.0)};
    const double z = random.Uniform(0.0, 4.5);
    const double length = random.Uniform(0.3, 0.7);
    const Vec2 top = at + wind;
    const double hw = 0.004;
    mesh.Quad(P(at + Vec2{-hw, 0.0}, z), P(at + Vec2{hw, 0.0}, z),
              P(top + Vec2{hw, 0.0}, z + length), P(top + Vec2{-hw, 0.0}, z + length));
    mesh.Quad(P(at + Vec2{0.0, -hw}, z), P(at + Vec2{0.0, hw}, z),
              P(top + Vec2{0.0, hw}, z + length), P(top + Vec2{0.0, -hw}, z + length));
  }
}

// The pool of a vehicle's dipped headlights on the road ahead of `front` (the middle of its
// front bumper): bright near, fading out 28 m on, widening from the car's width to 9 m.
void HeadlightBeam(MeshBuilder& mesh, const Pose2& front, double width) {
  constexpr Rgb kNear{60, 58, 50};
  constexpr Rgb kMid{28, 27, 23};
  constexpr double kZ = 0.05;  // above the markings
  auto at = [&](double ahead, double half) { return P(front.ToWorld({ahead, half}), kZ); };
  const double w0 = 0.5 * width, w1 = 2.4, w2 = 4.5;
  mesh.SetMaterial(kMid, SemanticClass::kUnlabeled, Shading::kLightPool);
  // Near part: kNear at the bumper to kMid 9 m on; far part: kMid to black 28 m on.
  mesh.FadedQuad({at(1.0, -w0), at(9.0, -w1), at(9.0, w1), at(1.0, w0)},
                 {kNear, kMid, kMid, kNear});
  mesh.FadedQuad({at(9.0, -w1), at(28.0, -w2), at(28.0, w2), at(9.0, w1)},
                 {kMid, Rgb{}, Rgb{}, kMid});
}

void CloseRange(DynamicScene& out, MeshBuilder& mesh, std::size_t first) {
  DrawRange range{first, mesh.vertices().size() - first, {}};
  for (std::size_t i = first; i < mesh.vertices().size(); ++i) {
    const Vertex& v = mesh.vertices()[i];
    range.bounds.Add(v.x, v.y, v.z);
  }
  if (range.count > 0) out.objects.push_back(range);
}

}  // namespace

void Bounds::Add(float x, float y, float z) {
  min[0] = std::min(min[0], x);
  min[1] = std::min(min[1], y);
  min[2] = std::min(min[2], z);
  max[0] = std::max(max[0], x);
  max[1] = std::max(max[1], y);
  max[2] = std::max(max[2], z);
}

void MeshBuilder::Emit(const Point3& p, const Point3& n) {
  vertices_.push_back({static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z),
                       static_cast<float>(n.x), static_cast<float>(n.y), static_cast<float>(n.z),
                       colour_.r, colour_.g, colour_.b, static_cast<std::uint8_t>(shading_),
                       static_cast<std::uint8_t>(semantic_), detail_, 0, 0});
}

void MeshBuilder::Triangle(const Point3& a, const Point3& b, const Point3& c) {
  Point3 n = Normalised(CrossP(Sub(b, a), Sub(c, a)));
  if (n.z < -1e-6) n = {-n.x, -n.y, -n.z};  // flat surfaces face up; walls set their own
  Emit(a, n);
  Emit(b, n);
  Emit(c, n);
}

void MeshBuilder::Quad(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  Triangle(a, b, c);
  Triangle(a, c, d);
}

void MeshBuilder::FadedTriangle(const Point3& a, Rgb a_colour, const Point3& b, const Point3& c) {
  const Rgb rim = colour_;
  const Point3 up{0.0, 0.0, 1.0};
  colour_ = a_colour;
  Emit(a, up);
  colour_ = rim;
  Emit(b, up);
  Emit(c, up);
}

void MeshBuilder::FadedQuad(const std::array<Point3, 4>& p, const std::array<Rgb, 4>& colours) {
  const Rgb keep = colour_;
  const Point3 up{0.0, 0.0, 1.0};
  for (const int i : {0, 1, 2, 0, 2, 3}) {
    colour_ = colours[static_cast<std::size_t>(i)];
    Emit(p[static_cast<std::size_t>(i)], up);
  }
  colour_ = keep;
}

void MeshBuilder::LocalBox(const Pose2& frame, double cx, double cy, double length, double width,
                           double z0, double z1, bool top) {
  Box({frame.ToWorld({cx, cy}), frame.heading}, length, width, z0, z1, top);
}

void MeshBuilder::Wall(Vec2 a, Vec2 b, Vec2 normal, double z0, double z1) {
  const double n = Norm(normal);
  const Point3 nn{normal.x / n, normal.y / n, 0.0};
  EmitQuad({P(a, z0), P(b, z0), P(b, z1), P(a, z1)}, nn);
}

void MeshBuilder::Fan(const std::vector<Point3>& rim, const Point3& normal) {
  if (rim.size() == 4) {
    EmitQuad({rim[0], rim[1], rim[2], rim[3]}, normal);
    return;
  }
  Point3 centre{0.0, 0.0, 0.0};
  for (const Point3& p : rim) centre = {centre.x + p.x, centre.y + p.y, centre.z + p.z};
  const double n = static_cast<double>(rim.size());
  centre = {centre.x / n, centre.y / n, centre.z / n};
  for (std::size_t k = 0; k < rim.size(); ++k) {
    Emit(centre, normal);
    Emit(rim[k], normal);
    Emit(rim[(k + 1) % rim.size()], normal);
  }
}

void MeshBuilder::EmitQuad(const std::array<Point3, 4>& p, const Point3& n) {
  Emit(p[0], n);
  Emit(p[1], n);
  Emit(p[2], n);
  Emit(p[0], n);
  Emit(p[2], n);
  Emit(p[3], n);
}

void MeshBuilder::Box(const Pose2& pose, double length, double width, double z0, double z1,
                      bool top) {
  const Vec2 f = pose.Forward() * (0.5 * length);
  const Vec2 l = pose.Left() * (0.5 * width);
  const Vec2 c = pose.position;
  const Vec2 fl = c + f + l, fr = c + f - l, bl = c - f + l, br = c - f - l;
  Wall(fr, fl, f, z0, z1);
  Wall(bl, br, -f, z0, z1);
  Wall(fl, bl, l, z0, z1);
  Wall(br, fr, -l, z0, z1);
  if (top) EmitQuad({P(fl, z1), P(bl, z1), P(br, z1), P(fr, z1)}, {0.0, 0.0, 1.0});
}

void MeshBuilder::Ribbon(const std::vector<Vec2>& line, double left_offset, double right_offset,
                         double z) {
  if (line.size() < 2) return;
  const std::vector<Vec2> normals = MitredNormals(line);
  for (std::size_t i = 1; i < line.size(); ++i) {
    const Vec2 a_left = line[i - 1] + normals[i - 1] * left_offset;
    const Vec2 a_right = line[i - 1] + normals[i - 1] * right_offset;
    const Vec2 b_left = line[i] + normals[i] * left_offset;
    const Vec2 b_right = line[i] + normals[i] * right_offset;
    Quad(P(a_right, z), P(b_right, z), P(b_left, z), P(a_left, z));
  }
}

void MeshBuilder::Curtain(const std::vector<Vec2>& line, double offset, double z0, double z1) {
  if (line.size() < 2) return;
  const std::vector<Vec2> normals = MitredNormals(line);
  for (std::size_t i = 1; i < line.size(); ++i) {
    const Vec2 a = line[i - 1] + normals[i - 1] * offset;
    const Vec2 b = line[i] + normals[i] * offset;
    const Vec2 d = b - a;
    const double length = Norm(d);
    if (length < 1e-6) continue;
    // Faces away from the line: left for positive offsets, right for others.
    Vec2 side = LeftNormal(d * (1.0 / length));
    if (offset <= 0.0) side = -side;
    const Point3 n{side.x, side.y, 0.0};
    Emit(P(a, z0), n);
    Emit(P(b, z0), n);
    Emit(P(b, z1), n);
    Emit(P(a, z0), n);
    Emit(P(b, z1), n);
    Emit(P(a, z1), n);
  }
}

void MeshBuilder::Polygon(const std::vector<Vec2>& outline, double z) {
  if (outline.size() < 3) return;
  Vec2 centre;
  for (const Vec2 p : outline) centre = centre + p;
  centre = centre * (1.0 / static_cast<double>(outline.size()));
  for (std::size_t i = 0; i < outline.size(); ++i) {
    Triangle(P(centre, z), P(outline[i], z), P(outline[(i + 1) % outline.size()], z));
  }
}

void OrientTriangles(std::vector<Vertex>& vertices, std::size_t first, std::size_t end) {
  for (std::size_t i = first; i + 2 < end; i += 3) {
    const Vertex& a = vertices[i];
    const Vertex& b = vertices[i + 1];
    const Vertex& c = vertices[i + 2];
    const float ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
    const float vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
    const float gx = uy * vz - uz * vy, gy = uz * vx - ux * vz, gz = ux * vy - uy * vx;
    if (gx * a.nx + gy * a.ny + gz * a.nz < 0.0f) std::swap(vertices[i + 1], vertices[i + 2]);
  }
}

StaticScene BuildStaticScene(const routes::RoadNetwork& network, std::uint64_t seed) {
  StaticScene scene = StaticBuilder(network, seed).Build();
  OrientTriangles(scene.vertices, 0, scene.vertices.size());
  // The skirts round the ground's cut-outs (the only upright terrain) face out for culling,
  // but are lit as the ground they stand in for, which a ray under a road's edge used to hit.
  for (Vertex& v : scene.vertices) {
    if (v.semantic == static_cast<std::uint8_t>(SemanticClass::kTerrain) && v.nz == 0.0f) {
      v.nx = 0.0f;
      v.ny = 0.0f;
      v.nz = 1.0f;
    }
  }
  return scene;
}

void BuildDynamicScene(const SceneSnapshot& snapshot, DynamicScene& out) {
  MeshBuilder mesh;
  mesh.vertices().swap(out.vertices);
  mesh.Clear();
  out.objects.clear();
  out.occluders.clear();
  for (const ActorView& actor : snapshot.actors) {
    const std::size_t first = mesh.vertices().size();
    switch (actor.kind) {
      case ActorKind::kVehicle:
        Vehicle(mesh, actor, snapshot.frame, &out.occluders);
        break;
      case ActorKind::kPedestrian:
        Person(mesh, actor.pose, actor.id, SemanticClass::kPedestrian, 0.0);
        break;
      case ActorKind::kStatic:
        StaticActor(mesh, actor, snapshot.frame, &out.occluders);
        break;
    }
    CloseRange(out, mesh, first);
  }
  for (const SceneProp& prop : snapshot.props) {
    const std::size_t first = mesh.vertices().size();
    switch (prop.kind) {
      case PropKind::kCone:
        Cone(mesh, prop.pose, prop.height);
        break;
      case PropKind::kBarrier:
        Barrier(mesh, prop.pose, prop.length, prop.width, prop.height);
        break;
      case PropKind::kStopSign:
        Sign(mesh, prop.pose, true);
        break;
      case PropKind::kWarningSign:
        Sign(mesh, prop.pose, false);
        break;
      case PropKind::kWall:
        mesh.SetMaterial({150, 145, 140}, SemanticClass::kWall);
        mesh.Box(prop.pose, prop.length, prop.width, 0.0, prop.height);
        break;
    }
    CloseRange(out, mesh, first);
  }
  // One traffic light per approaching lane, showing the state of its first link.
  std::map<std::string, bool> done;
  for (std::size_t i = 0; i < snapshot.stop_lines.size(); ++i) {
    const StopLine& line = snapshot.stop_lines[i];
    if (done[line.lane_id]) continue;
    done[line.lane_id] = true;
    const SignalState state = i < snapshot.signals.size() ? snapshot.signals[i] : SignalState::kOff;
    const std::size_t first = mesh.vertices().size();
    TrafficLight(mesh, line, state);
    CloseRange(out, mesh, first);
  }
  // Headlights at night: the ego's own and every moving or waiting road vehicle's (not parked
  // ones, bicycles or debris), each its own range.
  out.lights.clear();
  if (LightingFor(snapshot.weather).night > 0.3f) {
    auto beam = [&](const Pose2& pose, double length, double width) {
      const std::size_t first = mesh.vertices().size();
      HeadlightBeam(mesh, {pose.ToWorld({0.5 * length, 0.0}), pose.heading}, width);
      DrawRange range{first, mesh.vertices().size() - first, {}};
      for (std::size_t i = first; i < mesh.vertices().size(); ++i) {
        range.bounds.Add(mesh.vertices()[i].x, mesh.vertices()[i].y, mesh.vertices()[i].z);
      }
      out.lights.push_back(range);
    };
    beam(snapshot.ego.pose, snapshot.ego.length, snapshot.ego.width);
    for (const ActorView& actor : snapshot.actors) {
      if (actor.kind != ActorKind::kVehicle || actor.length < 2.5 ||
          actor.subtype == ActorSubtype::kBicycle || actor.subtype == ActorSubtype::kMotorbike) {
        continue;
      }
      beam(actor.pose, actor.length, actor.width);
    }
  }
  // Rain apart: drawn without depth writes and left out of the semantic image.
  const std::size_t first = mesh.vertices().size();
  Rain(snapshot, mesh);
  out.rain = {first, mesh.vertices().size() - first, {}};
  OrientTriangles(mesh.vertices(), 0, first);
  out.vertices.swap(mesh.vertices());
}

}  // namespace loopbench::render::detail
