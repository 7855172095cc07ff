// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/routes/road_network.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string_view>
#include <unordered_map>

#include "loopbench/common/error.h"

#include "xml_input.h"

namespace loopbench::routes {

namespace {

using internal::ParseNumber;
using internal::XmlInput;

constexpr int kLaneTypeCount = 6;
// Grid cells of 8 m keep a handful of segments per cell on CARLA towns.
constexpr double kCellSize = 8.0;
constexpr double kDefaultLaneWidth = 3.2;
// Beyond this distance from the grid's box a query scans all segments of the type instead.
constexpr double kFarOutside = 200.0;

std::vector<std::string_view> SplitSpaces(std::string_view text) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    size_t j = i;
    while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j]))) ++j;
    if (j > i) words.push_back(text.substr(i, j - i));
    i = j;
  }
  return words;
}

// SUMO shapes are "x,y x,y ..." or "x,y,z ...".
std::optional<std::vector<Vec2>> ParseShape(std::string_view text) {
  std::vector<Vec2> points;
  for (std::string_view word : SplitSpaces(text)) {
    const size_t comma = word.find(',');
    if (comma == std::string_view::npos) return std::nullopt;
    std::string_view rest = word.substr(comma + 1);
    const size_t comma2 = rest.find(',');
    if (comma2 != std::string_view::npos) {
      if (!ParseNumber(rest.substr(comma2 + 1))) return std::nullopt;
      rest = rest.substr(0, comma2);
    }
    const std::optional<double> x = ParseNumber(word.substr(0, comma));
    const std::optional<double> y = ParseNumber(rest);
    if (!x || !y) return std::nullopt;
    points.push_back({*x, *y});
  }
  return points;
}

bool Contains(const std::vector<std::string_view>& words, std::string_view word) {
  return std::find(words.begin(), words.end(), word) != words.end();
}

LaneType ClassifyLane(const pugi::xml_node& lane, std::string_view edge_lane_type) {
  const pugi::xml_attribute allow_attribute = lane.attribute("allow");
  const pugi::xml_attribute disallow_attribute = lane.attribute("disallow");
  LaneType type = LaneType::kDriving;
  if (allow_attribute) {
    const std::vector<std::string_view> allow = SplitSpaces(allow_attribute.value());
    if (allow.size() == 1 && allow[0] == "pedestrian") return LaneType::kSidewalk;
    if (allow.size() == 1 && allow[0] == "bicycle") return LaneType::kBike;
    const bool passenger = Contains(allow, "all") || Contains(allow, "passenger");
    // Lanes closed to passenger cars (trams, rail, buses only) are not for the ego.
    if (!passenger) type = LaneType::kOther;
  }
  if (disallow_attribute) {
    const std::vector<std::string_view> disallow = SplitSpaces(disallow_attribute.value());
    if (Contains(disallow, "all") || Contains(disallow, "passenger")) type = LaneType::kOther;
  }
  // CARLA's nets name each lane's role in the edge type ("sidewalk|shoulder|driving").
  if (edge_lane_type == "shoulder") return LaneType::kShoulder;
  if (edge_lane_type == "parking") return LaneType::kParking;
  return type;
}

struct Segment {
  Vec2 a;
  Vec2 b;
  int lane{-1};
  double s0{0.0};  // arc length of `a` along the lane
  Vec2 d;          // b - a
  double inverse_length_squared{0.0};
};

// A uniform grid over the lane segments of one lane type, in compressed-row form.
struct SegmentGrid {
  std::vector<Segment> segments;
  Vec2 origin;
  int nx{0};
  int ny{0};
  std::vector<int> cell_start;  // nx * ny + 1 offsets into cell_items
  std::vector<int> cell_items;  // segment indices

  int CellX(double x) const { return static_cast<int>(std::floor((x - origin.x) / kCellSize)); }
  int CellY(double y) const { return static_cast<int>(std::floor((y - origin.y) / kCellSize)); }

