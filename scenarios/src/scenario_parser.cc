// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// YAML to Scenario. Every problem is collected with its line and column; parsing goes on after
// an error so that `loopbench validate` reports all of them at once.
#include <algorithm>
#include <set>

#include <yaml-cpp/yaml.h>

#include "loopbench/common/error.h"
#include "loopbench/scenarios/scenario_file.h"

#include "scenario_schema.h"
#include "value.h"

namespace loopbench::scenarios {

std::string SourceMark::ToString() const {
  std::string text = file;
  if (line > 0) text += ":" + std::to_string(line) + ":" + std::to_string(column);
  return text;
}

std::string Diagnostic::ToString() const { return where.ToString() + ": " + message; }

const ActorDecl* Scenario::FindActor(const std::string& actor_name) const {
  for (const ActorDecl& actor : actors) {
    if (actor.name == actor_name) return &actor;
  }
  return nullptr;
}

namespace {

std::string Join(const std::set<std::string>& words) {
  std::string list;
  for (const auto& word : words) list += (list.empty() ? "" : ", ") + word;
  return list;
}

class Parser {
 public:
  Parser(std::string file, std::vector<Diagnostic>* diagnostics)
      : file_(std::move(file)), diagnostics_(diagnostics) {}

  SourceMark Mark(const YAML::Node& node) const {
    const YAML::Mark mark = node.Mark();
    return {file_, mark.line >= 0 ? mark.line + 1 : 0, mark.column >= 0 ? mark.column + 1 : 0};
  }
  void Error(const SourceMark& where, const std::string& message) {
    diagnostics_->push_back({where, message});
  }
  void Error(const YAML::Node& node, const std::string& message) { Error(Mark(node), message); }

  /// Reports every key of `map` not in `allowed`; false when `map` is not a mapping.
  bool Keys(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& what) {
    if (!map.IsMap()) {
      Error(map, what + " must be a mapping");
      return false;
    }
    for (const auto& entry : map) {
      const std::string key = entry.first.Scalar();
      if (!allowed.contains(key)) {
        Error(entry.first,
              "unknown key '" + key + "' in " + what + " (allowed: " + Join(allowed) + ")");
      }
    }
    return true;
  }

  std::string Word(const YAML::Node& node, const std::string& what) {
    if (!node.IsScalar()) {
      Error(node, what + " must be a word");
      return "";
    }
    return node.Scalar();
  }

  /// A scalar, a formula or a range {from, to}.
  Value ParseValue(const YAML::Node& node, const std::string& what) {
    if (node.IsMap()) {
      if (!Keys(node, {"from", "to"}, what + " range")) return {};
      if (!node["from"] || !node["to"]) {
        Error(node, what + " range needs both 'from' and 'to'");
        return {};
      }
      const Value from = ParseValue(node["from"], what + " from");
      const Value to = ParseValue(node["to"], what + " to");
      const auto* a = from.node();
      const auto* b = to.node();
      if (a && b && a->kind == ValueNode::Kind::kNumber && b->kind == ValueNode::Kind::kNumber &&
          b->number < a->number) {
        Error(node, what + " range has 'from' above 'to'");
      }
      Value range = RangeValue(from, to, Mark(node));
      CollectParameters(range, &parameter_refs_);
      return range;
    }
    if (!node.IsScalar()) {
      Error(node, what + " must be a number, a word, a formula or {from, to}");
      return {};
    }
    try {
      Value value = ParseScalar(node.Scalar(), Mark(node));
      CollectParameters(value, &parameter_refs_);
      return value;
    } catch (const ValueError& error) {
      Error(error.mark(), error.what());
      return {};
    }
  }

  /// A value that must be a number (literal, formula, parameter or range), not a word.
  Value ParseNumber(const YAML::Node& node, const std::string& what) {
    Value value = ParseValue(node, what);
    if (value.node() && value.node()->kind == ValueNode::Kind::kWord) {
      Error(node, what + " must be a number, not '" + value.node()->text + "'");
    }
    return value;
  }

