#pragma once

#include <string>
#include <vector>

#include "display_info.h"

namespace bondsim::modeller {

class ModelDocument;

/// Where a named output sits in the model, for the variables browser and the plots.
struct OutputPlace {
  std::string name;                    ///< the output's name, e.g. "omega1"
  std::vector<std::string> component;  ///< component path it measures, e.g. {"Wheel1"}
  std::string variable;                ///< what inside it, e.g. "Axle.f" ("" = an expression)
  std::string unit;      ///< the output's units, else a named parameter's ("" = not known)
  std::string quantity;  ///< effort, flow, momentum or displacement, or ""
};

/// The places of the model's named outputs: a plain hierarchical name is split into the
/// components it walks down (word models, inline or from the library) and the rest; an output
/// with `units` keeps them, one that names a parameter takes its units, and a bond variable
/// (.e, .f, .p, .q) its quantity.
/// Any other expression sits at the top level.
std::vector<OutputPlace> placeOutputs(const ModelDocument& doc);

/// A variable a run reports: a named output or a display's channel.
struct RunVariable {
  std::string name;                    ///< output or channel name, e.g. "omega1", "Path.x"
  std::vector<std::string> component;  ///< component path, e.g. {"Wheel1"}; {} = top level
  std::string leaf;                    ///< the tree's text, e.g. "omega1", or "x" of "Path.x"
  std::string measures;                ///< what an output measures, e.g. "Wheel1.Axle.f", or ""
  std::string unit;                    ///< "" when not known
  std::string quantity;                ///< "" when not known
  bool fromOutputs = true;             ///< a named output (else a channel)
  int column = 0;                      ///< index into OutputRow::outputs or ::channels
};

/// The run's variables: the named outputs (in order, placed by `places`) then the channels
/// (placed under their display's component path).
std::vector<RunVariable> runVariables(const std::vector<DisplayInfo>& displays,
                                      const std::vector<OutputPlace>& places,
                                      const std::vector<std::string>& channels,
                                      const std::vector<std::string>& outputs);

}  // namespace bondsim::modeller
