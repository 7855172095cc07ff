// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Bench2Drive's result files: statistics_manager.py's checkpoint and merge_route_json.py's merged
// file, written with Python's json.dump(indent=4) layout so the bytes match.
#include "loopbench/metrics/results_io.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>
#include <system_error>
#include <utility>

#include <nlohmann/json.hpp>

#include "loopbench/common/error.h"

#include "py_format.h"

namespace loopbench::metrics {

namespace {

using Json = nlohmann::ordered_json;

/// The order Bench2Drive's RouteRecord creates its infraction lists in (PENALTY_NAME_DICT, then
/// route_timeout).
constexpr const char* kRecordInfractionOrder[] = {
    "collisions_layout",     "collisions_pedestrian",
    "collisions_vehicle",    "red_light",
    "stop_infraction",       "outside_route_lanes",
    "min_speed_infractions", "yield_emergency_vehicle_infractions",
    "scenario_timeouts",     "route_dev",
    "vehicle_blocked",       "route_timeout"};

/// The global record's 15 values, in statistics_manager's order, with their labels.
struct ValueLabel {
  const char* infraction_key;  ///< nullptr for the three score means.
  const char* label;
};
constexpr ValueLabel kValueLabels[] = {
    {nullptr, "Avg. driving score"},
    {nullptr, "Avg. route completion"},
    {nullptr, "Avg. infraction penalty"},
    {"collisions_pedestrian", "Collisions with pedestrians"},
    {"collisions_vehicle", "Collisions with vehicles"},
    {"collisions_layout", "Collisions with layout"},
    {"red_light", "Red lights infractions"},
    {"stop_infraction", "Stop sign infractions"},
    {"outside_route_lanes", "Off-road infractions"},
    {"route_dev", "Route deviations"},
    {"route_timeout", "Route timeouts"},
    {"vehicle_blocked", "Agent blocked"},
    {"yield_emergency_vehicle_infractions", "Yield emergency vehicles infractions"},
    {"scenario_timeouts", "Scenario timeouts"},
    {"min_speed_infractions", "Min speed infractions"}};

constexpr int kLengthDigits = 3;
constexpr int kScoreDigits = 6;

std::string Dump(const Json& json) { return json.dump(4, ' ', /*ensure_ascii=*/true); }

int NumInfractions(const RouteRecord& record) {
  std::size_t count = 0;
  for (const auto& [key, messages] : record.infractions) count += messages.size();
  return static_cast<int>(count);
}

Json InfractionsJson(const RouteRecord& record) {
  Json infractions = Json::object();
  for (const char* key : kRecordInfractionOrder) {
    const auto found = record.infractions.find(key);
    infractions[key] = found == record.infractions.end() ? Json::array() : Json(found->second);
  }
  for (const auto& [key, messages] : record.infractions) {
    if (!infractions.contains(key)) infractions[key] = messages;
  }
  return infractions;
}

Json RecordJson(const RouteRecord& record, bool with_index) {
  Json json = Json::object();
  if (with_index) json["index"] = record.index;
  json["route_id"] = record.route_id;
  json["scenario_name"] = record.scenario_type;
  json["weather_id"] = record.weather_id;
  json["save_name"] = record.save_name;
  json["status"] = record.status;
  json["num_infractions"] = NumInfractions(record);
  json["infractions"] = InfractionsJson(record);
  // A completed route's RC is Python's int 100 in Bench2Drive's files.
  const Json score_route = record.score_route == 100.0 ? Json(100) : Json(record.score_route);
  json["scores"] = Json{{"score_route", score_route},
                        {"score_penalty", record.score_penalty},
                        {"score_composed", record.score_composed}};
  json["meta"] = Json{{"route_length", record.route_length},
                      {"duration_game", record.duration_game},
                      {"duration_system", record.duration_system}};
  json["town_name"] = record.town;
  return json;
}

void WriteAtomically(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::path temporary = file;
  temporary += ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(temporary.string(), "", "cannot open for writing");
    out << text;
    out.flush();
    if (!out) throw InputError(temporary.string(), "", "write failed");
  }
  std::error_code error;
  std::filesystem::rename(temporary, file, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw InputError(file.string(), "", "cannot replace the file: " + error.message());
  }
}

// The outside-lanes message holds the metres as its 9th word (statistics_manager's parse).
double OutsideLanesKilometres(const std::vector<std::string>& messages) {
  if (messages.empty()) return 0.0;
  std::istringstream words(messages.front());
  std::string word;
  for (int i = 0; i <= 8 && (words >> word); ++i) {
    if (i == 8) {
      try {
        return std::stod(word) / 1000.0;
      } catch (const std::exception&) {
        return 0.0;
      }
    }
  }
  return 0.0;
}

std::size_t ListSize(const RouteRecord& record, const char* key) {
  const auto found = record.infractions.find(key);
  return found == record.infractions.end() ? 0 : found->second.size();
}

// statistics_manager.compute_global_statistics, for a finished run.
Json GlobalRecordJson(const std::vector<RouteRecord>& records, int route_count,
                      std::map<std::string, double>& infractions_per_km, Json& scores_mean) {
  std::string global_status = "Perfect";
  double mean_composed = 0.0;
  double mean_route = 0.0;
  double mean_penalty = 0.0;
  double total_length = 0.0;
  double duration_game = 0.0;
  double duration_system = 0.0;
  Json exceptions = Json::array();
  const double total = static_cast<double>(route_count);
  for (const RouteRecord& record : records) {
    mean_route += record.score_route / total;
    mean_penalty += record.score_penalty / total;
    mean_composed += record.score_composed / total;
    total_length += record.route_length;
    duration_game += record.duration_game;
    duration_system += record.duration_system;
    const bool failed = record.status.find("Failed") != std::string::npos;
    if (failed) {
      exceptions.push_back(Json::array({record.route_id, record.index, record.status}));
      global_status = "Failed";
    } else if (global_status == "Perfect" && record.status != "Perfect") {
      global_status = record.status;
    }
  }
  mean_composed = internal::PyRound(mean_composed, kScoreDigits);
  mean_route = internal::PyRound(mean_route, kScoreDigits);
  mean_penalty = internal::PyRound(mean_penalty, kScoreDigits);
  scores_mean = Json{{"score_composed", mean_composed},
                     {"score_route", mean_route},
                     {"score_penalty", mean_penalty}};

  Json std_dev = Json::object();
  if (route_count == 1) {
    std_dev = Json{{"score_composed", 0}, {"score_route", 0}, {"score_penalty", 0}};
  } else {
    double composed = 0.0;
    double route = 0.0;
    double penalty = 0.0;
    for (const RouteRecord& record : records) {
      composed += std::pow(record.score_composed - mean_composed, 2);
      route += std::pow(record.score_route - mean_route, 2);
      penalty += std::pow(record.score_penalty - mean_penalty, 2);
    }
    const double n = total - 1.0;
    std_dev = Json{{"score_composed", internal::PyRound(std::sqrt(composed / n), kLengthDigits)},
                   {"score_route", internal::PyRound(std::sqrt(route / n), kLengthDigits)},
                   {"score_penalty", internal::PyRound(std::sqrt(penalty / n), kLengthDigits)}};
  }

  double km_driven = 0.0;
  std::map<std::string, double> sums;
  for (const RouteRecord& record : records) {
    km_driven += record.route_length / 1000.0 * record.score_route / 100.0;
    for (const char* key : kRecordInfractionOrder) {
      const auto found = record.infractions.find(key);
      if (std::string_view(key) == "outside_route_lanes") {
        sums[key] +=
            found == record.infractions.end() ? 0.0 : OutsideLanesKilometres(found->second);
      } else {
        sums[key] += static_cast<double>(ListSize(record, key));
      }
    }
  }
  km_driven = std::max(km_driven, 0.001);
  Json infractions = Json::object();
  for (const char* key : kRecordInfractionOrder) {
    double value = sums[key];
    if (std::string_view(key) != "outside_route_lanes") value /= km_driven;
    value = internal::PyRound(value, kLengthDigits);
    infractions_per_km[key] = value;
    infractions[key] = value;
  }

  Json global = Json::object();
  global["index"] = -1;
  global["route_id"] = -1;
  global["status"] = global_status;
  global["infractions"] = infractions;
  global["scores_mean"] = scores_mean;
  global["scores_std_dev"] = std_dev;
  global["meta"] = Json{{"total_length", total_length},
                        {"duration_game", duration_game},
                        {"duration_system", duration_system},
                        {"exceptions", exceptions}};
  return global;
}

// ---- reading -------------------------------------------------------------------------------

/// Python's json writes NaN / Infinity as bare words, which are not JSON. Quote them so the
/// parser accepts the file and the field reader can name the offending field.
std::string QuoteNonFiniteWords(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      out += c;
      if (c == '\\' && i + 1 < text.size()) {
        out += text[++i];
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
      out += c;
      continue;
    }
    bool replaced = false;
    for (const std::string_view word : {"-Infinity", "Infinity", "NaN"}) {
      if (text.compare(i, word.size(), word) == 0) {
        out += '"';
        out += word;
        out += '"';
        i += word.size() - 1;
        replaced = true;
        break;
      }
    }
    if (!replaced) out += c;
  }
  return out;
}