  /// A value that must be one of `words` (or a parameter that the run checks).
  Value ParseChoice(const YAML::Node& node, const std::set<std::string>& words,
                    const std::string& what) {
    Value value = ParseValue(node, what);
    if (value.node() && value.node()->kind == ValueNode::Kind::kWord &&
        !words.contains(value.node()->text)) {
      Error(node, "unknown " + what + " '" + value.node()->text + "' (" + Join(words) + ")");
    }
    return value;
  }

  Placement ParsePlacement(const YAML::Node& node, const std::string& what) {
    Placement placement;
    placement.mark = Mark(node);
    if (node.IsScalar()) {
      const std::string name = node.Scalar();
      if (name == "trigger") {
        placement.anchor = Anchor::kTrigger;
      } else if (name == "ego") {
        placement.anchor = Anchor::kEgo;
      } else if (name == "route_start") {
        placement.anchor = Anchor::kRoute;
      } else {
        placement.anchor = Anchor::kPoint;
        placement.ref = name;
        point_refs_.emplace_back(name, placement.mark);
      }
      return placement;
    }
    if (!Keys(node,
              {"from", "actor", "point", "at", "s", "lane", "lateral", "side", "heading",
               "junction", "stop_at_junction"},
              what)) {
      return placement;
    }
    int anchors = 0;
    if (node["from"]) {
      ++anchors;
      const std::string from = Word(node["from"], what + " 'from'");
      static const std::map<std::string, Anchor> kAnchors = {
          {"route", Anchor::kRoute},
          {"trigger", Anchor::kTrigger},
          {"junction_entry", Anchor::kJunctionEntry},
          {"junction_exit", Anchor::kJunctionExit},
          {"ego", Anchor::kEgo}};
      const auto it = kAnchors.find(from);
      if (it == kAnchors.end()) {
        Error(node["from"], "unknown anchor '" + from +
                                "' (route, trigger, junction_entry, junction_exit, ego; or "
                                "actor:, point:, at:)");
      } else {
        placement.anchor = it->second;
      }
    }
    if (node["actor"]) {
      ++anchors;
      placement.anchor = Anchor::kActor;
      placement.ref = Word(node["actor"], what + " actor");
      actor_refs_.emplace_back(placement.ref, Mark(node["actor"]));
    }
    if (node["point"]) {
      ++anchors;
      placement.anchor = Anchor::kPoint;
      placement.ref = Word(node["point"], what + " point");
      point_refs_.emplace_back(placement.ref, Mark(node["point"]));
    }
    if (node["at"]) {
      ++anchors;
      placement.anchor = Anchor::kAbsolute;
      const YAML::Node at = node["at"];
      if (!at.IsSequence() || at.size() != 2) {
        Error(at, what + " 'at' must be [x, y]");
      } else {
        placement.x = ParseNumber(at[0], what + " x");
        placement.y = ParseNumber(at[1], what + " y");
      }
    }
    if (anchors > 1) Error(node, what + " has more than one of from, actor, point, at");
    if (node["s"]) placement.s = ParseNumber(node["s"], what + " s");
    if (node["lane"]) {
      placement.lane = ParseChoice(node["lane"], kLaneWords, what + " lane");
    }
    if (node["lateral"]) placement.lateral = ParseNumber(node["lateral"], what + " lateral");
    if (node["side"]) placement.side = ParseChoice(node["side"], {"left", "right"}, what + " side");
    if (node["heading"]) placement.heading = ParseNumber(node["heading"], what + " heading");
    if (node["junction"]) placement.junction = ParseNumber(node["junction"], what + " junction");
    if (node["stop_at_junction"]) {
      const std::string flag = Word(node["stop_at_junction"], what + " stop_at_junction");
      placement.stop_at_junction = flag == "true";
      if (flag != "true" && flag != "false") {
        Error(node["stop_at_junction"], "stop_at_junction must be true or false");
      }
    }
    return placement;
  }

