// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/routes/road_network.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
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

// The built-in towns name a lane's role in a lane param (a parking lane's classes alone do not
// say it is one).
std::optional<LaneType> LaneTypeParam(const pugi::xml_node& lane) {
  for (const pugi::xml_node param : lane.children("param")) {
    if (std::string_view(param.attribute("key").value()) != "loopbench.lane_type") continue;
    const std::string_view value = param.attribute("value").value();
    if (value == "driving") return LaneType::kDriving;
    if (value == "sidewalk") return LaneType::kSidewalk;
    if (value == "bike") return LaneType::kBike;
    if (value == "parking") return LaneType::kParking;
    if (value == "shoulder") return LaneType::kShoulder;
    return LaneType::kOther;
  }
  return std::nullopt;
}

bool InsidePolygon(const std::vector<Vec2>& polygon, Vec2 p) {
  bool inside = false;
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Vec2 a = polygon[i];
    const Vec2 b = polygon[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) {
      inside = !inside;
    }
  }
  return inside;
}

// Direction of travel at the end of a shape (the last segment with a length).
double EndHeading(const std::vector<Vec2>& shape) {
  const Vec2 end = shape.back();
  size_t k = shape.size() - 1;
  while (k > 0 && Distance(shape[k - 1], end) <= 1e-9) --k;
  const Vec2 direction = k > 0 ? end - shape[k - 1] : Vec2{1.0, 0.0};
  return std::atan2(direction.y, direction.x);
}

