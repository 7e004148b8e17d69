#include "bondsim/bondgraph/trace_colour.h"
#include "bondsim/bondgraph/property_words.h"

#include <sstream>
#include <stdexcept>
#include <vector>

#include "number_text.h"

namespace bondsim::bondgraph {

namespace {

std::string scalarInputs(const Component& ipc) {
  std::string out;
  for (const Port& p : ipc.ports) {
    if (p.spec.kind != PortKind::SignalIn || p.spec.dimension != 1) continue;
    out += (out.empty() ? "'" : ", '") + p.spec.name + "'";
  }
  return out.empty() ? "none" : out;
}

}  // namespace

std::optional<TraceColour> traceColourOf(const Component& ipc) {
  const std::string* input = ipc.property("trace-colour");
  const std::string* units = ipc.property("trace-units");
  const std::string* range = ipc.property("trace-range");
  if (input == nullptr) {
    if (units != nullptr || range != nullptr) {
      throw std::invalid_argument(std::string("property '") +
                                  (units != nullptr ? "trace-units" : "trace-range") +
                                  "' needs a 'trace-colour' naming the input it describes");
    }
    return std::nullopt;
  }
  TraceColour colour;
  colour.input = *input;
  bool found = false;
  for (const Port& p : ipc.ports) {
    found = found ||
            (p.spec.kind == PortKind::SignalIn && p.spec.dimension == 1 && p.spec.name == *input);
  }
  if (!found) {
    throw std::invalid_argument("property 'trace-colour' names '" + *input +
                                "', which is not a scalar input of ipc block '" + ipc.name +
                                "' (it has " + scalarInputs(ipc) + ")");
  }
  if (units != nullptr) colour.units = *units;
  if (range != nullptr) {
    const auto parts = propertyWords(*range);
    const auto lo = parts.size() == 2 ? detail::parseNumber(parts[0]) : std::nullopt;
    const auto hi = parts.size() == 2 ? detail::parseNumber(parts[1]) : std::nullopt;
    if (!lo || !hi || !(*lo < *hi)) {
      throw std::invalid_argument("property 'trace-range' is '" + *range +
                                  "': write two numbers MIN MAX with MIN < MAX, e.g. '0 0.05'");
    }
    colour.min = *lo;
    colour.max = *hi;
  }
  return colour;
}

}  // namespace bondsim::bondgraph