  void Build() {
    if (segments.empty()) return;
    Vec2 low{std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
    Vec2 high{std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
    for (const Segment& segment : segments) {
      for (const Vec2 p : {segment.a, segment.b}) {
        low = {std::min(low.x, p.x), std::min(low.y, p.y)};
        high = {std::max(high.x, p.x), std::max(high.y, p.y)};
      }
    }
    origin = low;
    nx = CellX(high.x) + 1;
    ny = CellY(high.y) + 1;
    std::vector<int> counts(static_cast<size_t>(nx) * static_cast<size_t>(ny) + 1, 0);
    const auto for_each_cell = [&](const Segment& segment, auto&& visit) {
      const int x0 = CellX(std::min(segment.a.x, segment.b.x));
      const int x1 = CellX(std::max(segment.a.x, segment.b.x));
      const int y0 = CellY(std::min(segment.a.y, segment.b.y));
      const int y1 = CellY(std::max(segment.a.y, segment.b.y));
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          // A cell the segment crosses has its centre within half a diagonal of it.
          const Vec2 centre = origin + Vec2{(x + 0.5) * kCellSize, (y + 0.5) * kCellSize};
          const Vec2 closest = ProjectOntoSegment(centre, segment.a, segment.b).point;
          if (Distance(closest, centre) <= 0.7072 * kCellSize) visit(y * nx + x);
        }
      }
    };
    for (const Segment& segment : segments) {
      for_each_cell(segment, [&](int cell) { ++counts[static_cast<size_t>(cell) + 1]; });
    }
    for (size_t i = 1; i < counts.size(); ++i) counts[i] += counts[i - 1];
    cell_start = counts;
    cell_items.assign(static_cast<size_t>(cell_start.back()), 0);
    std::vector<int> fill(cell_start.begin(), cell_start.end() - 1);
    for (size_t i = 0; i < segments.size(); ++i) {
      for_each_cell(segments[i], [&](int cell) {
        cell_items[static_cast<size_t>(fill[static_cast<size_t>(cell)]++)] = static_cast<int>(i);
      });
    }
  }
};

struct Candidate {
  double distance_squared{std::numeric_limits<double>::infinity()};
  int segment{-1};
  double t{0.0};
};

// Squared distances compare with a tolerance so that ties go to the lower lane index.
constexpr double kTieTolerance = 1e-12;

// Strictly better: closer, or as close and of a lower lane index (deterministic ties).
inline bool Better(const Candidate& a, const Candidate& b, const std::vector<Segment>& segments) {
  if (a.distance_squared < b.distance_squared - kTieTolerance) return true;
  if (b.segment < 0 || a.distance_squared > b.distance_squared + kTieTolerance) return false;
  const Segment& sa = segments[static_cast<size_t>(a.segment)];
  const Segment& sb = segments[static_cast<size_t>(b.segment)];
  if (sa.lane != sb.lane) return sa.lane < sb.lane;
  return a.segment < b.segment;
}

inline Candidate Consider(const std::vector<Segment>& segments, int index, Vec2 point) {
  const Segment& segment = segments[static_cast<size_t>(index)];
  const Vec2 ap = point - segment.a;
  const double t = std::clamp(Dot(ap, segment.d) * segment.inverse_length_squared, 0.0, 1.0);
  const Vec2 offset = ap - segment.d * t;
  return {Dot(offset, offset), index, t};
}

}  // namespace

struct RoadNetwork::Impl {
  std::filesystem::path file;
  std::vector<Lane> lanes;
  std::vector<Connection> connections;
  std::unordered_map<std::string, int> lane_by_id;
  std::vector<std::vector<int>> connections_from;  // per lane, indices into connections
  Vec2 net_offset;
  std::array<SegmentGrid, kLaneTypeCount> grids;

