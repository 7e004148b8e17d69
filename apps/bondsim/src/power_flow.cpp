#include "power_flow.h"

#include <algorithm>

#include "causal_strokes.h"

namespace bondsim::modeller {

std::vector<double> documentBondPower(const PowerFlow& flow, const bondgraph::Document& doc,
                                      const DocumentPath& path) {
  std::vector<double> out;
  for (const auto& elements : scalarBonds(flow.causality, doc, path)) {
    double sum = elements.empty() ? -1.0 : 0.0;
    for (const std::size_t k : elements) sum += k < flow.meanPower.size() ? flow.meanPower[k] : 0.0;
    out.push_back(sum);
  }
  return out;
}

double largestBondPower(const PowerFlow& flow) {
  double top = 0.0;
  for (const double p : flow.meanPower) top = std::max(top, p);
  return top;
}

QColor powerColour(const DiagramColours& colours, double power, double max) {
  const double t = max > 0.0 ? std::clamp(power / max, 0.0, 1.0) : 0.0;
  // blue, violet, then the alert red: apart from the green of the signal lines
  const QColor cool(50, 110, 210), warm(150, 60, 180), hot = colours.hot;
  return t < 0.5 ? mixColours(cool, warm, 2.0 * t) : mixColours(warm, hot, 2.0 * t - 1.0);
}

}  // namespace bondsim::modeller