  Condition ParseCondition(const YAML::Node& node) {
    Condition condition;
    condition.mark = Mark(node);
    static const std::set<std::string> kKinds = {"ego_near",
                                                 "ego_time_to_arrival",
                                                 "time",
                                                 "ego_drove",
                                                 "ego_passed",
                                                 "ego_left_junction",
                                                 "actor_near_ego",
                                                 "actor_done",
                                                 "actor_ahead_of_ego",
                                                 "all",
                                                 "any"};
    std::set<std::string> allowed = kKinds;
    allowed.insert("delay");
    if (!Keys(node, allowed, "a condition")) return condition;
    std::string kind;
    for (const auto& entry : node) {
      const std::string key = entry.first.Scalar();
      if (!kKinds.contains(key)) continue;
      if (!kind.empty()) Error(entry.first, "a condition has one kind; use all/any to combine");
      kind = key;
    }
    if (node["delay"]) condition.delay = ParseNumber(node["delay"], "delay");
    if (kind.empty()) {
      Error(node, "a condition needs one of: " + Join(kKinds));
      return condition;
    }
    const YAML::Node body = node[kind];
    using Kind = Condition::Kind;
    if (kind == "all" || kind == "any") {
      condition.kind = kind == "all" ? Kind::kAll : Kind::kAny;
      if (!body.IsSequence() || body.size() == 0) {
        Error(body, kind + " needs a non-empty list of conditions");
      } else {
        for (const auto& child : body) condition.children.push_back(ParseCondition(child));
      }
    } else if (kind == "ego_near" || kind == "ego_time_to_arrival") {
      condition.kind = kind == "ego_near" ? Kind::kEgoNear : Kind::kEgoTimeToArrival;
      const std::string amount = kind == "ego_near" ? "distance" : "seconds";
      if (Keys(body, {"point", amount}, kind)) {
        if (!body["point"] || !body[amount]) {
          Error(body, kind + " needs 'point' and '" + amount + "'");
        } else {
          condition.point = ParsePlacement(body["point"], kind + " point");
          condition.amount = ParseNumber(body[amount], kind + " " + amount);
        }
      }
    } else if (kind == "time" || kind == "ego_drove") {
      condition.kind = kind == "time" ? Kind::kTime : Kind::kEgoDrove;
      condition.amount = ParseNumber(body, kind);
    } else if (kind == "ego_passed") {
      condition.kind = Kind::kEgoPassed;
      condition.point = ParsePlacement(body, "ego_passed point");
    } else if (kind == "ego_left_junction") {
      condition.kind = Kind::kEgoLeftJunction;
      condition.amount = body.IsScalar() && body.Scalar() == "true"
                             ? NumberValue(1.0)
                             : ParseNumber(body, "ego_left_junction junction");
    } else if (kind == "actor_near_ego") {
      condition.kind = Kind::kActorNearEgo;
      if (Keys(body, {"actor", "distance"}, kind)) {
        if (!body["actor"] || !body["distance"]) {
          Error(body, "actor_near_ego needs 'actor' and 'distance'");
        } else {
          condition.actor = ActorName(body["actor"]);
          condition.amount = ParseNumber(body["distance"], "actor_near_ego distance");
        }
      }
    } else {
      condition.kind = kind == "actor_done" ? Kind::kActorDone : Kind::kActorAheadOfEgo;
      condition.actor = ActorName(body);
    }
    return condition;
  }

  std::string ActorName(const YAML::Node& node) {
    const std::string name = Word(node, "an actor name");
    if (!name.empty()) actor_refs_.emplace_back(name, Mark(node));
    return name;
  }

  std::vector<std::string> ActorNames(const YAML::Node& node) {
    std::vector<std::string> names;
    if (node.IsSequence()) {
      for (const auto& item : node) names.push_back(ActorName(item));
    } else {
      names.push_back(ActorName(node));
    }
    return names;
  }

