// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// loopbench's binary per-tick trace and its per-route JSON file.
#include "loopbench/metrics/trace_io.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "loopbench/common/error.h"
#include "loopbench/metrics/comfort.h"

#include "py_format.h"

namespace loopbench::metrics {

namespace {

constexpr char kMagic[8] = {'L', 'B', 'T', 'R', 'A', 'C', 'E', '\n'};

class Writer {
 public:
  void U8(std::uint8_t v) { bytes_.push_back(static_cast<char>(v)); }
  void U32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) U8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void U64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) U8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void I32(std::int32_t v) { U32(static_cast<std::uint32_t>(v)); }
  void I64(std::int64_t v) { U64(static_cast<std::uint64_t>(v)); }
  void F64(double v) { U64(std::bit_cast<std::uint64_t>(v)); }
  void Bool(bool v) { U8(v ? 1 : 0); }
  void V2(Vec2 v) {
    F64(v.x);
    F64(v.y);
  }
  void Pose(const Pose2& p) {
    V2(p.position);
    F64(p.heading);
  }
  void Str(const std::string& s) {
    U32(static_cast<std::uint32_t>(s.size()));
    bytes_ += s;
  }
  void Count(std::size_t n) { U32(static_cast<std::uint32_t>(n)); }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

class Reader {
 public:
  Reader(std::string file, std::string bytes) : file_(std::move(file)), bytes_(std::move(bytes)) {}

  [[noreturn]] void Fail(const std::string& reason) const {
    std::string place = "byte " + std::to_string(offset_);
    if (tick_ >= 0) place += " (tick record " + std::to_string(tick_) + ")";
    throw InputError(file_, place, reason);
  }
  void Need(std::size_t n) const {
    if (bytes_.size() - offset_ < n) Fail("the file ends early (truncated trace)");
  }
  std::uint8_t U8() {
    Need(1);
    return static_cast<std::uint8_t>(bytes_[offset_++]);
  }
  std::uint32_t U32() {
    Need(4);
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(U8()) << (8 * i);
    return v;
  }
  std::uint64_t U64() {
    Need(8);
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(U8()) << (8 * i);
    return v;
  }
  std::int32_t I32() { return static_cast<std::int32_t>(U32()); }
  std::int64_t I64() { return static_cast<std::int64_t>(U64()); }
  double F64() { return std::bit_cast<double>(U64()); }
  double Finite(const char* what) {
    const double v = F64();
    if (!std::isfinite(v)) Fail(std::string(what) + " is not finite");
    return v;
  }
  bool Bool() {
    const std::uint8_t v = U8();
    if (v > 1) Fail("a flag is " + std::to_string(v) + ", not 0 or 1");
    return v == 1;
  }
  Vec2 V2(const char* what) {
    const double x = Finite(what);
    const double y = Finite(what);
    return {x, y};
  }
  Pose2 Pose(const char* what) {
    Pose2 p;
    p.position = V2(what);
    p.heading = Finite(what);
    return p;
  }
  std::size_t Count(std::size_t element_bytes) {
    const std::uint32_t n = U32();
    // Every element takes at least element_bytes, so a count the rest cannot hold is corrupt.
    if (element_bytes > 0 && n > (bytes_.size() - offset_) / element_bytes) {
      Fail("a count of " + std::to_string(n) + " exceeds the rest of the file");
    }
    return n;
  }
  std::string Str() {
    const std::size_t n = Count(1);
    std::string s = bytes_.substr(offset_, n);
    offset_ += n;
    return s;
  }
  std::size_t offset() const { return offset_; }
  std::size_t size() const { return bytes_.size(); }
  void set_tick(long long tick) { tick_ = tick; }

 private:
  std::string file_;
  std::string bytes_;
  std::size_t offset_{0};
  long long tick_{-1};
};

void WriteBytesAtomically(const std::filesystem::path& file, const std::string& bytes) {
  const std::filesystem::path temporary = file.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(temporary.string(), "", "cannot open for writing");
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) throw InputError(temporary.string(), "", "write failed (disk full?)");
  }
  std::filesystem::rename(temporary, file);
}

}  // namespace

