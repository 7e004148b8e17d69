#include "model_edits.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "bondsim/bondgraph/connection_rules.h"
#include "bondsim/bondgraph/end_point_text.h"
#include "bondsim/bondgraph/model_io.h"
#include "component_factory.h"
#include "diagram_geometry.h"
#include "model_document.h"

namespace bondsim::modeller {

using bondgraph::Component;
using bondgraph::Connection;
using bondgraph::Document;
using bondgraph::EndPoint;
using bondgraph::Model;
using bondgraph::Point;
using bondgraph::PortKind;
using bondgraph::PortSpec;

namespace {

Component& find(Document& d, const std::string& name) {
  return ModelDocument::editableComponent(d, name);
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// the port an end point names, as seen from inside this document
std::optional<PortSpec> effectivePort(const ModelDocument& doc, const Document& d,
                                      const EndPoint& e) {
  if (e.component.empty()) {
    for (const auto& p : d.ports) {
      if (p.port.spec.name != e.port) continue;
      PortSpec s = p.port.spec;
      // a document port is the reverse of its word model's port
      if (s.kind == PortKind::Power)
        s.direction = s.direction == bondgraph::PowerDirection::In ? bondgraph::PowerDirection::Out
                                                                   : bondgraph::PowerDirection::In;
      else
        s.kind = s.kind == PortKind::SignalIn ? PortKind::SignalOut : PortKind::SignalIn;
      return s;
    }
    return std::nullopt;
  }
  const Component* c = d.component(e.component);
  if (c == nullptr) return std::nullopt;
  for (const auto& p : doc.portsOf(*c))
    if (p.spec.name == e.port) return p.spec;
  return std::nullopt;
}

}  // namespace

PortSpec normalised(PortSpec spec) {
  if (spec.kind != PortKind::Power)
    spec.direction = spec.kind == PortKind::SignalOut ? bondgraph::PowerDirection::Out
                                                      : bondgraph::PowerDirection::In;
  return spec;
}

namespace {

const char* directionText(bondgraph::PowerDirection d) {
  return d == bondgraph::PowerDirection::In ? "in" : "out";
}

}  // namespace

EditResult addComponent(ModelDocument& doc, const DocumentPath& path, const Component& component,
                        std::string* name) {
  std::string used;
  auto result =
      doc.edit(QObject::tr("Add %1").arg(QString::fromStdString(component.name)), [&](Model& m) {
        Document& d = ModelDocument::editableDocument(m, path);
        Component c = component.clone();
        c.name = uniqueName(d, c.name);
        used = c.name;
        d.components.push_back(std::move(c));
      });
  if (!result && name != nullptr) *name = used;
  return result;
}

EditResult newWordComponent(ModelDocument& doc, const DocumentPath& path, Point position,
                            std::string* name) {
  const Document* d = doc.document(path);
  if (d == nullptr) return "there is no document '" + pathText(path) + "'";
  const Component c =
      makeComponent(bondgraph::ElementKind::Word, uniqueName(*d, "Component"), position);
  return addComponent(doc, path, c, name);
}

EditResult removeItems(ModelDocument& doc, const DocumentPath& path, const Selection& s) {
  if (s.components.empty() && s.connections.empty()) return "nothing is selected";
  return doc.edit(QObject::tr("Delete"), [&](Model& m) {
    Document& d = ModelDocument::editableDocument(m, path);
    const auto drop = [&](std::vector<Connection>& list, bool signal) {
      std::vector<Connection> kept;
      for (std::size_t i = 0; i < list.size(); ++i) {
        const bool picked =
            std::find(s.connections.begin(), s.connections.end(),
                      ConnectionRef{signal, static_cast<int>(i)}) != s.connections.end();
        const bool touches =
            (!list[i].from.component.empty() && contains(s.components, list[i].from.component)) ||
            (!list[i].to.component.empty() && contains(s.components, list[i].to.component));
        if (!picked && !touches) kept.push_back(std::move(list[i]));
      }
      list = std::move(kept);
    };
    drop(d.bonds, false);
    drop(d.signals, true);
    std::erase_if(d.components, [&](const Component& c) { return contains(s.components, c.name); });
  });
}

EditResult moveComponents(ModelDocument& doc, const DocumentPath& path,
                          const std::vector<std::pair<std::string, Point>>& moves) {
  if (moves.empty()) return "nothing to move";
  return doc.edit(QObject::tr("Move"), [&](Model& m) {
    Document& d = ModelDocument::editableDocument(m, path);
    for (const auto& [name, p] : moves) find(d, name).placement.position = p;
  });
}

EditResult rotateComponents(ModelDocument& doc, const DocumentPath& path,
                            const std::vector<std::string>& names, int degrees) {
  if (names.empty()) return "select the components to rotate";
  return doc.edit(QObject::tr("Rotate"), [&](Model& m) {
    Document& d = ModelDocument::editableDocument(m, path);
    for (const auto& n : names) {
      int& r = find(d, n).placement.rotation;
      r = (((r + degrees) % 360) + 360) % 360;
    }
  });
}

EditResult flipComponents(ModelDocument& doc, const DocumentPath& path,
                          const std::vector<std::string>& names) {
  if (names.empty()) return "select the components to flip";
  return doc.edit(QObject::tr("Flip"), [&](Model& m) {
    Document& d = ModelDocument::editableDocument(m, path);
    for (const auto& n : names) find(d, n).placement.flipped = !find(d, n).placement.flipped;
  });
}

EditResult alignComponents(ModelDocument& doc, const DocumentPath& path,
                           const std::vector<std::string>& names, AlignEdge edge) {
  if (names.size() < 2) return "select at least two components to align";
  const Document* view = doc.document(path);
  if (view == nullptr) return "there is no document '" + pathText(path) + "'";
  // half extents on the canvas (rotation swaps width and height)
  const auto half = [&](const Component& c) {
    const SymbolSize s = symbolSize(c, doc.portsOf(c));
    const bool turned = c.placement.rotation % 180 != 0;
    return Point{(turned ? s.height : s.width) / 2, (turned ? s.width : s.height) / 2};
  };
  return doc.edit(QObject::tr("Align"), [&](Model& m) {
    Document& d = ModelDocument::editableDocument(m, path);
    const Component& first = find(d, names.front());
    const Point h0 = half(first), p0 = first.placement.position;
    for (std::size_t i = 1; i < names.size(); ++i) {
      Component& c = find(d, names[i]);
      const Point h = half(c);
      Point& p = c.placement.position;
      switch (edge) {
        case AlignEdge::Left:
          p.x = p0.x - h0.x + h.x;
          break;
        case AlignEdge::Right:
          p.x = p0.x + h0.x - h.x;
          break;
        case AlignEdge::Top:
          p.y = p0.y - h0.y + h.y;
          break;
        case AlignEdge::Bottom:
          p.y = p0.y + h0.y - h.y;
          break;
        case AlignEdge::HorizontalCentre:
          p.y = p0.y;
          break;
        case AlignEdge::VerticalCentre:
          p.x = p0.x;
          break;
      }
    }
  });
}

std::optional<std::string> connectionRefusal(const ModelDocument& doc, const DocumentPath& path,
                                             const EndPoint& a, const EndPoint& b,
                                             Connection* oriented) {
  bool readOnly = false;
  const Document* d = doc.document(path, &readOnly);
  if (d == nullptr) return "there is no document '" + pathText(path) + "'";
  if (readOnly) return "this document belongs to a library component and is read-only here";
  if (a == b) return "a port cannot be connected to itself";
  const auto sa = effectivePort(doc, *d, a), sb = effectivePort(doc, *d, b);
  if (!sa) return "there is no port '" + bondgraph::formatEndPoint(a) + "'";
  if (!sb) return "there is no port '" + bondgraph::formatEndPoint(b) + "'";
  EndPoint from = a, to = b;
  PortSpec fs = *sa, ts = *sb;
  // draw in either direction: the ends are swapped so power (or the signal) runs from -> to
  const bool bothPower = fs.kind == PortKind::Power && ts.kind == PortKind::Power;
  if ((bothPower && fs.direction == bondgraph::PowerDirection::In &&
       ts.direction == bondgraph::PowerDirection::Out) ||
      (fs.kind == PortKind::SignalIn && ts.kind == PortKind::SignalOut)) {
    std::swap(from, to);
    std::swap(fs, ts);
  }
  const bondgraph::PortRef fr{from.component, &fs}, tr{to.component, &ts};
  if (auto reason = bondgraph::connectionError(fr, tr)) return reason;
  if (bothPower && fs.direction == ts.direction)
    return "power directions clash: a bond runs from an 'out' port to an 'in' port, but '" +
           fr.label() + "' is '" + directionText(fs.direction) + "' and '" + tr.label() + "' is '" +
           directionText(ts.direction) + "'";
  for (const auto& list : {&d->bonds, &d->signals})
    for (const auto& c : *list)
      if ((c.from == from && c.to == to))
        return "'" + fr.label() + "' and '" + tr.label() + "' are already connected";
  if (oriented != nullptr) {
    oriented->from = from;
    oriented->to = to;
  }
  return std::nullopt;
}

EditResult connectPorts(ModelDocument& doc, const DocumentPath& path, const EndPoint& a,
                        const EndPoint& b, const std::vector<Point>& route) {
  Connection c;
  if (auto reason = connectionRefusal(doc, path, a, b, &c)) return reason;
  c.route = route;
  const bool power = effectivePort(doc, *doc.document(path), c.from)->kind == PortKind::Power;
  if (!(c.from == a)) std::reverse(c.route.begin(), c.route.end());
  return doc.edit(power ? QObject::tr("Add bond") : QObject::tr("Add signal line"), [&](Model& m) {
    Document& d = ModelDocument::editableDocument(m, path);
    (power ? d.bonds : d.signals).push_back(c);
  });
}

EditResult setRoute(ModelDocument& doc, const DocumentPath& path, ConnectionRef ref,
                    const std::vector<Point>& route) {
  return doc.edit(QObject::tr("Edit route"), [&](Model& m) {
    Document& d = ModelDocument::editableDocument(m, path);
    auto& list = ref.signal ? d.signals : d.bonds;
    if (ref.index < 0 || ref.index >= static_cast<int>(list.size()))
      throw std::runtime_error("there is no such connection");
    list[ref.index].route = route;
  });
}

EditResult setComponentValues(ModelDocument& doc, const DocumentPath& path, const std::string& name,
                              const std::vector<bondgraph::Property>& properties,
                              const std::vector<bondgraph::Parameter>& parameters) {
  return doc.edit(QObject::tr("Edit %1").arg(QString::fromStdString(name)), [&](Model& m) {
    Component& c = find(ModelDocument::editableDocument(m, path), name);
    c.properties = properties;
    c.parameters = parameters;
  });
}

EditResult setDocumentParameters(ModelDocument& doc, const DocumentPath& path,
                                 const std::vector<bondgraph::Parameter>& parameters) {
  return doc.edit(QObject::tr("Edit parameters"), [&](Model& m) {
    ModelDocument::editableDocument(m, path).parameters = parameters;
  });
}

EditResult setRunSettings(ModelDocument& doc, const bondgraph::RunSettings& run) {
  return doc.edit(QObject::tr("Run settings"), [&](Model& m) { m.run = run; });
}

std::string copyItems(const ModelDocument& doc, const DocumentPath& path, const Selection& s) {
  const Document* d = doc.document(path);
  if (d == nullptr) return {};
  Model clip;
  clip.name = "clipboard";
  clip.libraryPaths = doc.model().libraryPaths;
  for (const auto& c : d->components)
    if (contains(s.components, c.name)) clip.root.components.push_back(c.clone());
  const auto inside = [&](const EndPoint& e) {
    return !e.component.empty() && contains(s.components, e.component);
  };
  for (const auto& c : d->bonds)
    if (inside(c.from) && inside(c.to)) clip.root.bonds.push_back(c);
  for (const auto& c : d->signals)
    if (inside(c.from) && inside(c.to)) clip.root.signals.push_back(c);
  return clip.root.components.empty() ? std::string() : bondgraph::writeModelString(clip);
}

EditResult pasteItems(ModelDocument& doc, const DocumentPath& path, const std::string& text,
                      Point offset, std::vector<std::string>* names) {
  Model clip;
  try {
    clip = bondgraph::readModelString(text, "clipboard");
  } catch (const std::exception& e) {
    return std::string("the clipboard holds no components: ") + e.what();
  }
  if (clip.root.components.empty()) return "the clipboard holds no components";
  std::vector<std::string> used;
  auto result = doc.edit(QObject::tr("Paste"), [&](Model& m) {
    Document& d = ModelDocument::editableDocument(m, path);
    std::map<std::string, std::string> rename;
    for (auto& c : clip.root.components) {
      Component copy = c.clone();
      copy.name = uniqueName(d, c.name);
      rename[c.name] = copy.name;
      copy.placement.position.x += offset.x;
      copy.placement.position.y += offset.y;
      used.push_back(copy.name);
      d.components.push_back(std::move(copy));
    }
    const auto move = [&](std::vector<Connection>& from, std::vector<Connection>& to) {
      for (Connection c : from) {
        c.from.component = rename[c.from.component];
        c.to.component = rename[c.to.component];
        for (auto& p : c.route) p.x += offset.x, p.y += offset.y;
        to.push_back(std::move(c));
      }
    };
    move(clip.root.bonds, d.bonds);
    move(clip.root.signals, d.signals);
  });
  if (!result && names != nullptr) *names = used;
  return result;
}

}  // namespace bondsim::modeller