  void ParseArguments(const YAML::Node& body, const std::vector<ArgSpec>& specs,
                      const std::string& what, Behaviour* behaviour) {
    std::set<std::string> allowed;
    for (const ArgSpec& spec : specs) allowed.insert(spec.key);
    if (!Keys(body, allowed, what)) return;
    for (const ArgSpec& spec : specs) {
      const YAML::Node arg = body[spec.key];
      if (!arg) {
        if (spec.required) Error(body, what + " needs '" + spec.key + "'");
        continue;
      }
      const std::string label = what + " " + spec.key;
      switch (spec.type) {
        case ArgType::kNumber:
          behaviour->args.values[spec.key] = ParseNumber(arg, label);
          break;
        case ArgType::kWord:
          behaviour->args.values[spec.key] =
              spec.words.empty() ? ParseValue(arg, label) : ParseChoice(arg, spec.words, label);
          break;
        case ArgType::kPoint:
          behaviour->args.points[spec.key] = ParsePlacement(arg, label);
          break;
        case ArgType::kPoints:
          if (!arg.IsSequence() || arg.size() == 0) {
            Error(arg, label + " must be a non-empty list of points");
          } else {
            for (const auto& item : arg) {
              behaviour->args.point_lists[spec.key].push_back(ParsePlacement(item, label));
            }
          }
          break;
        case ArgType::kActors:
          behaviour->actors = ActorNames(arg);
          break;
        case ArgType::kGap:
          if (!arg.IsSequence() || arg.size() != 2) {
            Error(arg, label + " must be [min, max] metres (drawn anew for every spawn)");
          } else {
            behaviour->args.values[std::string(spec.key) + "_min"] = ParseNumber(arg[0], label);
            behaviour->args.values[std::string(spec.key) + "_max"] = ParseNumber(arg[1], label);
          }
          break;
      }
    }
  }

  Behaviour ParseHook(const YAML::Node& node) {
    Behaviour hook;
    hook.kind = Behaviour::Kind::kBackground;
    hook.mark = Mark(node);
    std::set<std::string> names;
    for (const HookSpec& spec : HookSpecs()) names.insert(spec.name);
    if (!node.IsMap() || node.size() != 1) {
      Error(node, "a background hook is a mapping with one hook name (" + Join(names) + ")");
      return hook;
    }
    const auto entry = *node.begin();
    hook.hook = entry.first.Scalar();
    const HookSpec* spec = FindHook(hook.hook);
    if (!spec) {
      Error(entry.first, "unknown background hook '" + hook.hook + "' (" + Join(names) + ")");
      return hook;
    }
    const YAML::Node body = entry.second;
    if (!body.IsMap()) {
      // Shorthand: the hook's main argument, or `true` for hooks without arguments.
      if (spec->args.empty()) {
        if (!(body.IsScalar() && body.Scalar() == "true") && !body.IsNull()) {
          Error(body, hook.hook + " takes no arguments (write 'true')");
        }
        return hook;
      }
      const ArgSpec& main = spec->args.front();
      if (main.type == ArgType::kPoint) {
        hook.args.points[main.key] = ParsePlacement(body, hook.hook);
      } else {
        hook.args.values[main.key] = ParseValue(body, hook.hook);
      }
      return hook;
    }
    ParseArguments(body, spec->args, hook.hook, &hook);
    return hook;
  }

  Behaviour ParseBehaviour(const YAML::Node& node) {
    Behaviour behaviour;
    behaviour.mark = Mark(node);
    std::set<std::string> names;
    for (const BehaviourSpec& spec : BehaviourSpecs()) names.insert(spec.name);
    if (!node.IsMap() || node.size() != 1) {
      Error(node, "a behaviour is a mapping with one behaviour name (" + Join(names) + ")");
      return behaviour;
    }
    const auto entry = *node.begin();
    const std::string name = entry.first.Scalar();
    const BehaviourSpec* spec = FindBehaviour(name);
    if (!spec) {
      Error(entry.first, "unknown behaviour '" + name + "' (" + Join(names) + ")");
      return behaviour;
    }
    behaviour.kind = spec->kind;
    const YAML::Node body = entry.second;
    using Kind = Behaviour::Kind;
    switch (spec->kind) {
      case Kind::kSequence:
      case Kind::kParallel:
      case Kind::kRace:
        if (!body.IsSequence() || body.size() == 0) {
          Error(body, name + " needs a non-empty list of behaviours");
        } else {
          for (const auto& child : body) behaviour.children.push_back(ParseBehaviour(child));
        }
        break;
      case Kind::kWait:
        behaviour.condition = ParseCondition(body);
        break;
      case Kind::kAppear:
      case Kind::kRemove:
      case Kind::kStop:
        behaviour.actors = ActorNames(body);
        break;
      case Kind::kBackground: {
        Behaviour hook = ParseHook(body);
        hook.mark = behaviour.mark;
        return hook;
      }
      default:
        ParseArguments(body, spec->args, name, &behaviour);
        break;
    }
    return behaviour;
  }

