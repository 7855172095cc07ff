// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// Private: reading XML input files with pugixml and reporting errors with line numbers.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <pugixml.hpp>

namespace loopbench::routes::internal {

/// A parsed XML file that remembers its text, so that element offsets map to lines.
class XmlInput {
 public:
  /// Reads and parses `file`; throws InputError when it is missing or malformed.
  explicit XmlInput(const std::filesystem::path& file);

  const pugi::xml_document& document() const { return document_; }
  const std::string& file_name() const { return file_name_; }
  /// 1-based line of a byte offset into the file.
  int LineOf(std::ptrdiff_t offset) const;
  /// "<name id="..."> (line N)"-style description of an element for error places.
  std::string Describe(const pugi::xml_node& node, const char* id_attribute = "id") const;

  /// Throws InputError at `node`; `what` is appended to the element description (e.g. "attribute
  /// x").
  [[noreturn]] void Fail(const pugi::xml_node& node, const std::string& what,
                         const std::string& reason) const;

  /// A required attribute's text; throws when absent.
  std::string RequiredText(const pugi::xml_node& node, const char* name) const;
  /// A required finite number; throws when absent or unparsable.
  double RequiredNumber(const pugi::xml_node& node, const char* name) const;
  /// An optional number; throws when present but unparsable.
  std::optional<double> OptionalNumber(const pugi::xml_node& node, const char* name) const;
  /// An optional integer; throws when present but unparsable.
  std::optional<int> OptionalInt(const pugi::xml_node& node, const char* name) const;

 private:
  std::string file_name_;
  std::string text_;
  pugi::xml_document document_;
};

/// Parses a whole string as a finite double (no trailing characters).
std::optional<double> ParseNumber(std::string_view text);

}  // namespace loopbench::routes::internal
