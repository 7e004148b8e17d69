#pragma once

#include <string>

#include "bondsim/bondgraph/model.h"
#include "model_edits.h"

namespace bondsim::modeller {

/// Adds a document port inside the word model at `path` (not the top document) and the matching
/// port on the word model outside; its side follows where it sits on the boundary.
EditResult addDocumentPort(ModelDocument& doc, const DocumentPath& path,
                           const bondgraph::PortSpec& spec, bondgraph::Point position);

/// Adds an instance of library component `name` found in `folder`, adding the folder to the
/// model's library paths when the model cannot find it yet (relative to a saved model's folder).
EditResult addLibraryComponent(ModelDocument& doc, const DocumentPath& path,
                               const std::string& folder, const std::string& name,
                               bondgraph::Point position, std::string* used = nullptr);

/// The offset (0..1 along `side`) for a new port of `component`: the middle of the side, else
/// the quarter, eighth, ... points that no port of the component is near.
double freePortOffset(const bondgraph::Component& component, const std::string& side);

/// Declares a new port on a component whose kind declares its ports (junctions, blocks, word
/// models), or a signal input that modulates a bond-graph element with fixed ports (an SE
/// driven by a controller); an inline word model gets the matching document port inside too.
EditResult addComponentPort(ModelDocument& doc, const DocumentPath& path,
                            const std::string& component, const bondgraph::Port& port);
/// Removes a declared port and the connections at it (inside an inline word model too).
EditResult removeComponentPort(ModelDocument& doc, const DocumentPath& path,
                               const std::string& component, const std::string& port);

}  // namespace bondsim::modeller
