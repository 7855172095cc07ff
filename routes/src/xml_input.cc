// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "xml_input.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "loopbench/common/error.h"

namespace loopbench::routes::internal {

std::optional<double> ParseNumber(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) {
    text.remove_prefix(1);
  }
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) {
    text.remove_suffix(1);
  }
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

XmlInput::XmlInput(const std::filesystem::path& file) : file_name_(file.string()) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    throw InputError(file_name_, "", "file not found");
  }
  std::ifstream stream(file, std::ios::binary);
  if (!stream) throw InputError(file_name_, "", "cannot open the file");
  std::ostringstream buffer;
  buffer << stream.rdbuf();
  text_ = buffer.str();
  // parse_default keeps offset_debug() usable, which gives element lines for error messages.
  const pugi::xml_parse_result result =
      document_.load_buffer(text_.data(), text_.size(), pugi::parse_default, pugi::encoding_auto);
  if (!result) {
    throw InputError(file_name_, "line " + std::to_string(LineOf(result.offset)),
                     std::string("malformed XML: ") + result.description());
  }
}

int XmlInput::LineOf(std::ptrdiff_t offset) const {
  const auto end = text_.begin() + std::clamp<std::ptrdiff_t>(offset, 0, std::ssize(text_));
  return 1 + static_cast<int>(std::count(text_.begin(), end, '\n'));
}

std::string XmlInput::Describe(const pugi::xml_node& node, const char* id_attribute) const {
  std::string place = std::string("<") + node.name();
  if (const pugi::xml_attribute id = node.attribute(id_attribute)) {
    place += std::string(" ") + id_attribute + "=\"" + id.value() + "\"";
  } else {
    // Elements without ids (connections) are named by their ends.
    for (const char* name : {"from", "to"}) {
      if (const pugi::xml_attribute end = node.attribute(name)) {
        place += std::string(" ") + name + "=\"" + end.value() + "\"";
      }
    }
  }
  place += ">";
  return place;
}

void XmlInput::Fail(const pugi::xml_node& node, const std::string& what,
                    const std::string& reason) const {
  std::string place = Describe(node);
  if (!what.empty()) place += " " + what;
  place += " (line " + std::to_string(LineOf(node.offset_debug())) + ")";
  throw InputError(file_name_, place, reason);
}

std::string XmlInput::RequiredText(const pugi::xml_node& node, const char* name) const {
  const pugi::xml_attribute attribute = node.attribute(name);
  if (!attribute) Fail(node, std::string("attribute ") + name, "missing");
  return attribute.value();
}

double XmlInput::RequiredNumber(const pugi::xml_node& node, const char* name) const {
  const pugi::xml_attribute attribute = node.attribute(name);
  if (!attribute) Fail(node, std::string("attribute ") + name, "missing");
  const std::optional<double> value = ParseNumber(attribute.value());
  if (!value) {
    Fail(node, std::string("attribute ") + name,
         std::string("\"") + attribute.value() + "\" is not a number");
  }
  return *value;
}

std::optional<double> XmlInput::OptionalNumber(const pugi::xml_node& node, const char* name) const {
  if (!node.attribute(name)) return std::nullopt;
  return RequiredNumber(node, name);
}

std::optional<int> XmlInput::OptionalInt(const pugi::xml_node& node, const char* name) const {
  const pugi::xml_attribute attribute = node.attribute(name);
  if (!attribute) return std::nullopt;
  const std::string_view text = attribute.value();
  int value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) {
    Fail(node, std::string("attribute ") + name,
         std::string("\"") + attribute.value() + "\" is not an integer");
  }
  return value;
}

}  // namespace loopbench::routes::internal