  ActorDecl ParseActor(const YAML::Node& node) {
    ActorDecl actor;
    actor.mark = Mark(node);
    if (!Keys(node, {"name", "kind", "model", "colour", "size", "spawn", "appear", "lights"},
              "an actor")) {
      return actor;
    }
    for (const char* key : {"name", "kind", "spawn"}) {
      if (!node[key]) Error(node, std::string("an actor needs '") + key + "'");
    }
    if (node["name"]) actor.name = Word(node["name"], "actor name");
    if (node["kind"]) {
      actor.kind = Word(node["kind"], "actor kind");
      if (!KindModels().contains(actor.kind)) {
        std::set<std::string> kinds;
        for (const auto& [kind, models] : KindModels()) kinds.insert(kind);
        Error(node["kind"], "unknown actor kind '" + actor.kind + "' (" + Join(kinds) + ")");
        actor.kind.clear();
      }
    }
    if (node["model"]) {
      actor.model = Word(node["model"], "actor model");
      if (!actor.kind.empty() && !KindModels().at(actor.kind).contains(actor.model)) {
        Error(node["model"], "unknown " + actor.kind + " model '" + actor.model + "' (" +
                                 Join(KindModels().at(actor.kind)) + ")");
      }
    } else if (!actor.kind.empty()) {
      actor.model = DefaultModel(actor.kind);
    }
    if (node["colour"]) actor.colour = Word(node["colour"], "actor colour");
    if (node["size"]) {
      const YAML::Node size = node["size"];
      if (!size.IsSequence() || size.size() != 2) {
        Error(size, "actor size must be [length, width] in metres");
      } else {
        actor.length = ParseNumber(size[0], "actor length");
        actor.width = ParseNumber(size[1], "actor width");
        for (const auto& item : size) {
          double number = 0.0;
          if (item.IsScalar() && YAML::convert<double>::decode(item, number) && number <= 0.0) {
            Error(item, "actor size must be positive");
          }
        }
      }
    }
    if (node["spawn"]) actor.spawn = ParsePlacement(node["spawn"], "actor spawn");
    if (node["appear"]) {
      actor.appear = Word(node["appear"], "actor appear");
      if (actor.appear != "start" && actor.appear != "trigger" && actor.appear != "hidden") {
        Error(node["appear"], "appear must be start, trigger or hidden");
      }
    }
    if (node["lights"]) actor.lights_on = Word(node["lights"], "actor lights") == "on";
    return actor;
  }

