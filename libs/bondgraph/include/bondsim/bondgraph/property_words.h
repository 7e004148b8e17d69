// the words of a list-valued property: an ipc block's joints, probes and trace-range
#pragma once

#include <string>
#include <vector>

namespace bondsim::bondgraph {

/// The whitespace-separated words of `text`, in order (none for an empty or blank text).
std::vector<std::string> propertyWords(const std::string& text);

}  // namespace bondsim::bondgraph