enum class StopSign : std::uint8_t { kNone, kTwoWay, kAllWay };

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
  std::vector<Junction> junctions;
  std::vector<std::pair<Vec2, Vec2>> junction_boxes;  // (low, high) of each outline
  std::unordered_map<std::string, int> junction_by_id;
  std::vector<int> left_lane;
  std::vector<int> right_lane;
  std::unordered_map<std::string, int> lane_by_id;
  std::vector<std::vector<int>> connections_from;  // per lane, indices into connections
  Vec2 net_offset;
  std::array<SegmentGrid, kLaneTypeCount> grids;

  // A lane stops at a stop sign when every link it has is a stop link (state s or w): at a
  // two-way stop a major road's left turn is a stop link too, but its straight link is not.
  StopSign StopSignAt(int lane) const {
    bool any = false;
    bool all_way = false;
    for (const int index : connections_from[static_cast<size_t>(lane)]) {
      const char state = connections[static_cast<size_t>(index)].state;
      if (state != 's' && state != 'w') return StopSign::kNone;
      any = true;
      all_way = all_way || state == 'w';
    }
    if (!any) return StopSign::kNone;
    return all_way ? StopSign::kAllWay : StopSign::kTwoWay;
  }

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

  std::vector<std::pair<size_t, std::string>> lane_to_junction;
  std::vector<std::pair<size_t, std::string>> lane_neigh;
  for (const pugi::xml_node edge : net.children("edge")) {
    const std::string edge_id = input.RequiredText(edge, "id");
    const std::string_view function = edge.attribute("function").value();
    const std::string edge_type = edge.attribute("type").value();
    const std::string to_junction = edge.attribute("to").value();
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
      lane.type = LaneTypeParam(lane_node).value_or(ClassifyLane(lane_node, piece));
      if (lane.crossing || lane.walking_area) lane.type = LaneType::kOther;
      if (!to_junction.empty()) lane_to_junction.push_back({impl.lanes.size(), to_junction});
      if (const pugi::xml_node neigh = lane_node.child("neigh")) {
        lane_neigh.push_back({impl.lanes.size(), neigh.attribute("lane").value()});
      }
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
  for (const pugi::xml_node node : net.children("junction")) {
    const std::string_view type = node.attribute("type").value();
    if (type == "internal") continue;
    Junction junction;
    junction.id = input.RequiredText(node, "id");
    junction.type = type;
    junction.position = {input.RequiredNumber(node, "x"), input.RequiredNumber(node, "y")};
    if (const pugi::xml_attribute shape = node.attribute("shape")) {
      std::optional<std::vector<Vec2>> points = ParseShape(shape.value());
      if (!points) input.Fail(node, "attribute shape", "cannot parse it as \"x,y x,y ...\"");
      junction.shape = std::move(*points);
    }
    const int index = static_cast<int>(impl.junctions.size());
    if (!impl.junction_by_id.emplace(junction.id, index).second) {
      input.Fail(node, "", "duplicate junction id");
    }
    for (const std::string_view word : SplitSpaces(node.attribute("incLanes").value())) {
      const auto it = impl.lane_by_id.find(std::string(word));
      if (it != impl.lane_by_id.end()) junction.incoming_lanes.push_back(it->second);
    }
    for (const std::string_view word : SplitSpaces(node.attribute("intLanes").value())) {
      const auto it = impl.lane_by_id.find(std::string(word));
      if (it != impl.lane_by_id.end()) impl.lanes[static_cast<size_t>(it->second)].junction = index;
    }
    Vec2 low = junction.position;
    Vec2 high = junction.position;
    for (const Vec2 p : junction.shape) {
      low = {std::min(low.x, p.x), std::min(low.y, p.y)};
      high = {std::max(high.x, p.x), std::max(high.y, p.y)};
    }
    impl.junction_boxes.push_back({low, high});
    impl.junctions.push_back(std::move(junction));
  }
  for (const auto& [lane, junction_id] : lane_to_junction) {
    const auto it = impl.junction_by_id.find(junction_id);
    if (it != impl.junction_by_id.end()) impl.lanes[lane].junction = it->second;
  }
  for (const auto& [lane, neigh_id] : lane_neigh) {
    const auto it = impl.lane_by_id.find(neigh_id);
    if (it != impl.lane_by_id.end()) impl.lanes[lane].opposite = it->second;
  }
  // Neighbours within an edge, by index.
  {
    std::unordered_map<std::string, std::vector<std::pair<int, int>>> by_edge;
    for (int i = 0; i < static_cast<int>(impl.lanes.size()); ++i) {
      by_edge[impl.lanes[static_cast<size_t>(i)].edge_id].push_back(
          {impl.lanes[static_cast<size_t>(i)].index, i});
    }
    impl.left_lane.assign(impl.lanes.size(), -1);
    impl.right_lane.assign(impl.lanes.size(), -1);
    for (auto& [edge_id, members] : by_edge) {
      std::sort(members.begin(), members.end());
      for (size_t k = 1; k < members.size(); ++k) {
        if (members[k].first != members[k - 1].first + 1) continue;
        impl.left_lane[static_cast<size_t>(members[k - 1].second)] = members[k].second;
        impl.right_lane[static_cast<size_t>(members[k].second)] = members[k - 1].second;
      }
    }
  }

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
    const std::string_view state = node.attribute("state").value();
    connection.state = state.empty() ? 'M' : state[0];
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

  // Nets without <neigh> (CARLA's): the opposite lane of a two-way road's leftmost driving lane
  // runs the other way one lane width to its left.
  for (int i = 0; i < static_cast<int>(impl.lanes.size()); ++i) {
    Lane& lane = impl.lanes[static_cast<size_t>(i)];
    if (lane.opposite >= 0 || lane.internal || lane.type != LaneType::kDriving) continue;
    const int left = impl.left_lane[static_cast<size_t>(i)];
    if (left >= 0 && impl.lanes[static_cast<size_t>(left)].type == LaneType::kDriving) continue;
    const double half = 0.5 * lane.length;
    // The lane's middle and heading there.
    Vec2 middle = lane.shape.front();
    double heading = 0.0;
    double walked = 0.0;
    for (size_t k = 1; k < lane.shape.size(); ++k) {
      const double length = Distance(lane.shape[k - 1], lane.shape[k]);
      if (length <= 1e-9) continue;
      const Vec2 d = lane.shape[k] - lane.shape[k - 1];
      heading = std::atan2(d.y, d.x);
      if (walked + length >= half) {
        middle = lane.shape[k - 1] + d * ((half - walked) / length);
        break;
      }
      walked += length;
    }
    const Vec2 probe = middle + LeftNormal(UnitVector(heading)) * lane.width;
    const Pose2 probe_pose{probe, WrapAngle(heading + std::numbers::pi)};
    for (const LanePosition& candidate :
         network.LanesWithin(probe_pose, 0.5 * lane.width, LaneType::kDriving)) {
      const Lane& other = impl.lanes[static_cast<size_t>(candidate.lane)];
      if (other.internal || other.edge_id == lane.edge_id) continue;
      if (std::abs(candidate.heading_difference) > 0.5) continue;
      lane.opposite = candidate.lane;
      break;
    }
  }
  return network;
}

const std::filesystem::path& RoadNetwork::file() const { return impl_->file; }
const std::vector<Lane>& RoadNetwork::lanes() const { return impl_->lanes; }
const std::vector<Connection>& RoadNetwork::connections() const { return impl_->connections; }
Vec2 RoadNetwork::net_offset() const { return impl_->net_offset; }
const std::vector<Junction>& RoadNetwork::junctions() const { return impl_->junctions; }

int RoadNetwork::FindJunction(const std::string& junction_id) const {
  const auto it = impl_->junction_by_id.find(junction_id);
  return it == impl_->junction_by_id.end() ? -1 : it->second;
}

int RoadNetwork::LeftLane(int lane) const {
  if (lane < 0 || lane >= static_cast<int>(impl_->lanes.size())) return -1;
  return impl_->left_lane[static_cast<size_t>(lane)];
}

int RoadNetwork::RightLane(int lane) const {
  if (lane < 0 || lane >= static_cast<int>(impl_->lanes.size())) return -1;
  return impl_->right_lane[static_cast<size_t>(lane)];
}

int RoadNetwork::OppositeLane(int lane) const {
  if (lane < 0 || lane >= static_cast<int>(impl_->lanes.size())) return -1;
  return impl_->lanes[static_cast<size_t>(lane)].opposite;
}