  LanePosition MakePosition(const Pose2& pose, const SegmentGrid& grid,
                            const Candidate& best) const {
    const Segment& segment = grid.segments[static_cast<size_t>(best.segment)];
    const double segment_length = Norm(segment.d);
    const double heading = std::atan2(segment.d.y, segment.d.x);
    LanePosition position;
    position.lane = segment.lane;
    position.s = segment.s0 + best.t * segment_length;
    position.lateral = Cross(segment.d * (1.0 / segment_length), pose.position - segment.a);
    position.distance = std::sqrt(best.distance_squared);
    position.heading_difference = WrapAngle(pose.heading - heading);
    position.projection = {segment.a + segment.d * best.t, heading};
    return position;
  }

  static Candidate Nearest(const SegmentGrid& grid, Vec2 point) {
    Candidate best;
    const std::vector<Segment>& segments = grid.segments;
    if (segments.empty()) return best;
    const double outside_x =
        std::max({0.0, grid.origin.x - point.x, point.x - (grid.origin.x + grid.nx * kCellSize)});
    const double outside_y =
        std::max({0.0, grid.origin.y - point.y, point.y - (grid.origin.y + grid.ny * kCellSize)});
    if (outside_x > kFarOutside || outside_y > kFarOutside) {
      for (int i = 0; i < static_cast<int>(segments.size()); ++i) {
        const Candidate candidate = Consider(segments, i, point);
        if (Better(candidate, best, segments)) best = candidate;
      }
      return best;
    }
    const int cx = grid.CellX(point.x);
    const int cy = grid.CellY(point.y);
    const int max_ring = std::max({cx + 1, cy + 1, grid.nx - cx, grid.ny - cy});
    const auto visit = [&](int x, int y) {
      if (x < 0 || y < 0 || x >= grid.nx || y >= grid.ny) return;
      const size_t cell =
          static_cast<size_t>(y) * static_cast<size_t>(grid.nx) + static_cast<size_t>(x);
      const int* item = grid.cell_items.data() + grid.cell_start[cell];
      const int* end = grid.cell_items.data() + grid.cell_start[cell + 1];
      for (; item != end; ++item) {
        const Candidate candidate = Consider(segments, *item, point);
        if (Better(candidate, best, segments)) best = candidate;
      }
    };
    for (int ring = 0; ring <= max_ring; ++ring) {
      if (ring == 0) {
        visit(cx, cy);
      } else {
        for (int x = cx - ring; x <= cx + ring; ++x) {
          visit(x, cy - ring);
          visit(x, cy + ring);
        }
        for (int y = cy - ring + 1; y <= cy + ring - 1; ++y) {
          visit(cx - ring, y);
          visit(cx + ring, y);
        }
      }
      // Whatever lies outside the square of rings 0..ring is at least `bound` away.
      if (best.segment >= 0) {
        const double bound = std::min({point.x - (grid.origin.x + (cx - ring) * kCellSize),
                                       grid.origin.x + (cx + ring + 1) * kCellSize - point.x,
                                       point.y - (grid.origin.y + (cy - ring) * kCellSize),
                                       grid.origin.y + (cy + ring + 1) * kCellSize - point.y});
        // Strict, with margin, so that an equally close lane of a lower index is still found.
        if (bound > 0.0 && best.distance_squared + 1e-9 < bound * bound) break;
      }
    }
    return best;
  }
};

RoadNetwork::RoadNetwork() : impl_(std::make_unique<Impl>()) {}
RoadNetwork::~RoadNetwork() = default;
RoadNetwork::RoadNetwork(RoadNetwork&&) noexcept = default;
RoadNetwork& RoadNetwork::operator=(RoadNetwork&&) noexcept = default;

