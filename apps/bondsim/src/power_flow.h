#pragma once

// Model > Power Flow: the mean |power| of every bond over the last run, as colours on the diagram

#include <QColor>
#include <vector>

#include "bondsim/bondgraph/model.h"
#include "bondsim/dae/compiled_model.h"
#include "diagram_colours.h"
#include "document_path.h"

namespace bondsim::modeller {

/// The mean |e f| of every scalar bond over a run (CompileOptions::energy, docs/energy.md).
struct PowerFlow {
  std::vector<dae::PortCausality> causality;  ///< the run's bonds at their ends
  std::vector<double> meanPower;              ///< per scalar bond (PortCausality::bond) [W]
  double duration = 0.0;                      ///< the run's length [s]
  /// True when there is no run to show.
  bool empty() const { return meanPower.empty(); }
};

/// Per bond of `doc` (Document::bonds order) at `path`, its mean |power| over the run, the sum
/// over the elements of a vector bond [W]; -1 for a bond the run does not hold.
std::vector<double> documentBondPower(const PowerFlow& flow, const bondgraph::Document& doc,
                                      const DocumentPath& path);

/// The largest mean |power| of any bond of the run [W] (0 when none): the top of the legend.
double largestBondPower(const PowerFlow& flow);

/// The colour of `power` on the scale from 0 to `max` [W]: blue (cool) through violet to the alert
/// colour (hot) of `colours`.
QColor powerColour(const DiagramColours& colours, double power, double max);

}  // namespace bondsim::modeller
