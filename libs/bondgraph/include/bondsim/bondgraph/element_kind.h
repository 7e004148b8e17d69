#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bondsim/bondgraph/port.h"

namespace bondsim::bondgraph {

/// Every kind of component a document can hold.
enum class ElementKind {
  // elementary bond-graph components
  SE,            ///< effort source: e = `e`(t, params, inputs)
  SF,            ///< flow source: f = `f`(t, params, inputs)
  C,             ///< capacitor: q' = f, e = `e`(q); state q, initial `q0`
  I,             ///< inertia: p' = e, f = `f`(p); state p, initial `p0`
  R,             ///< resistor: e = `e`(f), or f = `f`(e) when that property is given instead
  TF,            ///< transformer, ports 1 -> 2: e1 = m e2, f2 = m f1, m = `m`
  GY,            ///< gyrator, ports 1 -> 2: e1 = r f2, e2 = r f1, r = `r`
  ZeroJunction,  ///< 0: common effort, signed flows sum to zero
  OneJunction,   ///< 1: common flow, signed efforts sum to zero
  // signal blocks
  Input,           ///< y = `y`(t, params)
  Function,        ///< y = `y`(inputs, t, params)
  Integrator,      ///< y' = u, y(0) = `y0`
  Differentiator,  ///< y = du/dt
  Summator,        ///< y = sum of inputs signed by `signs` (e.g. "+-+")
  Gain,            ///< y = `k` u
  Node,            ///< distribution node: every output equals the input
  XTPlot,          ///< display: records its inputs against time
  XYPlot,          ///< display: records input x against input y
  Ipc,             ///< pipe block: inputs go to the viewer as joint values (`joints`: their
                   ///< scene paths), outputs hold the viewer's probe replies (`probes`); one
                   ///< input may colour the viewer's trace instead (`trace-colour`)
  // hierarchy
  Word,  ///< word model: named ports over a document of its own
};

/// The file-format name of a kind: "SE", "SF", "C", "I", "R", "TF", "GY", "0", "1",
/// "input", "function", "integrator", "differentiator", "summator", "gain", "node",
/// "xt-plot", "xy-plot", "ipc", "word".
std::string_view kindName(ElementKind kind);
/// The kind with the given file-format name; nullopt when there is none.
std::optional<ElementKind> kindFromName(std::string_view name);
/// True for SE, SF, C, I, R, TF, GY and the junctions.
bool isBondGraphElement(ElementKind kind);
/// True for the signal blocks (Input ... Ipc).
bool isSignalBlock(ElementKind kind);
/// True when the user declares the ports (junctions, word models, summators,
/// functions, nodes, displays, ipc); false when the kind has a fixed port set.
bool hasDeclaredPorts(ElementKind kind);
/// The fixed ports of a kind (empty when hasDeclaredPorts): SE/SF "p" (out);
/// C/I/R "p" (in); TF/GY "1" (in) and "2" (out); Input "y"; Integrator,
/// Differentiator and Gain "u" -> "y".
std::vector<PortSpec> fixedPorts(ElementKind kind);
/// The property names a kind understands (e.g. C: "e", "q0"); the first is the
/// main relation.
std::vector<std::string> propertyNames(ElementKind kind);

/// The optional start-guess properties of a kind, each "<variable>_start" (e.g. "e_start" for
/// the effort of a one-port, "e1_start" for port 1 of a TF, "y_start" for a signal output):
/// Newton's first guess for that algebraic unknown at the start time. A function block takes
/// "<output>_start" for each output.
std::vector<std::string> startPropertyNames(ElementKind kind);

/// True for the properties that hold plain text, not an expression: `signs`, `title`,
/// `joints`, `probes` and the integrator's `error-control` (`on` or `off`).
bool isTextProperty(std::string_view name);

}  // namespace bondsim::bondgraph
