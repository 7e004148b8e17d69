#include "xml_source.h"

#include <algorithm>
#include <cstring>
#include <set>

#include "bondsim/bondgraph/model_error.h"
#include "bondsim/files/line_index.h"
#include "number_text.h"

namespace bondsim::bondgraph::detail {

namespace {

constexpr unsigned kParseOptions = pugi::parse_default | pugi::parse_ws_pcdata_single;

bool isBlank(const char* text) {
  for (; *text != '\0'; ++text) {
    if (std::strchr(" \t\r\n", *text) == nullptr) return false;
  }
  return true;
}

}  // namespace

XmlSource::XmlSource(std::string_view text, std::string file)
    : file_(std::move(file)), lines_(text) {
  if (auto problem = files::leadingBomProblem(text)) throw ModelError(file_, 1, "", *problem);
  const pugi::xml_parse_result result =
      document_.load_buffer(text.data(), text.size(), kParseOptions, pugi::encoding_utf8);
  if (!result) {
    throw ModelError(file_, lineAt(result.offset), "",
                     std::string("malformed XML: ") + result.description());
  }
  if (!root()) throw ModelError(file_, 1, "", "malformed XML: no root element");
}

int XmlSource::lineAt(std::ptrdiff_t offset) const {
  return lines_.lineOf(offset);
}

int XmlSource::line(pugi::xml_node node) const {
  return lineAt(node.offset_debug());
}

void XmlSource::fail(pugi::xml_node node, const std::string& message) const {
  throw ModelError(file_, line(node), elementLabel(node), message);
}

void XmlSource::allowOnly(pugi::xml_node node, std::initializer_list<const char*> allowed) const {
  std::set<std::string_view> seen;  // a set: an element may carry very many attributes
  for (pugi::xml_attribute a : node.attributes()) {
    if (!seen.insert(a.name()).second)
      fail(node, std::string("duplicate attribute '") + a.name() + "'");
    const bool known = std::any_of(allowed.begin(), allowed.end(),
                                   [&](const char* n) { return std::strcmp(n, a.name()) == 0; });
    if (!known) fail(node, std::string("unknown attribute '") + a.name() + "'");
  }
}

std::string XmlSource::required(pugi::xml_node node, const char* name) const {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) fail(node, std::string("missing attribute '") + name + "'");
  return a.value();
}

std::optional<std::string> XmlSource::optional(pugi::xml_node node, const char* name) const {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) return std::nullopt;
  return std::string(a.value());
}

double XmlSource::number(pugi::xml_node node, const char* name, double fallback) const {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) return fallback;
  const auto value = parseNumber(a.value());
  if (!value) fail(node, std::string("attribute '") + name + "': bad number '" + a.value() + "'");
  return *value;
}

double XmlSource::requiredNumber(pugi::xml_node node, const char* name) const {
  required(node, name);
  return number(node, name, 0.0);
}

int XmlSource::integer(pugi::xml_node node, const char* name, int fallback) const {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) return fallback;
  const auto value = parseInteger(a.value());
  if (!value) fail(node, std::string("attribute '") + name + "': bad integer '" + a.value() + "'");
  return *value;
}

bool XmlSource::boolean(pugi::xml_node node, const char* name, bool fallback) const {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) return fallback;
  if (std::strcmp(a.value(), "true") == 0) return true;
  if (std::strcmp(a.value(), "false") == 0) return false;
  fail(node, std::string("attribute '") + name + "': expected 'true' or 'false', not '" +
                 a.value() + "'");
}

std::vector<pugi::xml_node> XmlSource::children(pugi::xml_node node,
                                                std::initializer_list<ChildRule> rules) const {
  std::vector<pugi::xml_node> out;
  std::size_t rank = 0;  // index of the rule the previous child matched
  std::size_t countAtRank = 0;
  for (pugi::xml_node child : node.children()) {
    if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata) {
      if (!isBlank(child.value())) fail(node, "unexpected text inside " + elementLabel(node));
      continue;
    }
    if (child.type() != pugi::node_element) continue;
    const auto rule = std::find_if(rules.begin(), rules.end(), [&](const ChildRule& r) {
      return std::strcmp(r.tag, child.name()) == 0;
    });
    if (rule == rules.end()) {
      fail(child,
           "unknown element <" + std::string(child.name()) + "> inside <" + node.name() + ">");
    }
    const auto index = static_cast<std::size_t>(rule - rules.begin());
    if (index < rank) {
      fail(child, "<" + std::string(child.name()) + "> must come before <" +
                      rules.begin()[rank].tag + "> inside <" + node.name() + ">");
    }
    countAtRank = index == rank ? countAtRank + 1 : 1;
    rank = index;
    if (rule->repeat == Repeat::Once && countAtRank > 1) {
      fail(child,
           "only one <" + std::string(child.name()) + "> is allowed inside <" + node.name() + ">");
    }
    out.push_back(child);
  }
  return out;
}

std::string XmlSource::text(pugi::xml_node node) const {
  std::string out;
  for (pugi::xml_node child : node.children()) {
    if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata) {
      out += child.value();
    } else if (child.type() == pugi::node_element) {
      fail(child, "<" + std::string(node.name()) + "> holds text only");
    }
  }
  return out;
}

std::string elementLabel(pugi::xml_node node) {
  std::string label = "<" + std::string(node.name());
  for (const char* key : {"name", "from", "to", "path"}) {
    if (const pugi::xml_attribute a = node.attribute(key)) {
      label += " " + std::string(key) + "=\"" + a.value() + "\"";
    }
  }
  return label + ">";
}

}  // namespace bondsim::bondgraph::detail
