#include "atomic_file.h"
#include "bondsim/bondgraph/end_point_text.h"
#include "bondsim/bondgraph/model_io.h"
#include "xml_writer.h"

namespace bondsim::bondgraph {

namespace {

using detail::XmlWriter;

const char* portKindText(PortKind kind) {
  switch (kind) {
    case PortKind::Power:
      return "power";
    case PortKind::SignalIn:
      return "in";
    case PortKind::SignalOut:
      return "out";
  }
  return "power";
}

// the attributes of a port, in the fixed order (x and y follow for document ports)
void writePortAttributes(XmlWriter& w, const Port& port) {
  w.attribute("name", port.spec.name);
  w.attribute("kind", portKindText(port.spec.kind));
  if (port.spec.kind == PortKind::Power) {
    w.attribute("direction", port.spec.direction == PowerDirection::In ? "in" : "out");
  }
  if (port.spec.dimension != 1) w.attribute("dimension", port.spec.dimension);
  w.attribute("side", port.side);
  w.attribute("offset", port.offset);
}

void writeParameter(XmlWriter& w, const Parameter& p) {
  w.start("parameter");
  w.attribute("name", p.name);
  w.attribute("value", p.value);
  if (!p.units.empty()) w.attribute("units", p.units);
  w.end();
}

void writeConnection(XmlWriter& w, const char* tag, const Connection& c) {
  w.start(tag);
  w.attribute("from", formatEndPoint(c.from));
  w.attribute("to", formatEndPoint(c.to));
  for (const Point& p : c.route) {
    w.start("point");
    w.attribute("x", p.x);
    w.attribute("y", p.y);
    w.end();
  }
  w.end();
}

void writeDocument(XmlWriter& w, const Document& d, bool top);

void writeComponent(XmlWriter& w, const Component& c) {
  w.start("component");
  w.attribute("name", c.name);
  w.attribute("kind", kindName(c.kind));
  w.attribute("x", c.placement.position.x);
  w.attribute("y", c.placement.position.y);
  if (c.placement.rotation != 0) w.attribute("rotation", c.placement.rotation);
  if (c.placement.flipped) w.attribute("flip", "true");
  if (!c.reference.empty()) w.attribute("ref", c.reference);
  for (const Port& p : c.ports) {
    w.start("port");
    writePortAttributes(w, p);
    w.end();
  }
  for (const Property& p : c.properties) {
    w.start("property");
    w.attribute("name", p.name);
    w.attribute("value", p.value);
    w.end();
  }
  for (const Parameter& p : c.parameters) writeParameter(w, p);
  if (c.document) writeDocument(w, *c.document, false);
  w.end();
}

void writeDocument(XmlWriter& w, const Document& d, bool top) {
  w.start("document");
  if (!top) {
    for (const Parameter& p : d.parameters) writeParameter(w, p);
  }
  for (const DocumentPort& p : d.ports) {
    w.start("port");
    writePortAttributes(w, p.port);
    w.attribute("x", p.position.x);
    w.attribute("y", p.position.y);
    w.end();
  }
  for (const Component& c : d.components) writeComponent(w, c);
  for (const Connection& c : d.bonds) writeConnection(w, "bond", c);
  for (const Connection& c : d.signals) writeConnection(w, "signal", c);
  w.end();
}

}  // namespace

std::string writeModelString(const Model& model) {
  XmlWriter w;
  w.start("bondgraph");
  w.attribute("version", "1");
  w.attribute("name", model.name);
  if (!model.description.empty()) w.textElement("description", model.description);
  for (const std::string& path : model.libraryPaths) {
    w.start("library");
    w.attribute("path", path);
    w.end();
  }
  w.start("run");
  w.attribute("end", model.run.endTime);
  w.attribute("interval", model.run.outputInterval);
  w.attribute("max-step", model.run.maxStep);
  w.attribute("rtol", model.run.relTol);
  w.attribute("atol", model.run.absTol);
  if (model.run.suppressAlgebraicErrorTest) w.attribute("suppress-alg", "true");
  w.end();
  for (const Parameter& p : model.root.parameters) writeParameter(w, p);
  writeDocument(w, model.root, true);
  for (const Output& o : model.outputs) {
    w.start("output");
    w.attribute("name", o.name);
    w.attribute("expression", o.expression);
    if (!o.units.empty()) w.attribute("units", o.units);
    w.end();
  }
  w.end();
  return w.text();
}

void writeModelFile(const Model& model, const std::filesystem::path& file) {
  detail::writeFileAtomically(file, writeModelString(model));
}

std::string writeComponentString(const ComponentDefinition& definition) {
  XmlWriter w;
  w.start("component-definition");
  w.attribute("version", "1");
  w.attribute("name", definition.name);
  if (!definition.description.empty()) w.textElement("description", definition.description);
  for (const Port& p : definition.ports) {
    w.start("port");
    writePortAttributes(w, p);
    w.end();
  }
  writeDocument(w, definition.document, false);
  w.end();
  return w.text();
}

void writeComponentFile(const ComponentDefinition& definition, const std::filesystem::path& file) {
  detail::writeFileAtomically(file, writeComponentString(definition));
}

}  // namespace bondsim::bondgraph
