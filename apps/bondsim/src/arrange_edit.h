#pragma once

#include "document_path.h"
#include "model_edits.h"

namespace bondsim::modeller {

class ModelDocument;

/// Model > Arrange: lays the document at `path` out with Graphviz (diagram::arrange: signal
/// flow left to right, short bonds, no overlapping boxes), moving its components and
/// document ports and routing its connections, as one command. Refused for a library
/// document (read-only here) and an empty one.
EditResult arrangeDocument(ModelDocument& doc, const DocumentPath& path);

}  // namespace bondsim::modeller
