#pragma once

// the causal strokes of one document's bonds, from the compiler's causality of a Build

#include <vector>

#include "bondsim/bondgraph/model.h"
#include "bondsim/dae/compiled_model.h"
#include "document_path.h"

namespace bondsim::modeller {

/// Where bond i of a document carries its causal stroke: at the end that has the effort imposed
/// on it.
struct CausalStroke {
  int end = 0;              ///< -1 at `from`, +1 at `to`, 0 unknown (not in the built model)
  bool derivative = false;  ///< one end is a storage element in derivative causality
};

/// One stroke per bond of `doc` (in Document::bonds order), the document at `path` of the model
/// whose Build gave `causality`. A vector bond takes the stroke of its first element.
std::vector<CausalStroke> causalStrokes(const std::vector<dae::PortCausality>& causality,
                                        const bondgraph::Document& doc, const DocumentPath& path);

/// Per bond of `doc` (Document::bonds order) at `path`, the scalar bonds (PortCausality::bond)
/// of its elements, found at its `from` end, else its `to` end; empty for a bond the built model
/// does not hold.
std::vector<std::vector<std::size_t>> scalarBonds(const std::vector<dae::PortCausality>& causality,
                                                  const bondgraph::Document& doc,
                                                  const DocumentPath& path);

}  // namespace bondsim::modeller