RoadNetwork RoadNetwork::Load(const std::filesystem::path& net_file) {
  const XmlInput input(net_file);
  const pugi::xml_node net = input.document().child("net");
  if (!net) {
    throw InputError(input.file_name(), "root element", "not a SUMO network (no <net> element)");
  }
  // The format version decides whether the installed SUMO can read the net at all.
  if (const pugi::xml_attribute version = net.attribute("version")) {
    int major = 0;
    int minor = 0;
    char dot = 0;
    std::istringstream stream(version.value());
    if (!(stream >> major >> dot >> minor) || dot != '.') {
      input.Fail(net, "attribute version",
                 std::string("\"") + version.value() + "\" is not a version number");
    }
    if (major > kMaxNetVersionMajor ||
        (major == kMaxNetVersionMajor && minor > kMaxNetVersionMinor)) {
      input.Fail(net, "attribute version",
                 std::string("net version ") + version.value() +
                     " is newer than the installed SUMO 1.15 reads (at most " +
                     std::to_string(kMaxNetVersionMajor) + "." +
                     std::to_string(kMaxNetVersionMinor) +
                     "); rebuild the net with netconvert 1.15 or use an older one");
    }
  }

  RoadNetwork network;
  Impl& impl = *network.impl_;
  impl.file = net_file;
  if (const pugi::xml_node location = net.child("location")) {
    if (const pugi::xml_attribute offset = location.attribute("netOffset")) {
      const std::optional<std::vector<Vec2>> points = ParseShape(offset.value());
      if (!points || points->size() != 1) {
        input.Fail(location, "attribute netOffset",
                   std::string("\"") + offset.value() + "\" is not \"x,y\"");
      }
      impl.net_offset = points->front();
    }
  }

  for (const pugi::xml_node edge : net.children("edge")) {
    const std::string edge_id = input.RequiredText(edge, "id");
    const std::string_view function = edge.attribute("function").value();
    const std::string edge_type = edge.attribute("type").value();
    std::vector<std::string_view> lane_types;
    for (size_t start = 0; !edge_type.empty();) {
      const size_t bar = edge_type.find('|', start);
      lane_types.push_back(std::string_view(edge_type).substr(
          start, bar == std::string::npos ? std::string::npos : bar - start));
      if (bar == std::string::npos) break;
      start = bar + 1;
    }
    const size_t lane_count = static_cast<size_t>(
        std::distance(edge.children("lane").begin(), edge.children("lane").end()));
    int position_in_edge = 0;
    for (const pugi::xml_node lane_node : edge.children("lane")) {
      Lane lane;
      lane.id = input.RequiredText(lane_node, "id");
      lane.edge_id = edge_id;
      lane.index = input.OptionalInt(lane_node, "index").value_or(position_in_edge);
      lane.internal = function == "internal" || function == "crossing" ||
                      function == "walkingarea" || (!edge_id.empty() && edge_id[0] == ':');
      lane.crossing = function == "crossing";
      lane.walking_area = function == "walkingarea";
      const std::string_view piece = lane_types.size() == lane_count && lane.index >= 0 &&
                                             static_cast<size_t>(lane.index) < lane_types.size()
                                         ? lane_types[static_cast<size_t>(lane.index)]
                                         : std::string_view();
      lane.type = ClassifyLane(lane_node, piece);
      if (lane.crossing || lane.walking_area) lane.type = LaneType::kOther;
      lane.speed_limit = input.RequiredNumber(lane_node, "speed");
      lane.width = input.OptionalNumber(lane_node, "width").value_or(kDefaultLaneWidth);
      const std::string shape_text = input.RequiredText(lane_node, "shape");
      std::optional<std::vector<Vec2>> shape = ParseShape(shape_text);
      if (!shape) {
        input.Fail(lane_node, "attribute shape",
                   "cannot parse \"" + shape_text.substr(0, 60) + "\" as \"x,y x,y ...\"");
      }
      if (shape->size() < 2) input.Fail(lane_node, "attribute shape", "fewer than two points");
      lane.shape = std::move(*shape);
      double length = 0.0;
      for (size_t i = 1; i < lane.shape.size(); ++i) {
        length += Distance(lane.shape[i - 1], lane.shape[i]);
      }
      lane.length = length;
      if (!impl.lane_by_id.emplace(lane.id, static_cast<int>(impl.lanes.size())).second) {
        input.Fail(lane_node, "", "duplicate lane id");
      }
      impl.lanes.push_back(std::move(lane));
      ++position_in_edge;
    }
  }
  if (impl.lanes.empty()) throw InputError(input.file_name(), "<net>", "the net has no lanes");

  const auto lane_of = [&](const pugi::xml_node& node, const std::string& lane_id,
                           const char* what) {
    const auto it = impl.lane_by_id.find(lane_id);
    if (it == impl.lane_by_id.end()) {
      input.Fail(node, "", std::string(what) + " lane \"" + lane_id + "\" is not in the net");
    }
    return it->second;
  };
  impl.connections_from.assign(impl.lanes.size(), {});
  for (const pugi::xml_node node : net.children("connection")) {
    Connection connection;
    const std::string from = input.RequiredText(node, "from");
    const std::string to = input.RequiredText(node, "to");
    const int from_lane = input.OptionalInt(node, "fromLane").value_or(-1);
    const int to_lane = input.OptionalInt(node, "toLane").value_or(-1);
    if (from_lane < 0) input.Fail(node, "attribute fromLane", "missing or negative");
    if (to_lane < 0) input.Fail(node, "attribute toLane", "missing or negative");
    connection.from_lane = lane_of(node, from + "_" + std::to_string(from_lane), "from");
    connection.to_lane = lane_of(node, to + "_" + std::to_string(to_lane), "to");
    if (const pugi::xml_attribute via = node.attribute("via")) {
      connection.via_lane = lane_of(node, via.value(), "via");
    }
    const std::string_view dir = node.attribute("dir").value();
    connection.direction = dir.empty() ? 's' : dir[0];
    connection.signal_id = node.attribute("tl").value();
    connection.link_index = input.OptionalInt(node, "linkIndex").value_or(-1);
    impl.connections_from[static_cast<size_t>(connection.from_lane)].push_back(
        static_cast<int>(impl.connections.size()));
    impl.connections.push_back(std::move(connection));
  }

  for (int i = 0; i < static_cast<int>(impl.lanes.size()); ++i) {
    const Lane& lane = impl.lanes[static_cast<size_t>(i)];
    SegmentGrid& grid = impl.grids[static_cast<size_t>(lane.type)];
    double s = 0.0;
    for (size_t k = 1; k < lane.shape.size(); ++k) {
      const double length = Distance(lane.shape[k - 1], lane.shape[k]);
      // Zero-length segments have no heading; the neighbours cover the point.
      if (length > 1e-9) {
        const Vec2 d = lane.shape[k] - lane.shape[k - 1];
        grid.segments.push_back({lane.shape[k - 1], lane.shape[k], i, s, d, 1.0 / Dot(d, d)});
      }
      s += length;
    }
  }
  for (SegmentGrid& grid : impl.grids) grid.Build();
  return network;
}