  /// The top level of a scenario file.
  void ParseDocument(const YAML::Node& root, Scenario* scenario) {
    static const std::set<std::string> kTopKeys = {
        "name", "type",      "extends",  "description",        "abilities",
        "town", "keypoints", "weather",  "parameters",         "trigger",
        "ego",  "points",    "actors",   "background",         "behaviour",
        "end",  "timeout",   "criteria", "background_vehicles"};
    if (!Keys(root, kTopKeys, "a scenario")) return;
    for (const auto& entry : root) scenario->key_marks[entry.first.Scalar()] = Mark(entry.first);
    if (root["extends"]) {
      ParseExtends(root, scenario);
      return;
    }
    if (!root["name"]) Error(root, "a scenario needs a 'name'");
    ParseRouteKeys(root, scenario);
    if (root["type"]) scenario->type = Word(root["type"], "type");
    if (root["abilities"]) {
      static const std::set<std::string> kAbilities = {"overtaking", "merging", "emergency_brake",
                                                       "give_way", "traffic_signs"};
      if (!root["abilities"].IsSequence()) Error(root["abilities"], "abilities must be a list");
      for (const auto& item : root["abilities"]) {
        const std::string ability = Word(item, "ability");
        if (!kAbilities.contains(ability)) {
          Error(item, "unknown ability '" + ability + "' (" + Join(kAbilities) + ")");
        }
        scenario->abilities.push_back(ability);
      }
    }
    if (root["parameters"]) {
      if (Keys(root["parameters"], AnyKey(root["parameters"]), "parameters")) {
        for (const auto& entry : root["parameters"]) {
          ParameterDecl parameter;
          parameter.name = entry.first.Scalar();
          parameter.mark = Mark(entry.first);
          YAML::Node value = entry.second;
          if (value.IsMap() && value["default"]) {
            Keys(value, {"default", "unit"}, "parameter " + parameter.name);
            if (value["unit"]) parameter.unit = Word(value["unit"], "unit");
            value = value["default"];
          }
          parameter.value = ParseValue(value, "parameter " + parameter.name);
          scenario->parameters.push_back(std::move(parameter));
        }
      }
    }
    if (root["ego"]) {
      if (Keys(root["ego"], {"start"}, "ego") && root["ego"]["start"]) {
        scenario->ego_start = ParsePlacement(root["ego"]["start"], "ego start");
      }
    }
    if (root["points"]) {
      if (Keys(root["points"], AnyKey(root["points"]), "points")) {
        for (const auto& entry : root["points"]) {
          scenario->points[entry.first.Scalar()] =
              ParsePlacement(entry.second, "point " + entry.first.Scalar());
        }
      }
    }
    if (root["actors"]) {
      if (!root["actors"].IsSequence()) Error(root["actors"], "actors must be a list");
      std::set<std::string> names;
      for (const auto& item : root["actors"]) {
        ActorDecl actor = ParseActor(item);
        if (!actor.name.empty() && !names.insert(actor.name).second) {
          Error(item, "duplicate actor name '" + actor.name + "'");
        }
        scenario->actors.push_back(std::move(actor));
      }
    }
    if (root["background"]) {
      if (!root["background"].IsSequence()) {
        Error(root["background"], "background must be a list of hooks");
      } else {
        for (const auto& item : root["background"]) scenario->background.push_back(ParseHook(item));
      }
    }
    if (root["behaviour"]) {
      scenario->behaviour = ParseBehaviour(root["behaviour"]);
    } else {
      scenario->behaviour.kind = Behaviour::Kind::kParallel;  // nothing to do
      scenario->behaviour.mark = Mark(root);
    }
    if (root["end"]) scenario->end = ParseCondition(root["end"]);
    if (root["timeout"]) scenario->timeout = ParseNumber(root["timeout"], "timeout");
    if (root["criteria"]) ParseCriteria(root["criteria"], scenario);
    CheckReferences(*scenario);
  }

  static std::set<std::string> AnyKey(const YAML::Node& map) {
    std::set<std::string> keys;
    if (map.IsMap()) {
      for (const auto& entry : map) keys.insert(entry.first.Scalar());
    }
    return keys;
  }

  void ParseCriteria(const YAML::Node& node, Scenario* scenario) {
    if (!node.IsSequence()) {
      Error(node, "criteria must be a list");
      return;
    }
    static const std::set<std::string> kCriteria = {"scenario_timeout",
                                                    "yield_to_emergency_vehicle", "collision"};
    for (const auto& item : node) {
      CriterionDecl criterion;
      criterion.mark = Mark(item);
      if (item.IsScalar()) {
        criterion.name = item.Scalar();
      } else if (item.IsMap() && item.size() == 1) {
        criterion.name = item.begin()->first.Scalar();
        const YAML::Node body = item.begin()->second;
        if (Keys(body, {"actor"}, criterion.name) && body["actor"]) {
          criterion.actor = ActorName(body["actor"]);
        }
      }
      if (!kCriteria.contains(criterion.name)) {
        Error(item, "unknown criterion '" + criterion.name + "' (" + Join(kCriteria) + ")");
      }
      if (criterion.name == "yield_to_emergency_vehicle" && criterion.actor.empty()) {
        Error(item, "yield_to_emergency_vehicle needs {actor: <the emergency vehicle>}");
      }
      scenario->criteria.push_back(criterion);
    }
  }

