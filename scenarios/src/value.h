// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Values of the scenario language: literals, ranges, parameters and small formulas.
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "loopbench/common/random.h"
#include "loopbench/scenarios/scenario.h"

namespace loopbench::scenarios {

struct ValueNode {
  enum class Kind {
    kNumber,
    kWord,
    kParameter,
    kRange,
    kAdd,
    kSubtract,
    kMultiply,
    kDivide,
    kNegate,
    kCall
  };
  Kind kind{Kind::kNumber};
  double number{0.0};
  std::string text;  ///< kWord: the word; kParameter: the name; kCall: the function.
  std::vector<std::shared_ptr<const ValueNode>> children;
  SourceMark mark;
};

/// A value could not be evaluated (a word where a number is needed, unknown parameter, ...).
class ValueError : public std::runtime_error {
 public:
  ValueError(SourceMark mark, const std::string& reason)
      : std::runtime_error(reason), mark_(std::move(mark)) {}
  const SourceMark& mark() const { return mark_; }

 private:
  SourceMark mark_;
};

/// A literal number value (for defaults written in code).
Value NumberValue(double number);
/// Parses a scalar as written: a number, `$name`, a formula with `$name`s, or a word.
/// @throws ValueError on a malformed formula.
Value ParseScalar(const std::string& text, const SourceMark& mark);
/// A range node `{from: a, to: b}`.
Value RangeValue(Value from, Value to, const SourceMark& mark);
/// Every parameter name a value refers to.
void CollectParameters(const Value& value, std::vector<std::pair<std::string, SourceMark>>* out);

/// A sampled parameter: a number or a word.
struct Sampled {
  double number{0.0};
  std::string word;  ///< Non-empty for a word.
  bool is_word() const { return !word.empty(); }
};

/// Evaluates values for one episode: parameters by name, ranges sampled once per node.
class Evaluator {
 public:
  explicit Evaluator(std::uint64_t seed) : random_(seed) {}
  void SetParameter(const std::string& name, Sampled value) {
    parameters_[name] = std::move(value);
  }
  const std::map<std::string, Sampled>& parameters() const { return parameters_; }

  /// Number or word; a range is sampled the first time it is evaluated.
  Sampled Evaluate(const Value& value);
  /// @throws ValueError when it is a word.
  double Number(const Value& value, double fallback);
  std::string Word(const Value& value, const std::string& fallback);
  bool Flag(const Value& value, bool fallback);
  /// A fresh uniform draw (flow gaps, per-spawn choices).
  double Uniform(double low, double high) { return random_.Uniform(low, high); }

 private:
  Sampled EvaluateNode(const ValueNode& node);
  RandomStream random_;
  std::map<std::string, Sampled> parameters_;
  std::map<const ValueNode*, double> samples_;
};

}  // namespace loopbench::scenarios
