#pragma once

#include <memory>
#include <string>
#include <vector>

#include "bondsim/bondgraph/element_kind.h"
#include "bondsim/bondgraph/port.h"

namespace bondsim::bondgraph {

/// A point on the diagram canvas, in canvas units (1 unit = 1 px at 100 % zoom).
struct Point {
  double x = 0.0;  ///< right, canvas units
  double y = 0.0;  ///< down, canvas units
  friend bool operator==(const Point&, const Point&) = default;
};

/// Where and how a component sits on its document's canvas.
struct Placement {
  Point position;        ///< centre of the component's symbol
  int rotation = 0;      ///< degrees, one of 0, 90, 180, 270 (clockwise)
  bool flipped = false;  ///< mirrored left-right before rotating
  friend bool operator==(const Placement&, const Placement&) = default;
};

/// A named expression with units, e.g. m = 4.0 [kg].
struct Parameter {
  std::string name;   ///< identifier, unique within its owner
  std::string value;  ///< expression text (may use outer parameters)
  std::string units;  ///< free units text, e.g. "kg m^2"; informational
  int line = 0;       ///< source line, 0 when built in memory
  friend bool operator==(const Parameter& a, const Parameter& b) {
    return a.name == b.name && a.value == b.value && a.units == b.units;
  }
};

/// A named property of a component: a relation, a modulus, an initial value...
struct Property {
  std::string name;   ///< one of propertyNames(kind)
  std::string value;  ///< expression text
  friend bool operator==(const Property&, const Property&) = default;
};

/// A port as declared on a component, with its place on the symbol.
struct Port {
  PortSpec spec;              ///< name, kind, direction, dimension
  std::string side = "left";  ///< symbol side: left, right, top or bottom
  double offset = 0.5;        ///< 0-1 along that side
  friend bool operator==(const Port& a, const Port& b) {
    return a.spec.name == b.spec.name && a.spec.kind == b.spec.kind &&
           a.spec.direction == b.spec.direction && a.spec.dimension == b.spec.dimension &&
           a.side == b.side && a.offset == b.offset;
  }
};

/// One end of a bond or signal line: a component's port, or (component "")
/// a document port; `index` picks one bond of a vector port (0-based), -1 the whole port.
struct EndPoint {
  std::string component;  ///< component name in the same document; "" = document port
  std::string port;       ///< port name
  int index = -1;         ///< element of a vector port, or -1 for all of it
  friend bool operator==(const EndPoint&, const EndPoint&) = default;
};

/// A bond (power) or a signal line between two end points; power flows, or the
/// signal travels, from `from` to `to`.
struct Connection {
  EndPoint from;             ///< where it starts
  EndPoint to;               ///< where it ends (the half- or full arrow)
  std::vector<Point> route;  ///< intermediate corner points, canvas units
  int line = 0;              ///< source line, 0 when built in memory
  friend bool operator==(const Connection& a, const Connection& b) {
    return a.from == b.from && a.to == b.to && a.route == b.route;
  }
};

struct Document;

/// A component placed in a document: an elementary element, a signal block or
/// a word model (inline document, or a library reference by name).
struct Component {
  std::string name;                      ///< unique within the document
  ElementKind kind = ElementKind::Word;  ///< what it is
  Placement placement;                   ///< where it is drawn
  std::vector<Port> ports;               ///< declared ports (kinds with hasDeclaredPorts)
  std::vector<Property> properties;      ///< relations and settings, by name
  std::vector<Parameter> parameters;     ///< values that override the defaults inside
  std::string reference;                 ///< library component name; "" when inline or elementary
  std::unique_ptr<Document> document;    ///< inline word-model document, else null
  int line = 0;                          ///< source line, 0 when built in memory

  Component();
  ~Component();
  Component(Component&&) noexcept;
  Component& operator=(Component&&) noexcept;
  /// A deep copy (the inline document is copied too).
  Component clone() const;
  /// The property's value, or nullptr.
  const std::string* property(std::string_view key) const;
};

/// A document port: the inside face of one of its word model's ports.
struct DocumentPort {
  Port port;       ///< the same spec as the word model's port of that name
  Point position;  ///< where it is drawn on the document's boundary
  friend bool operator==(const DocumentPort&, const DocumentPort&) = default;
};

/// The inside of a word model (or of the whole model): components, bonds,
/// signal lines, document ports and parameter defaults.
struct Document {
  std::vector<Parameter> parameters;  ///< defaults; overridden by the owner's parameters
  std::vector<DocumentPort> ports;    ///< one per port of the owning word model
  std::vector<Component> components;  ///< in file order
  std::vector<Connection> bonds;      ///< power connections
  std::vector<Connection> signals;    ///< signal connections
  /// A deep copy.
  Document clone() const;
  /// The component with that name, or nullptr.
  const Component* component(std::string_view name) const;
  /// The component with that name, or nullptr (writable).
  Component* component(std::string_view name);
};

/// A named result the run reports: an expression over hierarchical names such
/// as `Chassis.Dynamics.Xc` (a signal output port, or a junction's variable).
struct Output {
  std::string name;        ///< column name, e.g. "Xc"
  std::string expression;  ///< what it measures
  int line = 0;            ///< source line
  std::string units;       ///< free units text as written, e.g. "m" or "rad/s"; "" unknown
  friend bool operator==(const Output& a, const Output& b) {
    return a.name == b.name && a.expression == b.expression && a.units == b.units;
  }
};

/// Default run settings stored with a model (the CLI and Run dialog override them).
struct RunSettings {
  double endTime = 10.0;                    ///< s
  double outputInterval = 0.01;             ///< s
  double maxStep = 0.0;                     ///< s, 0 = unlimited
  double relTol = 1e-6;                     ///< relative error
  double absTol = 1e-6;                     ///< absolute error
  bool suppressAlgebraicErrorTest = false;  ///< index-2 models: no error test on algebraic unknowns
  friend bool operator==(const RunSettings&, const RunSettings&) = default;
};

/// A whole bond-graph model: the top-level document plus model-wide data.
struct Model {
  std::string name;         ///< model name
  std::string description;  ///< free text
  std::vector<std::string>
      libraryPaths;  ///< folders searched for referenced components, relative to the file
  Document root;     ///< the top-level document (it has no ports)
  std::vector<Output> outputs;  ///< named outputs
  RunSettings run;              ///< default run settings
  std::string sourceFile;       ///< where it was read from ("" in memory)
};

/// A reusable word-model definition from a library folder (a `component` file).
struct ComponentDefinition {
  std::string name;         ///< library name, e.g. "Wheel"
  std::string description;  ///< free text
  std::vector<Port> ports;  ///< external ports
  Document document;        ///< its inside
  std::string sourceFile;   ///< the file it came from
};

}  // namespace bondsim::bondgraph
