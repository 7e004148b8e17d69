#include "bondsim/bondgraph/model.h"

#include <utility>

#include "bondsim/bondgraph/model_error.h"

namespace bondsim::bondgraph {

Component::Component() = default;
Component::~Component() = default;
Component::Component(Component&&) noexcept = default;
Component& Component::operator=(Component&&) noexcept = default;

Component Component::clone() const {
  Component copy;
  copy.name = name;
  copy.kind = kind;
  copy.placement = placement;
  copy.ports = ports;
  copy.properties = properties;
  copy.parameters = parameters;
  copy.reference = reference;
  copy.line = line;
  if (document) copy.document = std::make_unique<Document>(document->clone());
  return copy;
}

const std::string* Component::property(std::string_view key) const {
  for (const Property& p : properties) {
    if (p.name == key) return &p.value;
  }
  return nullptr;
}

Document Document::clone() const {
  Document copy;
  copy.parameters = parameters;
  copy.ports = ports;
  copy.bonds = bonds;
  copy.signals = signals;
  copy.components.reserve(components.size());
  for (const Component& c : components) copy.components.push_back(c.clone());
  return copy;
}

const Component* Document::component(std::string_view wanted) const {
  for (const Component& c : components) {
    if (c.name == wanted) return &c;
  }
  return nullptr;
}

Component* Document::component(std::string_view wanted) {
  return const_cast<Component*>(std::as_const(*this).component(wanted));
}

ModelError::ModelError(std::string file, int line, std::string element, std::string message)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " +
                         (element.empty() ? "" : element + ": ") + message),
      file_(std::move(file)),
      line_(line),
      element_(std::move(element)),
      message_(std::move(message)) {}

}  // namespace bondsim::bondgraph