class RecordReader {
 public:
  RecordReader(const std::string& file, std::size_t position, const Json& json)
      : file_(file), json_(json) {
    place_ = "record " + std::to_string(position);
    if (json.is_object()) {
      const auto id = json.find("route_id");
      if (id != json.end() && id->is_string()) place_ += " (" + id->get<std::string>() + ")";
    }
    if (!json.is_object()) Fail("", "is not a JSON object");
  }

  [[noreturn]] void Fail(const std::string& field, const std::string& reason) const {
    throw InputError(file_, place_, field.empty() ? reason : "field '" + field + "' " + reason);
  }

  const Json& Require(const Json& parent, const std::string& prefix, const char* key) const {
    const auto found = parent.find(key);
    if (found == parent.end()) Fail(prefix + key, "is missing");
    return *found;
  }

  std::string String(const char* key) const {
    const Json& value = Require(json_, "", key);
    if (!value.is_string()) Fail(key, "must be a string");
    return value.get<std::string>();
  }

  std::string OptionalString(const char* key) const {
    const auto found = json_.find(key);
    if (found == json_.end() || found->is_null()) return "";
    if (found->is_string()) return found->get<std::string>();
    if (found->is_number_integer()) return std::to_string(found->get<long long>());
    Fail(key, "must be a string");
  }