const std::filesystem::path& RoadNetwork::file() const { return impl_->file; }
const std::vector<Lane>& RoadNetwork::lanes() const { return impl_->lanes; }
const std::vector<Connection>& RoadNetwork::connections() const { return impl_->connections; }
Vec2 RoadNetwork::net_offset() const { return impl_->net_offset; }

int RoadNetwork::FindLane(const std::string& lane_id) const {
  const auto it = impl_->lane_by_id.find(lane_id);
  return it == impl_->lane_by_id.end() ? -1 : it->second;
}

std::vector<const Connection*> RoadNetwork::ConnectionsFrom(int lane) const {
  std::vector<const Connection*> result;
  if (lane < 0 || lane >= static_cast<int>(impl_->lanes.size())) return result;
  for (const int index : impl_->connections_from[static_cast<size_t>(lane)]) {
    result.push_back(&impl_->connections[static_cast<size_t>(index)]);
  }
  return result;
}

std::optional<LanePosition> RoadNetwork::NearestLane(const Pose2& pose, LaneType type) const {
  const SegmentGrid& grid = impl_->grids[static_cast<size_t>(type)];
  const Candidate best = impl_->Nearest(grid, pose.position);
  if (best.segment < 0) return std::nullopt;
  return impl_->MakePosition(pose, grid, best);
}

