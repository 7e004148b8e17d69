#pragma once

#include <string>
#include <vector>

#include "bondsim/bondgraph/model.h"
#include "bondsim/dae/compiled_model.h"
#include "bondsim/ipc/message.h"

namespace bondsim::coupling {

/// Where one ipc output element takes its value from in a viewer reply.
struct ProbeSource {
  std::size_t external = 0;  ///< the model's external input it feeds (ipc output element order)
  int probe = -1;            ///< index in the hello's probes, -1 for the time stamp
  int coordinate = 0;        ///< 0 x, 1 y, 2 z
  std::string name;          ///< the output element, e.g. "Pipe.cx"
  std::string entry;         ///< its `probes` entry, e.g. "Robotino/center.x" or "time"
};

/// How a model's top-level ipc block maps onto a viewer session.
struct ViewerBinding {
  std::string blockName;              ///< the ipc block's name, e.g. "Pipe"
  ipc::Hello hello;                   ///< model name, joint paths, probe paths
  std::vector<std::size_t> channels;  ///< per joint: its index among the model's channels
  std::vector<ProbeSource> probes;    ///< per ipc output element
  int colourChannel = -1;  ///< the trace colour input's index among the channels; -1: none
};

/// Reads the `joints`, `probes` and `trace-colour` properties of the model's top-level ipc
/// block; throws std::runtime_error naming the block when they are missing or
/// do not match its ports or channels (see docs/modelling-semantics.md).
ViewerBinding bindToViewer(const bondgraph::Model& model, const dae::CompiledModel& compiled);

}  // namespace bondsim::coupling