  double Number(const Json& parent, const std::string& prefix, const char* key) const {
    const Json& value = Require(parent, prefix, key);
    if (value.is_string()) {
      const auto text = value.get<std::string>();
      if (text == "NaN" || text == "Infinity" || text == "-Infinity") {
        Fail(prefix + key, "is " + text + ", not a finite number");
      }
    }
    if (!value.is_number()) Fail(prefix + key, "must be a number");
    const double number = value.get<double>();
    if (!std::isfinite(number)) Fail(prefix + key, "is not a finite number");
    return number;
  }

  const Json& Object(const char* key) const {
    const Json& value = Require(json_, "", key);
    if (!value.is_object()) Fail(key, "must be an object");
    return value;
  }

  RouteRecord Read(std::size_t position) const {
    RouteRecord record;
    record.index = static_cast<int>(position);
    if (const auto index = json_.find("index"); index != json_.end()) {
      if (!index->is_number_integer()) Fail("index", "must be an integer");
      record.index = index->get<int>();
    }
    record.route_id = String("route_id");
    if (record.route_id.empty()) Fail("route_id", "is empty");
    record.status = String("status");
    record.scenario_type = OptionalString("scenario_name");
    record.weather_id = OptionalString("weather_id");
    record.save_name = OptionalString("save_name");
    record.town = OptionalString("town_name");

    const Json& infractions = Object("infractions");
    for (const char* key : kRecordInfractionOrder) Require(infractions, "infractions.", key);
    for (const auto& [key, messages] : infractions.items()) {
      const std::string field = "infractions." + key;
      if (!messages.is_array()) Fail(field, "must be a list");
      std::vector<std::string>& list = record.infractions[key];
      for (const Json& message : messages) {
        if (!message.is_string()) Fail(field, "must hold strings");
        list.push_back(message.get<std::string>());
      }
    }

    const Json& scores = Object("scores");
    record.score_route = Number(scores, "scores.", "score_route");
    record.score_penalty = Number(scores, "scores.", "score_penalty");
    record.score_composed = Number(scores, "scores.", "score_composed");
    const Json& meta = Object("meta");
    record.route_length = Number(meta, "meta.", "route_length");
    record.duration_game = Number(meta, "meta.", "duration_game");
    record.duration_system = Number(meta, "meta.", "duration_system");

    if (const auto count = json_.find("num_infractions"); count != json_.end()) {
      if (!count->is_number_integer()) Fail("num_infractions", "must be an integer");
      if (count->get<long long>() != NumInfractions(record)) {
        Fail("num_infractions", "is " + std::to_string(count->get<long long>()) +
                                    " but the infraction lists hold " +
                                    std::to_string(NumInfractions(record)));
      }
    }
    return record;
  }