int RoadNetwork::JunctionAt(Vec2 point) const {
  for (size_t i = 0; i < impl_->junctions.size(); ++i) {
    const auto& [low, high] = impl_->junction_boxes[i];
    if (point.x < low.x || point.y < low.y || point.x > high.x || point.y > high.y) continue;
    const std::vector<Vec2>& shape = impl_->junctions[i].shape;
    if (shape.size() >= 3 && InsidePolygon(shape, point)) return static_cast<int>(i);
  }
  return -1;
}

bool RoadNetwork::IsOn(Vec2 point, LaneType type) const {
  const auto within = [&](LaneType lane_type) {
    // Lanes are at most a few metres wide; 5 m covers the widest and filters by width after.
    for (const LanePosition& position : LanesWithin({point, 0.0}, 5.0, lane_type)) {
      const Lane& lane = impl_->lanes[static_cast<size_t>(position.lane)];
      if (lane.walking_area) {
        if (InsidePolygon(lane.shape, point)) return true;
        continue;
      }
      if (position.distance <= 0.5 * lane.width) {
        if (lane_type == LaneType::kOther && !lane.crossing) continue;
        return true;
      }
    }
    return false;
  };
  if (within(type)) return true;
  // Pedestrian space is sidewalks plus crossings and walking areas (typed kOther).
  return type == LaneType::kSidewalk && within(LaneType::kOther);
}

std::optional<StopAhead> RoadNetwork::StopLineAhead(int lane_index, double s) const {
  if (lane_index < 0 || lane_index >= static_cast<int>(impl_->lanes.size())) return std::nullopt;
  const Lane& lane = impl_->lanes[static_cast<size_t>(lane_index)];
  if (lane.junction < 0) return std::nullopt;
  StopAhead ahead;
  ahead.junction = lane.junction;
  ahead.distance = std::max(0.0, lane.length - s);
  ahead.line = {lane.shape.back(), EndHeading(lane.shape)};
  for (const int index : impl_->connections_from[static_cast<size_t>(lane_index)]) {
    const Connection& connection = impl_->connections[static_cast<size_t>(index)];
    if (!connection.signal_id.empty() && ahead.signal_id.empty()) {
      ahead.signal_id = connection.signal_id;
    }
  }
  ahead.stop_sign = impl_->StopSignAt(lane_index) != StopSign::kNone;
  return ahead;
}

std::vector<StopSignLine> RoadNetwork::StopSigns() const {
  std::vector<StopSignLine> lines;
  for (int i = 0; i < static_cast<int>(impl_->lanes.size()); ++i) {
    const Lane& lane = impl_->lanes[static_cast<size_t>(i)];
    if (lane.internal || lane.junction < 0 || lane.type == LaneType::kSidewalk) continue;
    const StopSign sign = impl_->StopSignAt(i);
    if (sign == StopSign::kNone) continue;
    const bool all_way = sign == StopSign::kAllWay;
    StopSignLine line;
    line.junction_id = impl_->junctions[static_cast<size_t>(lane.junction)].id;
    line.lane_id = lane.id;
    line.all_way = all_way;
    line.pose = {lane.shape.back(), EndHeading(lane.shape)};
    const Vec2 left = LeftNormal(UnitVector(line.pose.heading)) * (0.5 * lane.width);
    line.left = line.pose.position + left;
    line.right = line.pose.position - left;
    lines.push_back(std::move(line));
  }
  std::sort(lines.begin(), lines.end(), [](const StopSignLine& a, const StopSignLine& b) {
    if (a.junction_id != b.junction_id) return a.junction_id < b.junction_id;
    return a.lane_id < b.lane_id;
  });
  return lines;
}

std::vector<ParkingSlot> RoadNetwork::ParkingSlots() const {
  std::vector<ParkingSlot> slots;
  for (int i = 0; i < static_cast<int>(impl_->lanes.size()); ++i) {
    const Lane& lane = impl_->lanes[static_cast<size_t>(i)];
    if (lane.type != LaneType::kParking || lane.internal) continue;
    const int count = static_cast<int>(std::floor(lane.length / kParkingSlotLength));
    if (count <= 0) continue;
    // Centred: the slots' ends leave the same margin at both lane ends.
    const double margin = 0.5 * (lane.length - count * kParkingSlotLength);
    for (int k = 0; k < count; ++k) {
      ParkingSlot slot;
      slot.lane = i;
      slot.s = margin + (k + 0.5) * kParkingSlotLength;
      double walked = 0.0;
      for (size_t j = 1; j < lane.shape.size(); ++j) {
        const Vec2 d = lane.shape[j] - lane.shape[j - 1];
        const double length = Norm(d);
        if (length <= 1e-9) continue;
        if (walked + length >= slot.s || j + 1 == lane.shape.size()) {
          const double t = std::clamp((slot.s - walked) / length, 0.0, 1.0);
          slot.pose = {lane.shape[j - 1] + d * t, std::atan2(d.y, d.x)};
          break;
        }
        walked += length;
      }
      slots.push_back(slot);
    }
  }
  return slots;
}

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
