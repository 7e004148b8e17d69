#include "bondsim/coupling/viewer_binding.h"

#include "bondsim/bondgraph/property_words.h"
#include "bondsim/bondgraph/trace_colour.h"

#include <unistd.h>

#include <algorithm>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace bondsim::coupling {

namespace {

// "Port" for a scalar port, "Port.i" for element i of a vector port
std::vector<std::string> elementNames(const bondgraph::Component& c, bondgraph::PortKind kind) {
  std::vector<std::string> names;
  for (const auto& p : c.ports) {
    if (p.spec.kind != kind) continue;
    if (p.spec.dimension == 1) {
      names.push_back(p.spec.name);
    } else {
      for (int i = 0; i < p.spec.dimension; ++i)
        names.push_back(p.spec.name + "." + std::to_string(i));
    }
  }
  return names;
}

}  // namespace

ViewerBinding bindToViewer(const bondgraph::Model& model, const dae::CompiledModel& compiled) {
  const bondgraph::Component* ipcBlock = nullptr;
  for (const auto& c : model.root.components) {
    if (c.kind == bondgraph::ElementKind::Ipc) ipcBlock = &c;
  }
  if (ipcBlock == nullptr) {
    throw std::runtime_error(model.sourceFile +
                             ": a viewer connection needs an ipc block in the top document");
  }
  const std::string where = model.sourceFile + ":" + std::to_string(ipcBlock->line) +
                            ": <component name=\"" + ipcBlock->name + "\">: ";
  ViewerBinding b;
  b.blockName = ipcBlock->name;
  b.hello.modelName = model.name;
  b.hello.pid = static_cast<std::int32_t>(getpid());

  // the trace colour channel: one scalar input that is not a joint
  std::optional<bondgraph::TraceColour> colour;
  try {
    colour = bondgraph::traceColourOf(*ipcBlock);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(where + e.what());
  }
  // joints: one scene path per input element
  auto inputs = elementNames(*ipcBlock, bondgraph::PortKind::SignalIn);
  if (colour) {
    inputs.erase(std::find(inputs.begin(), inputs.end(), colour->input));
    b.hello.colourName = ipcBlock->name + "." + colour->input;
    b.hello.colourUnits = colour->units;
    b.hello.colourMin = colour->min;
    b.hello.colourMax = colour->max;
  }
  const std::string* joints = ipcBlock->property("joints");
  b.hello.jointNames = joints ? bondgraph::propertyWords(*joints) : std::vector<std::string>{};
  if (b.hello.jointNames.size() != inputs.size()) {
    throw std::runtime_error(
        where + "property 'joints' names " + std::to_string(b.hello.jointNames.size()) +
        " scene joints for " + std::to_string(inputs.size()) + " inputs" +
        (colour ? " (besides the trace colour input '" + colour->input + "')" : std::string()));
  }
  const auto& channels = compiled.channelNames();
  for (const std::string& in : inputs) {
    const std::string name = ipcBlock->name + "." + in;
    const auto it = std::find(channels.begin(), channels.end(), name);
    if (it == channels.end()) throw std::runtime_error(where + "no channel '" + name + "'");
    b.channels.push_back(static_cast<std::size_t>(it - channels.begin()));
  }
  if (colour) {
    const auto it = std::find(channels.begin(), channels.end(), b.hello.colourName);
    if (it == channels.end()) {
      throw std::runtime_error(where + "no channel '" + b.hello.colourName +
                               "' for the trace colour");
    }
    b.colourChannel = static_cast<int>(it - channels.begin());
  }

  // probes: one coordinate (or the time stamp) per output element
  const auto outputs = elementNames(*ipcBlock, bondgraph::PortKind::SignalOut);
  const std::string* probes = ipcBlock->property("probes");
  const auto entries = probes ? bondgraph::propertyWords(*probes) : std::vector<std::string>{};
  if (entries.size() != outputs.size()) {
    throw std::runtime_error(where + "property 'probes' has " + std::to_string(entries.size()) +
                             " entries for " + std::to_string(outputs.size()) + " outputs");
  }
  for (size_t i = 0; i < entries.size(); ++i) {
    ProbeSource src;
    src.external = i;
    src.name = ipcBlock->name + "." + outputs[i];
    src.entry = entries[i];
    const std::string& e = entries[i];
    if (e != "time") {
      const size_t dot = e.rfind('.');
      const std::string axis = dot == std::string::npos ? "" : e.substr(dot + 1);
      if (axis != "x" && axis != "y" && axis != "z") {
        throw std::runtime_error(where + "probes entry '" + e +
                                 "' is neither 'time' nor PROBE.x, PROBE.y or PROBE.z");
      }
      src.coordinate = axis[0] - 'x';
      const std::string probe = e.substr(0, dot);
      auto& names = b.hello.probeNames;
      auto it = std::find(names.begin(), names.end(), probe);
      if (it == names.end()) it = names.insert(names.end(), probe);
      src.probe = static_cast<int>(it - names.begin());
    }
    b.probes.push_back(src);
  }
  return b;
}

}  // namespace bondsim::coupling