  const std::string& place() const { return place_; }

 private:
  std::string file_;
  std::string place_;
  const Json& json_;
};

}  // namespace

std::string RecordToJson(const RouteRecord& record) { return Dump(RecordJson(record, true)); }

void WriteCheckpoint(const std::filesystem::path& file, const std::vector<RouteRecord>& records,
                     int route_count) {
  const bool finished = route_count > 0 && static_cast<int>(records.size()) >= route_count;
  std::string entry_status = finished ? "Finished" : "Started";
  for (const RouteRecord& record : records) {
    if (record.status.find("Simulation crashed") != std::string::npos) {
      entry_status = "Crashed";
    } else if (record.status.find("Agent's sensors were invalid") != std::string::npos) {
      entry_status = "Rejected";
    }
  }

  Json checkpoint = Json::object();
  Json values = Json::array();
  Json labels = Json::array();
  if (finished) {
    std::map<std::string, double> per_km;
    Json scores_mean;
    checkpoint["global_record"] = GlobalRecordJson(records, route_count, per_km, scores_mean);
    for (const ValueLabel& entry : kValueLabels) {
      labels.push_back(entry.label);
      if (entry.infraction_key != nullptr) {
        values.push_back(internal::PyFloat(per_km[entry.infraction_key]));
      }
    }
    values.insert(values.begin(), {internal::PyFloat(scores_mean["score_composed"].get<double>()),
                                   internal::PyFloat(scores_mean["score_route"].get<double>()),
                                   internal::PyFloat(scores_mean["score_penalty"].get<double>())});
  } else {
    checkpoint["global_record"] = Json::object();
  }
  checkpoint["progress"] = Json::array({static_cast<int>(records.size()), route_count});
  Json list = Json::array();
  for (const RouteRecord& record : records) list.push_back(RecordJson(record, true));
  checkpoint["records"] = list;

  Json root = Json::object();
  root["_checkpoint"] = checkpoint;
  root["entry_status"] = entry_status;
  root["eligible"] = entry_status == "Finished";
  root["sensors"] = Json::array();
  root["values"] = values;
  root["labels"] = labels;
  WriteAtomically(file, Dump(root));
}

