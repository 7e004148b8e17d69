#pragma once

#include <string>
#include <vector>

#include "bondsim/bondgraph/element_kind.h"

namespace bondsim::modeller {

class ModelDocument;

/// A display block of a model (x-t or x-y plot) with its hierarchical name and title.
struct DisplayInfo {
  std::string path;             ///< hierarchical name, e.g. "Osc.Plot"
  bondgraph::ElementKind kind;  ///< XTPlot or XYPlot
  std::string title;            ///< its title property ("" when none)
};

/// Every x-t and x-y display of the model, library components included.
std::vector<DisplayInfo> collectDisplays(const ModelDocument& doc);

/// The display a channel prefix names: its whole hierarchical name, or else the first display
/// whose name ends in "." + `prefix` (channels carry short names where they do not clash);
/// nullptr when none does.
const DisplayInfo* findDisplay(const std::vector<DisplayInfo>& displays, const std::string& prefix);

/// The display part of a channel name, "Path" of "Path.x" (the whole name when it has no dot).
std::string channelDisplay(const std::string& channel);

}  // namespace bondsim::modeller