  /// Keys a route file may set on top of a type: town, route, weather, trigger, parameters.
  void ParseRouteKeys(const YAML::Node& root, Scenario* scenario) {
    if (root["name"]) scenario->name = Word(root["name"], "name");
    if (root["description"]) scenario->description = Word(root["description"], "description");
    if (root["town"]) scenario->town = Word(root["town"], "town");
    if (root["keypoints"]) {
      const YAML::Node keypoints = root["keypoints"];
      scenario->keypoints.clear();
      if (!keypoints.IsSequence() || keypoints.size() < 2) {
        Error(keypoints, "keypoints must be a list of at least two [x, y] points");
      } else {
        for (const auto& point : keypoints) {
          double x = 0.0;
          double y = 0.0;
          if (!point.IsSequence() || point.size() != 2 ||
              !YAML::convert<double>::decode(point[0], x) ||
              !YAML::convert<double>::decode(point[1], y)) {
            Error(point, "a keypoint must be [x, y] in metres");
          }
          scenario->keypoints.push_back({x, y});
        }
      }
    }
    if (root["weather"]) {
      int id = -1;
      if (!root["weather"].IsScalar() || !YAML::convert<int>::decode(root["weather"], id) ||
          !FindWeather(id)) {
        std::string ids;
        for (const Weather& weather : Bench2DriveWeathers()) {
          ids += (ids.empty() ? "" : ", ") + std::to_string(weather.id);
        }
        Error(root["weather"], "weather must be one of Bench2Drive's 23 weather ids (" + ids + ")");
      }
      scenario->weather = id;
    }
    if (root["trigger"]) scenario->trigger = ParsePlacement(root["trigger"], "trigger");
    if (root["background_vehicles"]) {
      int count = -1;
      if (!YAML::convert<int>::decode(root["background_vehicles"], count) || count < 0) {
        Error(root["background_vehicles"], "background_vehicles must be a count >= 0");
      }
      scenario->background_vehicles = count;
    }
  }

  void ParseExtends(const YAML::Node& root, Scenario* scenario) {
    static const std::set<std::string> kRouteKeys = {
        "name",    "extends",    "description",        "town", "keypoints", "weather",
        "trigger", "parameters", "background_vehicles"};
    for (const auto& entry : root) {
      if (!kRouteKeys.contains(entry.first.Scalar())) {
        Error(entry.first, "a file that extends a type may only set " + Join(kRouteKeys) + "; '" +
                               entry.first.Scalar() + "' belongs in the type");
      }
    }
    const std::string type = Word(root["extends"], "extends");
    std::filesystem::path template_file;
    try {
      template_file = ScenarioTypeFile(type);
    } catch (const InputError& error) {
      Error(root["extends"], error.reason());
      return;
    }
    auto key_marks = scenario->key_marks;
    *scenario = ParseScenarioFile(template_file, diagnostics_);
    scenario->type = scenario->type.empty() ? type : scenario->type;
    for (const auto& [key, mark] : key_marks) scenario->key_marks[key] = mark;
    ParseRouteKeys(root, scenario);
    if (root["parameters"]) {
      if (Keys(root["parameters"], AnyKey(root["parameters"]), "parameters")) {
        for (const auto& entry : root["parameters"]) {
          SetParameter(scenario, entry.first.Scalar(),
                       ParseValue(entry.second, "parameter " + entry.first.Scalar()),
                       Mark(entry.first));
        }
      }
    }
  }

  void SetParameter(Scenario* scenario, const std::string& name, Value value,
                    const SourceMark& where) {
    for (ParameterDecl& parameter : scenario->parameters) {
      if (parameter.name == name) {
        parameter.value = std::move(value);
        return;
      }
    }
    std::set<std::string> names;
    for (const ParameterDecl& parameter : scenario->parameters) names.insert(parameter.name);
    Error(where, "'" + scenario->name + "' has no parameter '" + name + "' (" +
                     (names.empty() ? "it takes none" : Join(names)) + ")");
  }