void WriteMerged(const std::filesystem::path& file, const std::vector<RouteRecord>& records,
                 int route_count) {
  std::vector<const RouteRecord*> sorted;
  sorted.reserve(records.size());
  for (const RouteRecord& record : records) sorted.push_back(&record);
  std::stable_sort(sorted.begin(), sorted.end(), [](const RouteRecord* a, const RouteRecord* b) {
    return a->route_id > b->route_id;
  });
  Json list = Json::array();
  for (const RouteRecord* record : sorted) list.push_back(RecordJson(*record, false));
  // merge_route_json.py sums before it sorts, in the checkpoints' record order.
  double composed_sum = 0.0;
  int successes = 0;
  for (const RouteRecord* record : MergeOrder(records)) {
    composed_sum += record->score_composed;
    if (IsSuccess(*record)) ++successes;
  }
  const double denominator = route_count > 0 ? static_cast<double>(route_count) : 1.0;
  Json root = Json::object();
  root["_checkpoint"] = Json{{"records", list}};
  root["driving score"] = composed_sum / denominator;
  root["success rate"] = static_cast<double>(successes) / denominator;
  root["eval num"] = static_cast<int>(records.size());
  WriteAtomically(file, Dump(root));
}

namespace {
/// (route number, repetition) of Bench2Drive's "RouteScenario_<N>_rep<R>", or nullopt for
/// another form (loopbench's named routes, "RouteScenario_Accident_1_rep0", keep file order).
std::optional<std::pair<long long, long long>> RouteNumber(const std::string& route_id) {
  constexpr std::string_view kPrefix = "RouteScenario_";
  const std::string_view id(route_id);
  if (id.substr(0, kPrefix.size()) != kPrefix) return std::nullopt;
  const std::size_t rep = id.find("_rep", kPrefix.size());
  if (rep == std::string_view::npos) return std::nullopt;
  const auto digits = [](std::string_view text) {
    return !text.empty() && text.size() <= 15 &&
           std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  const std::string_view number = id.substr(kPrefix.size(), rep - kPrefix.size());
  const std::string_view repetition = id.substr(rep + 4);
  if (!digits(number) || !digits(repetition)) return std::nullopt;
  return std::make_pair(std::stoll(std::string(number)), std::stoll(std::string(repetition)));
}

/// A merged file's records lost their checkpoint order: rank them by route number and
/// repetition (ids of another form after those, in file order).
void RankByRouteNumber(std::vector<RouteRecord>& records) {
  std::vector<std::size_t> order(records.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::vector<std::optional<std::pair<long long, long long>>> keys;
  for (const RouteRecord& record : records) keys.push_back(RouteNumber(record.route_id));
  std::stable_sort(order.begin(), order.end(), [&keys](std::size_t a, std::size_t b) {
    if (keys[a].has_value() != keys[b].has_value()) return keys[a].has_value();
    return keys[a].has_value() && *keys[a] < *keys[b];
  });
  for (std::size_t rank = 0; rank < order.size(); ++rank) {
    records[order[rank]].index = static_cast<int>(rank);
  }
}
}  // namespace

std::vector<RouteRecord> ReadRecords(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(name, "", "cannot open the results file");
  std::stringstream buffer;
  buffer << in.rdbuf();

  Json root;
  try {
    root = Json::parse(QuoteNonFiniteWords(buffer.str()));
  } catch (const Json::parse_error& error) {
    throw InputError(name, "byte " + std::to_string(error.byte), "is not valid JSON");
  }
  if (!root.is_object()) throw InputError(name, "top level", "is not a JSON object");
  const auto checkpoint = root.find("_checkpoint");
  if (checkpoint == root.end() || !checkpoint->is_object()) {
    throw InputError(name, "_checkpoint",
                     "is missing: not a Bench2Drive checkpoint or merged results file");
  }
  const auto list = checkpoint->find("records");
  if (list == checkpoint->end() || !list->is_array()) {
    throw InputError(name, "_checkpoint.records", "is missing or not a list");
  }

  std::vector<RouteRecord> records;
  std::map<std::string, std::size_t> seen;
  bool indexed = false;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const RecordReader reader(name, i, (*list)[i]);
    RouteRecord record = reader.Read(i);
    const auto [existing, inserted] = seen.emplace(record.route_id, i);
    if (!inserted) {
      reader.Fail("route_id", "duplicates record " + std::to_string(existing->second));
    }
    if ((*list)[i].is_object() && (*list)[i].contains("index")) indexed = true;
    records.push_back(std::move(record));
  }
  if (!indexed) RankByRouteNumber(records);
  return records;
}

}  // namespace loopbench::metrics