std::vector<LanePosition> RoadNetwork::LanesWithin(const Pose2& pose, double radius,
                                                   LaneType type) const {
  const SegmentGrid& grid = impl_->grids[static_cast<size_t>(type)];
  std::vector<LanePosition> result;
  if (grid.segments.empty() || !(radius >= 0.0)) return result;
  // Best candidate per lane among the segments of the cells the radius touches.
  std::unordered_map<int, Candidate> best_per_lane;
  const auto consider = [&](int index) {
    const Candidate candidate = Consider(grid.segments, index, pose.position);
    if (candidate.distance_squared > radius * radius) return;
    Candidate& best = best_per_lane[grid.segments[static_cast<size_t>(index)].lane];
    if (Better(candidate, best, grid.segments)) best = candidate;
  };
  const int x0 = std::max(0, grid.CellX(pose.position.x - radius));
  const int x1 = std::min(grid.nx - 1, grid.CellX(pose.position.x + radius));
  const int y0 = std::max(0, grid.CellY(pose.position.y - radius));
  const int y1 = std::min(grid.ny - 1, grid.CellY(pose.position.y + radius));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const size_t cell =
          static_cast<size_t>(y) * static_cast<size_t>(grid.nx) + static_cast<size_t>(x);
      for (int k = grid.cell_start[cell]; k < grid.cell_start[cell + 1]; ++k) {
        consider(grid.cell_items[static_cast<size_t>(k)]);
      }
    }
  }
  for (const auto& [lane, candidate] : best_per_lane) {
    result.push_back(impl_->MakePosition(pose, grid, candidate));
  }
  std::sort(result.begin(), result.end(), [](const LanePosition& a, const LanePosition& b) {
    if (a.distance != b.distance) return a.distance < b.distance;  // NOLINT: exact order
    return a.lane < b.lane;
  });
  return result;
}

std::vector<StopLine> RoadNetwork::StopLines() const {
  std::vector<StopLine> lines;
  for (const Connection& connection : impl_->connections) {
    if (connection.signal_id.empty()) continue;
    const Lane& lane = impl_->lanes[static_cast<size_t>(connection.from_lane)];
    // Pedestrian links (walking area to crossing) have no stop line for vehicles.
    if (lane.type == LaneType::kSidewalk || lane.crossing || lane.walking_area) continue;
    const bool seen = std::any_of(lines.begin(), lines.end(), [&](const StopLine& line) {
      return line.signal_id == connection.signal_id && line.link_index == connection.link_index;
    });
    if (seen) continue;
    const Vec2 end = lane.shape.back();
    // The last segment with a length gives the direction of travel at the line.
    size_t k = lane.shape.size() - 1;
    while (k > 0 && Distance(lane.shape[k - 1], end) <= 1e-9) --k;
    const Vec2 direction = k > 0 ? end - lane.shape[k - 1] : Vec2{1.0, 0.0};
    const double heading = std::atan2(direction.y, direction.x);
    const Vec2 left = LeftNormal(UnitVector(heading)) * (0.5 * lane.width);
    StopLine line;
    line.signal_id = connection.signal_id;
    line.link_index = connection.link_index;
    line.lane_id = lane.id;
    line.left = end + left;
    line.right = end - left;
    line.lane_heading = heading;
    lines.push_back(std::move(line));
  }
  std::sort(lines.begin(), lines.end(), [](const StopLine& a, const StopLine& b) {
    if (a.signal_id != b.signal_id) return a.signal_id < b.signal_id;
    return a.link_index < b.link_index;
  });
  return lines;
}

}  // namespace loopbench::routes