void WriteTrace(const std::filesystem::path& file, const Trace& trace, const TraceFileInfo& info) {
  Writer w;
  w.bytes().append(kMagic, sizeof kMagic);
  w.U32(kTraceFormatVersion);
  w.Str(info.record_id);
  w.Str(info.profile);
  w.Str(info.status_override);
  w.U64(info.seed);
  const TraceHeader& h = trace.header;
  w.Str(h.route_id);
  w.Count(h.route.points.size());
  for (const RoutePoint& p : h.route.points) {
    w.Pose(p.pose);
    w.U8(static_cast<std::uint8_t>(p.option));
    w.Bool(p.in_junction);
    w.F64(p.speed_limit);
  }
  w.Count(h.stop_lines.size());
  for (const StopLine& l : h.stop_lines) {
    w.Str(l.signal_id);
    w.I32(l.link_index);
    w.Str(l.lane_id);
    w.V2(l.left);
    w.V2(l.right);
    w.F64(l.lane_heading);
  }
  w.Count(h.stop_signs.size());
  for (const StopSign& s : h.stop_signs) {
    w.Str(s.id);
    w.V2(s.centre);
    w.V2(s.extent);
  }
  w.U64(trace.ticks.size());
  for (const TickRecord& t : trace.ticks) {
    w.I64(t.tick);
    const EgoState& e = t.ego;
    w.Pose(e.pose);
    w.V2(e.velocity);
    w.V2(e.acceleration);
    w.F64(e.yaw_rate);
    w.F64(e.steer_angle);
    w.F64(e.length);
    w.F64(e.width);
    w.Count(t.contacts.size());
    for (const ContactEvent& c : t.contacts) {
      w.I64(c.tick);
      w.U32(c.other.value);
      w.U8(static_cast<std::uint8_t>(c.other_kind));
      w.V2(c.position);
    }
    w.Count(t.signals.size());
    for (const SignalState s : t.signals) w.U8(static_cast<std::uint8_t>(s));
    w.I32(t.background_vehicle_count);
    w.F64(t.background_mean_speed);
    const LaneFacts& l = t.lane;
    w.Bool(l.known);
    w.I32(l.driving_lane);
    w.F64(l.driving_distance);
    w.F64(l.driving_width);
    w.F64(l.driving_heading);
    w.Bool(l.driving_in_junction);
    w.F64(l.parking_distance);
    w.F64(l.parking_width);
    w.Count(l.lookahead.size());
    for (const Vec2 p : l.lookahead) w.V2(p);
    w.Bool(t.blocked_test_active);
    w.Bool(t.wrong_direction_test_active);
    w.I32(t.scenario_timeouts);
    w.Count(t.emergency_vehicle_checks.size());
    for (const EmergencyVehicleCheck& c : t.emergency_vehicle_checks) {
      w.U32(c.vehicle.value);
      w.Pose(c.pose);
    }
    w.Count(t.emergency_vehicles_active.size());
    for (const EmergencyVehicleCheck& c : t.emergency_vehicles_active) {
      w.U32(c.vehicle.value);
      w.Pose(c.pose);
    }
  }
  WriteBytesAtomically(file, w.bytes());
}

namespace {
TraceFileInfo ReadPreamble(Reader& r) {
  r.Need(sizeof kMagic);
  for (const char c : kMagic) {
    if (static_cast<char>(r.U8()) != c) r.Fail("is not a loopbench trace (wrong magic)");
  }
  const std::uint32_t version = r.U32();
  if (version < kOldestTraceFormatVersion || version > kTraceFormatVersion) {
    r.Fail("trace format version " + std::to_string(version) + "; this loopbench reads versions " +
           std::to_string(kOldestTraceFormatVersion) + " to " +
           std::to_string(kTraceFormatVersion));
  }
  TraceFileInfo info;
  info.format_version = version;
  info.record_id = r.Str();
  info.profile = r.Str();
  info.status_override = r.Str();
  info.seed = r.U64();
  return info;
}

std::string ReadBytes(const std::filesystem::path& file, std::size_t limit) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "", "cannot open the trace file");
  std::string bytes(limit, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(limit));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  return bytes;
}
}  // namespace

TraceFileInfo ReadTraceInfo(const std::filesystem::path& file) {
  // The preamble is the magic, the version and three short strings and a seed.
  Reader r(file.string(), ReadBytes(file, 64 * 1024));
  return ReadPreamble(r);
}

