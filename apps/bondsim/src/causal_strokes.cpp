#include "causal_strokes.h"

#include <map>
#include <tuple>

namespace bondsim::modeller {

namespace {

using Key = std::tuple<std::string, std::string, int>;  // component path, port, element

struct End {
  bool known = false;
  bool strokeHere = false;
  bool derivative = false;
};

// whether the stroke of a bond is at endpoint `p` of the document at `prefix`
End endOf(const std::map<Key, const dae::PortCausality*>& index, const std::string& documentPath,
          const bondgraph::EndPoint& p) {
  const int element = p.index < 0 ? 0 : p.index;
  if (p.component.empty()) {
    // a document port, seen from inside: the effort comes in through it when it is imposed on
    // the word model from outside, and then this end imposes it: the stroke is at the far end
    const auto it = index.find({documentPath, p.port, element});
    if (it == index.end()) return {};
    return {true, !it->second->effortIn, false};
  }
  const std::string path = documentPath.empty() ? p.component : documentPath + "." + p.component;
  const auto it = index.find({path, p.port, element});
  if (it == index.end()) return {};
  return {true, it->second->effortIn, it->second->derivative};
}

// the entries of every element at endpoint `p` (one when it names an element)
std::vector<const dae::PortCausality*> entriesAt(
    const std::map<Key, const dae::PortCausality*>& index, const std::string& documentPath,
    const bondgraph::EndPoint& p) {
  std::string path = documentPath;
  if (!p.component.empty())
    path = documentPath.empty() ? p.component : documentPath + "." + p.component;
  std::vector<const dae::PortCausality*> out;
  for (int element = p.index < 0 ? 0 : p.index;; ++element) {
    const auto it = index.find({path, p.port, element});
    if (it == index.end()) break;
    out.push_back(it->second);
    if (p.index >= 0) break;
  }
  return out;
}

}  // namespace

std::vector<std::vector<std::size_t>> scalarBonds(const std::vector<dae::PortCausality>& causality,
                                                  const bondgraph::Document& doc,
                                                  const DocumentPath& path) {
  std::map<Key, const dae::PortCausality*> index;
  for (const auto& c : causality) index.emplace(Key{c.component, c.port, c.element}, &c);
  const std::string documentPath = pathText(path);
  std::vector<std::vector<std::size_t>> out;
  for (const auto& bond : doc.bonds) {
    auto entries = entriesAt(index, documentPath, bond.from);
    if (entries.empty()) entries = entriesAt(index, documentPath, bond.to);
    std::vector<std::size_t> bonds;
    for (const auto* c : entries) bonds.push_back(c->bond);
    out.push_back(std::move(bonds));
  }
  return out;
}

std::vector<CausalStroke> causalStrokes(const std::vector<dae::PortCausality>& causality,
                                        const bondgraph::Document& doc, const DocumentPath& path) {
  std::map<Key, const dae::PortCausality*> index;
  for (const auto& c : causality) index.emplace(Key{c.component, c.port, c.element}, &c);
  const std::string documentPath = pathText(path);
  std::vector<CausalStroke> out;
  for (const auto& bond : doc.bonds) {
    const End from = endOf(index, documentPath, bond.from);
    const End to = endOf(index, documentPath, bond.to);
    CausalStroke stroke;
    if (from.known) {
      stroke.end = from.strokeHere ? -1 : 1;
    } else if (to.known) {
      stroke.end = to.strokeHere ? 1 : -1;
    }
    stroke.derivative = from.derivative || to.derivative;
    out.push_back(stroke);
  }
  return out;
}

}  // namespace bondsim::modeller
