// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The vocabulary of the scenario language: behaviours and hooks with their arguments, actor
// kinds and models with their default sizes. One table, read by the parser and the docs test.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "loopbench/scenarios/scenario.h"

namespace loopbench::scenarios {

enum class ArgType { kNumber, kWord, kPoint, kPoints, kActors, kGap };

struct ArgSpec {
  const char* key;
  ArgType type;
  bool required{false};
  std::set<std::string> words{};  ///< kWord: the allowed words (empty: any).
};

struct BehaviourSpec {
  const char* name;
  Behaviour::Kind kind;
  std::vector<ArgSpec> args;
};

struct HookSpec {
  const char* name;
  std::vector<ArgSpec> args;  ///< The first is the shorthand argument.
};

const std::vector<BehaviourSpec>& BehaviourSpecs();
const BehaviourSpec* FindBehaviour(const std::string& name);
const std::vector<HookSpec>& HookSpecs();
const HookSpec* FindHook(const std::string& name);

/// The words `lane:` takes in a placement.
inline const std::set<std::string> kLaneWords = {
    "route",        "right",    "left",    "opposite",  "opposite_rightmost",
    "opposite_any", "sidewalk", "parking", "rightmost", "bike"};

/// Actor kinds and the models each takes; the first-listed default is DefaultModel.
const std::map<std::string, std::set<std::string>>& KindModels();
std::string DefaultModel(const std::string& kind);
/// Default footprint of a model, m.
struct Footprint {
  double length;
  double width;
};
Footprint DefaultFootprint(const std::string& model);

}  // namespace loopbench::scenarios
