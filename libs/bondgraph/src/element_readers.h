// readers for the elements inside <document>: each checks its attributes and children
#pragma once

#include <string>
#include <vector>

#include "bondsim/bondgraph/model.h"
#include "xml_source.h"

namespace bondsim::bondgraph::detail {

/// The ports a document must mirror, and the element that declares them.
struct PortOwner {
  const std::vector<Port>* ports = nullptr;  ///< null for the top document (no ports)
  pugi::xml_node node;                       ///< the declaring element, for messages
  std::string description;                   ///< e.g. "word model 'Motor'"
  int depth = 0;                             ///< nesting level of the document, 0 at the top
};

/// The largest dimension a vector port may have [elements].
inline constexpr int kMaxPortDimension = 1000000;

/// The deepest nesting of inline word-model documents a file may have.
inline constexpr int kMaxDocumentDepth = 64;

/// Reads a `<document>`; `owner.ports` null means the top document.
Document readDocument(const XmlSource& source, pugi::xml_node node, const PortOwner& owner);
/// Reads a `<component>` (with its ports, properties, parameters and inline document) found
/// in a document at nesting level `depth`.
Component readComponent(const XmlSource& source, pugi::xml_node node, int depth);
/// Reads a `<port>`; with `position` it is a document port and may carry x and y.
Port readPort(const XmlSource& source, pugi::xml_node node, Point* position);
/// Reads a `<parameter>`, checking its name and the syntax of its value.
Parameter readParameter(const XmlSource& source, pugi::xml_node node);
/// Reads parameters from `nodes`, refusing duplicate names.
std::vector<Parameter> readParameters(const XmlSource& source,
                                      const std::vector<pugi::xml_node>& nodes);
/// Fails at `node` when `text` is not a valid expression (message "column N: ...").
void checkExpression(const XmlSource& source, pugi::xml_node node, const std::string& text);
/// Fails at the second of two ports with the same name.
void checkUniquePorts(const XmlSource& source, const std::vector<pugi::xml_node>& nodes,
                      const std::vector<Port>& ports);

}  // namespace bondsim::bondgraph::detail