std::map<std::string, std::filesystem::path> FindTraces(const std::filesystem::path& routes_dir) {
  std::map<std::string, std::filesystem::path> traces;
  if (!std::filesystem::is_directory(routes_dir)) return traces;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(routes_dir)) {
    if (entry.path().extension() == ".trace") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  for (const std::filesystem::path& file : files) {
    const TraceFileInfo info = ReadTraceInfo(file);
    const auto [existing, inserted] = traces.emplace(info.record_id, file);
    if (!inserted) {
      throw InputError(file.string(), "record " + info.record_id,
                       "is also the record of " + existing->second.string());
    }
  }
  return traces;
}

Trace ReadTrace(const std::filesystem::path& file, TraceFileInfo* info) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "", "cannot open the trace file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  Reader r(file.string(), buffer.str());
  const TraceFileInfo read_info = ReadPreamble(r);
  Trace trace;
  TraceHeader& h = trace.header;
  h.route_id = r.Str();
  h.route.points.resize(r.Count(34));
  for (RoutePoint& p : h.route.points) {
    p.pose = r.Pose("a route point");
    const auto option = static_cast<std::int8_t>(r.U8());
    if (option != -1 && (option < 1 || option > 6)) r.Fail("a road option is out of range");
    p.option = static_cast<RoadOption>(option);
    p.in_junction = r.Bool();
    p.speed_limit = r.Finite("a speed limit");
  }
  h.stop_lines.resize(r.Count(48));
  for (StopLine& l : h.stop_lines) {
    l.signal_id = r.Str();
    l.link_index = r.I32();
    l.lane_id = r.Str();
    l.left = r.V2("a stop line");
    l.right = r.V2("a stop line");
    l.lane_heading = r.Finite("a stop line heading");
  }
  h.stop_signs.resize(r.Count(36));
  for (StopSign& s : h.stop_signs) {
    s.id = r.Str();
    s.centre = r.V2("a stop sign");
    s.extent = r.V2("a stop sign");
  }
  const std::uint64_t ticks = r.U64();
  if (ticks > (r.size() - r.offset()) / 100) r.Fail("the tick count exceeds the rest of the file");
  trace.ticks.resize(static_cast<std::size_t>(ticks));
  for (std::size_t i = 0; i < trace.ticks.size(); ++i) {
    r.set_tick(static_cast<long long>(i));
    TickRecord& t = trace.ticks[i];
    t.tick = r.I64();
    EgoState& e = t.ego;
    e.pose = r.Pose("the ego pose");
    e.velocity = r.V2("the ego velocity");
    e.acceleration = r.V2("the ego acceleration");
    e.yaw_rate = r.Finite("the ego yaw rate");
    e.steer_angle = r.Finite("the ego steer angle");
    e.length = r.Finite("the ego length");
    e.width = r.Finite("the ego width");
    t.contacts.resize(r.Count(29));
    for (ContactEvent& c : t.contacts) {
      c.tick = r.I64();
      c.other.value = r.U32();
      const std::uint8_t kind = r.U8();
      if (kind > static_cast<std::uint8_t>(ActorKind::kStatic)) r.Fail("an actor kind is unknown");
      c.other_kind = static_cast<ActorKind>(kind);
      c.position = r.V2("a contact position");
    }
    t.signals.resize(r.Count(1));
    for (SignalState& s : t.signals) {
      const std::uint8_t state = r.U8();
      if (state > static_cast<std::uint8_t>(SignalState::kGreen))
        r.Fail("a signal state is unknown");
      s = static_cast<SignalState>(state);
    }
    t.background_vehicle_count = r.I32();
    t.background_mean_speed = r.Finite("the background speed");
    LaneFacts& l = t.lane;
    l.known = r.Bool();
    l.driving_lane = r.I32();
    l.driving_distance = r.F64();  // infinite when the net has no driving lane
    l.driving_width = r.Finite("a lane width");
    l.driving_heading = r.Finite("a lane heading");
    l.driving_in_junction = r.Bool();
    l.parking_distance = r.F64();  // infinite when the net has no parking lane
    l.parking_width = r.Finite("a lane width");
    if (std::isnan(l.driving_distance) || std::isnan(l.parking_distance)) {
      r.Fail("a lane distance is NaN");
    }
    l.lookahead.resize(r.Count(16));
    for (Vec2& p : l.lookahead) p = r.V2("a look-ahead point");
    t.blocked_test_active = r.Bool();
    t.wrong_direction_test_active = r.Bool();
    t.scenario_timeouts = r.I32();
    t.emergency_vehicle_checks.resize(r.Count(28));
    for (EmergencyVehicleCheck& c : t.emergency_vehicle_checks) {
      c.vehicle.value = r.U32();
      c.pose = r.Pose("an emergency vehicle pose");
    }
    if (read_info.format_version >= 2) {
      t.emergency_vehicles_active.resize(r.Count(28));
      for (EmergencyVehicleCheck& c : t.emergency_vehicles_active) {
        c.vehicle.value = r.U32();
        c.pose = r.Pose("an emergency vehicle pose");
      }
    }
  }
  r.set_tick(-1);
  if (r.offset() != r.size()) r.Fail("unexpected bytes after the last tick");
  if (info != nullptr) *info = read_info;
  return trace;
}

