// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "value.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace loopbench::scenarios {

namespace {

using NodePtr = std::shared_ptr<const ValueNode>;

bool ParseNumber(const std::string& text, double* out) {
  if (text.empty()) return false;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(value)) return false;
  *out = value;
  return true;
}

/// Recursive-descent parser for + - * / ( ) numbers, $names and floor/min/max/abs calls.
class FormulaParser {
 public:
  FormulaParser(const std::string& text, const SourceMark& mark) : text_(text), mark_(mark) {}

  NodePtr Parse() {
    NodePtr node = Sum();
    Skip();
    if (pos_ != text_.size()) Fail("unexpected '" + text_.substr(pos_, 1) + "'");
    return node;
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const {
    throw ValueError(mark_, "bad formula '" + text_ + "': " + what);
  }
  void Skip() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool Accept(char c) {
    Skip();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  NodePtr Binary(ValueNode::Kind kind, NodePtr a, NodePtr b) {
    auto node = std::make_shared<ValueNode>();
    node->kind = kind;
    node->mark = mark_;
    node->children = {std::move(a), std::move(b)};
    return node;
  }
  NodePtr Sum() {
    NodePtr node = Product();
    for (;;) {
      if (Accept('+')) {
        node = Binary(ValueNode::Kind::kAdd, node, Product());
      } else if (Accept('-')) {
        node = Binary(ValueNode::Kind::kSubtract, node, Product());
      } else {
        return node;
      }
    }
  }
  NodePtr Product() {
    NodePtr node = Factor();
    for (;;) {
      if (Accept('*')) {
        node = Binary(ValueNode::Kind::kMultiply, node, Factor());
      } else if (Accept('/')) {
        node = Binary(ValueNode::Kind::kDivide, node, Factor());
      } else {
        return node;
      }
    }
  }
  std::string Name() {
    const size_t start = pos_;
    while (pos_ < text_.size() &&
           (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_')) {
      ++pos_;
    }
    return text_.substr(start, pos_ - start);
  }
  NodePtr Factor() {
    Skip();
    if (pos_ >= text_.size()) Fail("ends too early");
    if (Accept('(')) {
      NodePtr node = Sum();
      if (!Accept(')')) Fail("missing ')'");
      return node;
    }
    if (Accept('-')) {
      auto node = std::make_shared<ValueNode>();
      node->kind = ValueNode::Kind::kNegate;
      node->mark = mark_;
      node->children = {Factor()};
      return node;
    }
    if (Accept('$')) {
      const std::string name = Name();
      if (name.empty()) Fail("'$' must be followed by a parameter name");
      auto node = std::make_shared<ValueNode>();
      node->kind = ValueNode::Kind::kParameter;
      node->text = name;
      node->mark = mark_;
      return node;
    }
    const char c = text_[pos_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      const size_t start = pos_;
      while (pos_ < text_.size() && (std::isdigit(static_cast<unsigned char>(text_[pos_])) ||
                                     text_[pos_] == '.' || text_[pos_] == 'e')) {
        ++pos_;
      }
      double number = 0.0;
      if (!ParseNumber(text_.substr(start, pos_ - start), &number)) Fail("bad number");
      auto node = std::make_shared<ValueNode>();
      node->number = number;
      node->mark = mark_;
      return node;
    }
    const std::string function = Name();
    if (function != "floor" && function != "min" && function != "max" && function != "abs") {
      Fail(function.empty() ? "unexpected '" + std::string(1, c) + "'"
                            : "unknown function '" + function + "' (floor, min, max, abs)");
    }
    if (!Accept('(')) Fail("missing '(' after " + function);
    auto node = std::make_shared<ValueNode>();
    node->kind = ValueNode::Kind::kCall;
    node->text = function;
    node->mark = mark_;
    node->children.push_back(Sum());
    while (Accept(',')) node->children.push_back(Sum());
    if (!Accept(')')) Fail("missing ')'");
    const size_t want = (function == "min" || function == "max") ? 2 : 1;
    if (node->children.size() != want) Fail(function + " takes " + std::to_string(want));
    return node;
  }

  const std::string& text_;
  SourceMark mark_;
  size_t pos_{0};
};

void Collect(const ValueNode& node, std::vector<std::pair<std::string, SourceMark>>* out) {
  if (node.kind == ValueNode::Kind::kParameter) out->emplace_back(node.text, node.mark);
  for (const auto& child : node.children) Collect(*child, out);
}

}  // namespace

Value NumberValue(double number) {
  auto node = std::make_shared<ValueNode>();
  node->number = number;
  return Value(node);
}

Value ParseScalar(const std::string& text, const SourceMark& mark) {
  double number = 0.0;
  if (ParseNumber(text, &number)) {
    auto node = std::make_shared<ValueNode>();
    node->number = number;
    node->mark = mark;
    return Value(node);
  }
  if (text.find('$') != std::string::npos) return Value(FormulaParser(text, mark).Parse());
  if (text.find_first_of("+-*/(") != std::string::npos) {
    // Arithmetic without parameters ("2 + 20", "-0.425 * 3.5") is a formula too; anything
    // else with such characters is a word (e.g. a colour "#a0-b0").
    try {
      return Value(FormulaParser(text, mark).Parse());
    } catch (const ValueError&) {
    }
  }
  auto node = std::make_shared<ValueNode>();
  node->kind = ValueNode::Kind::kWord;
  node->text = text;
  node->mark = mark;
  return Value(node);
}

Value RangeValue(Value from, Value to, const SourceMark& mark) {
  auto node = std::make_shared<ValueNode>();
  node->kind = ValueNode::Kind::kRange;
  node->mark = mark;
  node->children = {from.shared(), to.shared()};
  return Value(node);
}

void CollectParameters(const Value& value, std::vector<std::pair<std::string, SourceMark>>* out) {
  if (!value.empty()) Collect(*value.node(), out);
}

Sampled Evaluator::Evaluate(const Value& value) {
  if (value.empty()) return {};
  return EvaluateNode(*value.node());
}

Sampled Evaluator::EvaluateNode(const ValueNode& node) {
  const auto number = [&](size_t i) {
    const Sampled s = EvaluateNode(*node.children[i]);
    if (s.is_word()) throw ValueError(node.mark, "'" + s.word + "' is not a number");
    return s.number;
  };
  switch (node.kind) {
    case ValueNode::Kind::kNumber:
      return {node.number, ""};
    case ValueNode::Kind::kWord:
      return {0.0, node.text};
    case ValueNode::Kind::kParameter: {
      const auto it = parameters_.find(node.text);
      if (it == parameters_.end()) {
        throw ValueError(node.mark, "unknown parameter '$" + node.text + "'");
      }
      return it->second;
    }
    case ValueNode::Kind::kRange: {
      const auto it = samples_.find(&node);
      if (it != samples_.end()) return {it->second, ""};
      const double low = number(0);
      const double high = number(1);
      if (high < low) throw ValueError(node.mark, "range 'from' is above 'to'");
      const double sample = high > low ? random_.Uniform(low, high) : low;
      samples_[&node] = sample;
      return {sample, ""};
    }
    case ValueNode::Kind::kAdd:
      return {number(0) + number(1), ""};
    case ValueNode::Kind::kSubtract:
      return {number(0) - number(1), ""};
    case ValueNode::Kind::kMultiply:
      return {number(0) * number(1), ""};
    case ValueNode::Kind::kDivide: {
      const double divisor = number(1);
      if (divisor == 0.0) throw ValueError(node.mark, "division by zero");
      return {number(0) / divisor, ""};
    }
    case ValueNode::Kind::kNegate:
      return {-number(0), ""};
    case ValueNode::Kind::kCall:
      if (node.text == "floor") return {std::floor(number(0)), ""};
      if (node.text == "abs") return {std::fabs(number(0)), ""};
      if (node.text == "min") return {std::min(number(0), number(1)), ""};
      return {std::max(number(0), number(1)), ""};
  }
  return {};
}

double Evaluator::Number(const Value& value, double fallback) {
  if (value.empty()) return fallback;
  const Sampled s = Evaluate(value);
  if (s.is_word()) throw ValueError(value.node()->mark, "'" + s.word + "' is not a number");
  return s.number;
}

std::string Evaluator::Word(const Value& value, const std::string& fallback) {
  if (value.empty()) return fallback;
  const Sampled s = Evaluate(value);
  if (!s.is_word()) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", s.number);
    return buffer;
  }
  return s.word;
}

bool Evaluator::Flag(const Value& value, bool fallback) {
  if (value.empty()) return fallback;
  const std::string word = Word(value, "");
  if (word == "true" || word == "yes" || word == "on" || word == "1") return true;
  if (word == "false" || word == "no" || word == "off" || word == "0") return false;
  throw ValueError(value.node()->mark, "'" + word + "' is not true or false");
}

}  // namespace loopbench::scenarios
