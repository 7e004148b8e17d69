#include "bondsim/scene/xml_reader.h"

#include <algorithm>
#include <optional>
#include <string>

#include <pugixml.hpp>

#include "bondsim/files/line_index.h"
#include "file_access.h"
#include "xml_text.h"

namespace bondsim::scene {

namespace {

using detail::LineIndex;
using detail::normaliseLineEnds;
using detail::snippetAt;

bool isBlank(const char* s) {
  for (; *s; ++s) {
    if (*s != ' ' && *s != '\t' && *s != '\n' && *s != '\r') return false;
  }
  return true;
}

// deeper trees are refused rather than risking the stack
constexpr int kMaxDepth = 256;

// recursive copy of one pugixml element into our tree
std::unique_ptr<Element> convert(const pugi::xml_node& node, const LineIndex& lines,
                                 const std::string& source, int depth = 1) {
  auto out = std::make_unique<Element>(node.name(), lines.lineOf(node.offset_debug()));
  if (depth > kMaxDepth) {
    throw SceneError(source, out->line,
                     "<" + out->name + ">: elements nested deeper than " +
                         std::to_string(kMaxDepth) + " levels");
  }
  for (const pugi::xml_attribute& a : node.attributes()) {
    if (out->hasAttribute(a.name())) {
      throw SceneError(source, out->line,
                       "<" + out->name + ">: duplicate attribute '" + std::string(a.name()) + "'");
    }
    out->attributes.push_back({a.name(), a.value()});
  }
  for (const pugi::xml_node& c : node.children()) {
    switch (c.type()) {
      case pugi::node_element:
        out->children.push_back(convert(c, lines, source, depth + 1));
        break;
      case pugi::node_pcdata:
      case pugi::node_cdata:
        if (!isBlank(c.value())) {
          throw SceneError(
              source, lines.lineOf(c.offset_debug()),
              "<" + out->name + ">: unexpected text content; scene files use attributes");
        }
        break;
      default:  // comments, processing instructions: not part of the model
        break;
    }
  }
  return out;
}

}  // namespace

Document readString(std::string_view xml, std::string sourceName) {
  if (auto problem = files::leadingBomProblem(xml)) throw SceneError(sourceName, 1, *problem);
  const std::string text = normaliseLineEnds(xml);
  const LineIndex lines(text);
  pugi::xml_document doc;
  const pugi::xml_parse_result result =
      doc.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!result) {
    throw SceneError(sourceName, lines.lineOf(result.offset),
                     std::string("XML syntax error: ") + result.description() +
                         snippetAt(text, static_cast<std::size_t>(result.offset)));
  }
  pugi::xml_node rootNode;
  for (const pugi::xml_node& c : doc.children()) {
    if (c.type() == pugi::node_pcdata && !isBlank(c.value())) {
      throw SceneError(sourceName, lines.lineOf(c.offset_debug()), "text outside the root element");
    }
    if (c.type() != pugi::node_element) continue;
    if (rootNode) {
      throw SceneError(
          sourceName, lines.lineOf(c.offset_debug()),
          "<" + std::string(c.name()) + ">: a second root element; only one is allowed");
    }
    rootNode = c;
  }
  if (!rootNode) throw SceneError(sourceName, 0, "no root element");
  Document out;
  out.root = convert(rootNode, lines, sourceName);
  out.sourceName = std::move(sourceName);
  return out;
}

Document readFile(const std::filesystem::path& file) {
  return readString(
      detail::readFileBounded(file, kMaxSceneFileBytes, "cannot open file for reading"),
      file.string());
}

}  // namespace bondsim::scene