  void CheckReferences(const Scenario& scenario) {
    std::set<std::string> parameters = {"lane_width"};  // built in: the chosen lane's width
    for (const ParameterDecl& parameter : scenario.parameters) parameters.insert(parameter.name);
    for (const auto& [name, mark] : parameter_refs_) {
      if (!parameters.contains(name)) {
        Error(mark, "unknown parameter '$" + name + "' (declare it under parameters:)");
      }
    }
    std::set<std::string> actors;
    for (const ActorDecl& actor : scenario.actors) actors.insert(actor.name);
    for (const auto& [name, mark] : actor_refs_) {
      if (!actors.contains(name)) Error(mark, "unknown actor '" + name + "'");
    }
    for (const auto& [name, mark] : point_refs_) {
      if (!scenario.points.contains(name) && !actors.contains(name)) {
        Error(mark, "unknown point '" + name + "' (neither under points: nor an actor)");
      }
    }
    for (const ActorDecl& actor : scenario.actors) {
      if (actor.spawn.anchor == Anchor::kEgo) {
        Error(actor.spawn.mark, "an actor cannot spawn relative to the ego (use trigger)");
      }
    }
  }

 private:
  std::string file_;
  std::vector<Diagnostic>* diagnostics_;
  std::vector<std::pair<std::string, SourceMark>> parameter_refs_;
  std::vector<std::pair<std::string, SourceMark>> actor_refs_;
  std::vector<std::pair<std::string, SourceMark>> point_refs_;
};

}  // namespace

Scenario ParseScenarioFile(const std::filesystem::path& file, std::vector<Diagnostic>* diagnostics,
                           const ParameterOverrides& overrides) {
  Scenario scenario;
  scenario.file = file.string();
  if (!std::filesystem::is_regular_file(file)) {
    diagnostics->push_back({{file.string(), 0, 0}, "scenario file not found"});
    return scenario;
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::ParserException& error) {
    diagnostics->push_back({{file.string(), error.mark.line + 1, error.mark.column + 1},
                            "malformed YAML: " + error.msg});
    return scenario;
  }
  Parser parser(file.string(), diagnostics);
  parser.ParseDocument(root, &scenario);
  scenario.file = file.string();
  for (const auto& [name, text] : overrides) {
    YAML::Node node;
    try {
      node = YAML::Load(text);
    } catch (const YAML::Exception& error) {
      diagnostics->push_back(
          {{file.string(), 0, 0}, "parameter '" + name + "' = '" + text + "': " + error.what()});
      continue;
    }
    Parser override_parser("parameter " + name, diagnostics);
    parser.SetParameter(&scenario, name, override_parser.ParseValue(node, "parameter " + name),
                        {file.string(), 0, 0});
  }
  return scenario;
}

Scenario LoadScenario(const std::filesystem::path& file, const ParameterOverrides& overrides) {
  std::vector<Diagnostic> diagnostics;
  Scenario scenario = ParseScenarioFile(file, &diagnostics, overrides);
  if (!diagnostics.empty()) {
    std::string reason = diagnostics.front().message;
    for (size_t i = 1; i < diagnostics.size(); ++i) reason += "\n" + diagnostics[i].ToString();
    const auto& where = diagnostics.front().where;
    throw InputError(where.file,
                     where.line > 0
                         ? "line " + std::to_string(where.line) + ":" + std::to_string(where.column)
                         : "",
                     reason);
  }
  return scenario;
}

std::filesystem::path ScenarioTypesDir() { return LOOPBENCH_SCENARIO_TYPES_DIR; }

std::vector<std::string> ScenarioTypeNames() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(ScenarioTypesDir())) {
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::filesystem::path ScenarioTypeFile(const std::string& type) {
  const std::filesystem::path file = ScenarioTypesDir() / (type + ".yaml");
  if (std::filesystem::is_regular_file(file)) return file;
  std::string known;
  for (const auto& name : ScenarioTypeNames()) known += (known.empty() ? "" : ", ") + name;
  throw InputError("", "", "unknown scenario type '" + type + "' (built-in: " + known + ")");
}

}  // namespace loopbench::scenarios