std::string HarnessStatus(const RouteRecord& record) {
  for (const char* status : {"Failed - Simulation crashed", "Failed - Agent crashed",
                             "Failed - Agent couldn't be set up",
                             "Failed - Agent's sensors were invalid", kStatusScenarioRefused}) {
    if (record.status == status) return status;
  }
  return "";
}

RouteRecord RescoreTrace(const Trace& trace, const TraceFileInfo& info) {
  RouteEvaluator evaluator(trace.header,
                           ProfileByName(info.profile, "trace " + trace.header.route_id));
  for (const TickRecord& tick : trace.ticks) {
    if (evaluator.Update(tick) != EndReason::kNone) break;
  }
  return evaluator.Finish(info.status_override);
}

int FirstJunctionIndex(const DenseRoute& route) {
  for (std::size_t i = 0; i < route.points.size(); ++i) {
    if (route.points[i].in_junction) return static_cast<int>(i) + 1;
  }
  return 0;
}

void WriteRouteFiles(const std::filesystem::path& routes_dir, const std::string& file_stem,
                     const Trace& trace, const RouteRecord& record, std::uint64_t seed,
                     const CriteriaParams& params) {
  TraceFileInfo info;
  info.record_id = record.route_id;
  info.profile = params.profile;
  info.status_override = HarnessStatus(record);
  info.seed = seed;
  WriteTrace(routes_dir / (file_stem + ".trace"), trace, info);

  RouteEvaluator evaluator(trace.header, params);
  for (const TickRecord& tick : trace.ticks) {
    if (evaluator.Update(tick) != EndReason::kNone) break;
  }
  using Json = nlohmann::ordered_json;
  Json json = Json::object();
  json["route_id"] = record.route_id;
  json["seed"] = seed;
  json["criteria_profile"] = params.profile;
  json["status"] = record.status;
  json["scores"] = Json{{"score_route", record.score_route},
                        {"score_penalty", record.score_penalty},
                        {"score_composed", record.score_composed}};
  json["ticks"] = trace.ticks.size();
  json["route_points"] = trace.header.route.points.size();
  json["first_junction"] = FirstJunctionIndex(trace.header.route);
  Json infractions = Json::array();
  for (const InfractionDetail& d : evaluator.Details()) {
    infractions.push_back(Json{{"key", d.key},
                               {"message", d.message},
                               {"coefficient", d.coefficient},
                               {"tick", d.tick},
                               {"time", TickToSeconds(d.tick)},
                               {"x", internal::PyRound(d.position.x, 3)},
                               {"y", internal::PyRound(d.position.y, 3)}});
  }
  json["infractions"] = infractions;
  Json comfort = Json::object();
  for (const ComfortMode mode : {ComfortMode::kBench2Drive, ComfortMode::kPhysical}) {
    const RouteComfort route = EvaluateComfort(trace.ticks, mode);
    Json windows = Json::array();
    for (const ComfortWindow& w : route.windows) {
      Json max_abs = Json::object();
      for (std::size_t q = 0; q < 6; ++q) max_abs[kComfortQuantities[q]] = w.max_abs[q];
      windows.push_back(Json{{"first_tick", w.first_tick},
                             {"frames", w.frames},
                             {"passed", w.passed},
                             {"failed", w.failed},
                             {"max_abs", max_abs}});
    }
    comfort[std::string(ToString(mode))] =
        Json{{"score", route.score}, {"passed", route.passed}, {"windows", windows}};
  }
  json["comfort"] = comfort;
  WriteBytesAtomically(routes_dir / (file_stem + ".loopbench.json"), json.dump(2) + "\n");
}

}  // namespace loopbench::metrics
