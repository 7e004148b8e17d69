// a parsed XML file with line numbers and the checks every element reader needs
#pragma once

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <pugixml.hpp>

#include "bondsim/files/line_index.h"

namespace bondsim::bondgraph::detail {

/// How often a child element may appear.
enum class Repeat { Once, Many };

/// One allowed child of an element, in the fixed order.
struct ChildRule {
  const char* tag;  ///< element name
  Repeat repeat;    ///< at most once, or any number
};

/// A parsed XML text that knows its file name and the line of every element.
class XmlSource {
 public:
  /// Parses `text`; throws ModelError at the line of a syntax error, or at line 1 for a text
  /// that starts with two byte order marks.
  XmlSource(std::string_view text, std::string file);
  XmlSource(const XmlSource&) = delete;
  XmlSource& operator=(const XmlSource&) = delete;

  /// The root element.
  pugi::xml_node root() const { return document_.document_element(); }
  /// The file name used in messages.
  const std::string& file() const { return file_; }
  /// The 1-based line where `node` starts.
  int line(pugi::xml_node node) const;
  /// Throws ModelError at `node` with `message`.
  [[noreturn]] void fail(pugi::xml_node node, const std::string& message) const;

  /// Fails on any attribute of `node` not in `allowed`, and on an attribute given twice.
  void allowOnly(pugi::xml_node node, std::initializer_list<const char*> allowed) const;
  /// The attribute's text; fails when it is missing.
  std::string required(pugi::xml_node node, const char* name) const;
  /// The attribute's text, or nullopt when it is missing.
  std::optional<std::string> optional(pugi::xml_node node, const char* name) const;
  /// A finite number attribute, or `fallback` when missing; fails on bad syntax.
  double number(pugi::xml_node node, const char* name, double fallback) const;
  /// A required finite number attribute.
  double requiredNumber(pugi::xml_node node, const char* name) const;
  /// An integer attribute, or `fallback` when missing; fails on bad syntax.
  int integer(pugi::xml_node node, const char* name, int fallback) const;
  /// A "true"/"false" attribute, or `fallback` when missing.
  bool boolean(pugi::xml_node node, const char* name, bool fallback) const;

  /// The element children of `node`, checked against `rules` (known names, fixed order,
  /// single ones at most once); text other than white space is refused.
  std::vector<pugi::xml_node> children(pugi::xml_node node,
                                       std::initializer_list<ChildRule> rules) const;
  /// The text content of an element that may hold only text.
  std::string text(pugi::xml_node node) const;

 private:
  pugi::xml_document document_;
  std::string file_;
  files::LineIndex lines_;  // CR, LF and CRLF each end a line
  int lineAt(std::ptrdiff_t offset) const;
};

/// How an element is named in messages: `<component name="R1">`, `<bond from="A.p" to="B.p">`.
std::string elementLabel(pugi::xml_node node);

}  // namespace bondsim::bondgraph::detail
