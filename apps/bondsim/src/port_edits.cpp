#include "port_edits.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "bondsim/bondgraph/end_point_text.h"
#include "bondsim/bondgraph/model_io.h"
#include "component_factory.h"
#include "model_document.h"

namespace bondsim::modeller {

using bondgraph::Component;
using bondgraph::Connection;
using bondgraph::Document;
using bondgraph::EndPoint;
using bondgraph::Model;
using bondgraph::Point;
using bondgraph::PortSpec;

namespace {

Component& find(Document& d, const std::string& name) {
  return ModelDocument::editableComponent(d, name);
}

}  // namespace

double freePortOffset(const Component& component, const std::string& side) {
  // halves, then quarters, then eighths ... of the side, the middle first
  for (int parts = 2; parts <= 64; parts *= 2)
    for (int k = 1; k < parts; k += 2) {
      const double offset = static_cast<double>(k) / parts;
      const bool taken = std::any_of(
          component.ports.begin(), component.ports.end(), [&](const bondgraph::Port& p) {
            return p.side == side && std::abs(p.offset - offset) < 0.5 / parts;
          });
      if (!taken) return offset;
    }
  return 0.5;
}

EditResult addDocumentPort(ModelDocument& doc, const DocumentPath& path, const PortSpec& spec,
                           Point position) {
  if (path.empty()) return "the top document has no ports: open a component first";
  if (!bondgraph::isPortName(spec.name)) return "'" + spec.name + "' is not a port name";
  return doc.edit(QObject::tr("Add port %1").arg(QString::fromStdString(spec.name)), [&](Model& m) {
    Document& parent =
        ModelDocument::editableDocument(m, DocumentPath(path.begin(), path.end() - 1));
    Component& owner = find(parent, path.back());
    Document& inside = ModelDocument::editableDocument(m, path);
    for (const auto& p : owner.ports)
      if (p.spec.name == spec.name)
        throw std::runtime_error("'" + owner.name + "' already has a port '" + spec.name + "'");
    // the side follows the nearest edge of the document frame (0..600 x 0..400)
    const double dl = position.x, dr = 600 - position.x, dt = position.y, db = 400 - position.y;
    const double least = std::min({dl, dr, dt, db});
    bondgraph::Port port;
    port.spec = normalised(spec);
    port.side = least == dl ? "left" : least == dr ? "right" : least == dt ? "top" : "bottom";
    const bool vertical = port.side == "left" || port.side == "right";
    port.offset = std::clamp(vertical ? position.y / 400 : position.x / 600, 0.05, 0.95);
    owner.ports.push_back(port);
    inside.ports.push_back({port, position});
  });
}

EditResult addLibraryComponent(ModelDocument& doc, const DocumentPath& path,
                               const std::string& folder, const std::string& name,
                               bondgraph::Point position, std::string* used) {
  namespace fs = std::filesystem;
  bondgraph::ComponentDefinition definition;
  try {
    definition = bondgraph::readComponentFile(fs::path(folder) / (name + ".bgc"));
  } catch (const std::exception& e) {
    return std::string(e.what());
  }
  std::string library = fs::absolute(folder).lexically_normal().string();
  if (!doc.model().sourceFile.empty()) {
    const fs::path base = fs::absolute(doc.model().sourceFile).parent_path();
    library = fs::path(library).lexically_relative(base).string();
  }
  bool known = false;
  try {
    (void)doc.library().find(name, doc.model().sourceFile, 0, name);
    known = true;
  } catch (const std::exception&) {
  }
  std::string finalName;
  auto result = doc.edit(QObject::tr("Add %1").arg(QString::fromStdString(name)), [&](Model& m) {
    Document& d = ModelDocument::editableDocument(m, path);
    finalName = uniqueName(d, name);
    d.components.push_back(makeLibraryComponent(definition, finalName, position));
    if (!known) m.libraryPaths.push_back(library);
  });
  if (!result && used != nullptr) *used = finalName;
  return result;
}

EditResult addComponentPort(ModelDocument& doc, const DocumentPath& path,
                            const std::string& component, const bondgraph::Port& port) {
  if (!bondgraph::isPortName(port.spec.name)) return "'" + port.spec.name + "' is not a port name";
  return doc.edit(
      QObject::tr("Add port %1").arg(QString::fromStdString(port.spec.name)), [&](Model& m) {
        Component& c = find(ModelDocument::editableDocument(m, path), component);
        // an element with fixed ports may still take signal inputs that modulate it
        const bool modulation = !bondgraph::hasDeclaredPorts(c.kind) &&
                                bondgraph::isBondGraphElement(c.kind) &&
                                port.spec.kind == bondgraph::PortKind::SignalIn;
        if (!bondgraph::hasDeclaredPorts(c.kind) && !modulation)
          throw std::runtime_error(
              "'" + c.name + "' is a " + std::string(bondgraph::kindName(c.kind)) +
              ": its ports are fixed" +
              (bondgraph::isBondGraphElement(c.kind) ? "; it may take signal inputs only" : ""));
        if (modulation)
          for (const PortSpec& fixed : bondgraph::fixedPorts(c.kind))
            if (fixed.name == port.spec.name)
              throw std::runtime_error("'" + c.name + "' already has a port '" + port.spec.name +
                                       "'");
        if (!c.reference.empty())
          throw std::runtime_error("the ports of '" + c.name + "' come from library component '" +
                                   c.reference + "'");
        for (const auto& p : c.ports)
          if (p.spec.name == port.spec.name)
            throw std::runtime_error("'" + c.name + "' already has a port '" + port.spec.name +
                                     "'");
        c.ports.push_back(port);
        if (c.document) {
          // the inside face on the matching edge of the document frame
          const double o = port.offset;
          Point at{0, 400 * o};
          if (port.side == "right") at = {600, 400 * o};
          if (port.side == "top") at = {600 * o, 0};
          if (port.side == "bottom") at = {600 * o, 400};
          c.document->ports.push_back({c.ports.back(), at});
        }
      });
}

EditResult removeComponentPort(ModelDocument& doc, const DocumentPath& path,
                               const std::string& component, const std::string& port) {
  return doc.edit(QObject::tr("Remove port %1").arg(QString::fromStdString(port)), [&](Model& m) {
    Document& d = ModelDocument::editableDocument(m, path);
    Component& c = find(d, component);
    const auto before = c.ports.size();
    std::erase_if(c.ports, [&](const bondgraph::Port& p) { return p.spec.name == port; });
    if (c.ports.size() == before)
      throw std::runtime_error("'" + component + "' has no declared port '" + port + "'");
    const auto at = [&](const EndPoint& e, const std::string& comp) {
      return e.component == comp && e.port == port;
    };
    for (auto* list : {&d.bonds, &d.signals})
      std::erase_if(
          *list, [&](const Connection& k) { return at(k.from, component) || at(k.to, component); });
    if (c.document) {
      std::erase_if(c.document->ports,
                    [&](const bondgraph::DocumentPort& p) { return p.port.spec.name == port; });
      for (auto* list : {&c.document->bonds, &c.document->signals})
        std::erase_if(*list, [&](const Connection& k) { return at(k.from, "") || at(k.to, ""); });
    }
  });
}

}  // namespace bondsim::modeller
