// the ipc block's trace colour channel: which input colours the viewer's probe trace
#pragma once

#include <optional>
#include <string>

#include "bondsim/bondgraph/model.h"

namespace bondsim::bondgraph {

/// The trace colour channel of an ipc block, from its properties `trace-colour` (the name of one
/// of its scalar signal inputs), `trace-units` (text) and `trace-range` ("MIN MAX").
struct TraceColour {
  std::string input;  ///< the ipc block's input port that carries the value, e.g. "err"
  std::string units;  ///< the value's units as text, e.g. "m"; may be empty
  double min = 0.0;   ///< colour map range, in `units`; min == max: the values seen so far
  double max = 0.0;   ///< upper end of the colour map range, in `units`
};

/// Reads the trace colour channel of `ipc` (an ElementKind::Ipc component); nullopt when it has
/// no `trace-colour`. Throws std::invalid_argument with the reason, e.g. "property 'trace-colour'
/// names 'er', which is not a scalar input of ipc block 'Pipe' (it has 'X', 'err')", for a
/// missing or vector input, units or a range without a channel, or a range that is not two
/// numbers with MIN < MAX.
std::optional<TraceColour> traceColourOf(const Component& ipc);

}  // namespace bondsim::bondgraph
