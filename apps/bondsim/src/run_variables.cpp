#include "run_variables.h"

#include <algorithm>

#include "document_path.h"
#include "model_document.h"

namespace bondsim::modeller {

namespace {

bool isPlainName(const std::string& text) {
  if (text.empty() || text.front() == '.' || text.back() == '.') return false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const bool letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    const bool digit = c >= '0' && c <= '9';
    if (c == '.' ? text[i - 1] == '.' : !(letter || digit)) return false;
    if (digit && (i == 0 || text[i - 1] == '.')) return false;
  }
  return true;
}

// units of a parameter named `name` in `doc`'s defaults or in `owner`'s overrides
std::string parameterUnits(const bondgraph::Document* doc, const bondgraph::Component* owner,
                           const std::string& name) {
  const auto find = [&](const std::vector<bondgraph::Parameter>& list) -> const std::string* {
    for (const auto& p : list)
      if (p.name == name && !p.units.empty()) return &p.units;
    return nullptr;
  };
  if (owner != nullptr)
    if (const std::string* u = find(owner->parameters)) return *u;
  if (doc != nullptr)
    if (const std::string* u = find(doc->parameters)) return *u;
  return {};
}

std::string quantityOf(const std::string& last) {
  if (last == "e") return "effort";
  if (last == "f") return "flow";
  if (last == "p") return "momentum";
  if (last == "q") return "displacement";
  return {};
}

}  // namespace

std::vector<OutputPlace> placeOutputs(const ModelDocument& doc) {
  std::vector<OutputPlace> out;
  for (const bondgraph::Output& o : doc.model().outputs) {
    OutputPlace place{o.name, {}, {}, {}, {}};
    if (!isPlainName(o.expression)) {
      place.unit = o.units;
      out.push_back(std::move(place));
      continue;
    }
    const DocumentPath names = pathFromText(o.expression);
    // walk down the components the name goes through
    std::size_t k = 0;
    while (k + 1 < names.size()) {
      DocumentPath next = place.component;
      next.push_back(names[k]);
      if (doc.component(next) == nullptr) break;
      place.component = std::move(next);
      ++k;
    }
    for (std::size_t i = k; i < names.size(); ++i) place.variable += (i > k ? "." : "") + names[i];
    if (k + 1 == names.size()) {
      const bondgraph::Component* owner =
          place.component.empty() ? nullptr : doc.component(place.component);
      place.unit = parameterUnits(doc.document(place.component), owner, names.back());
    }
    // the output's own units come first
    if (!o.units.empty()) place.unit = o.units;
    // a bond variable of a component (a port's or the element's own e, f, p, q)
    if (place.unit.empty() && !place.component.empty()) place.quantity = quantityOf(names.back());
    out.push_back(std::move(place));
  }
  return out;
}

std::vector<RunVariable> runVariables(const std::vector<DisplayInfo>& displays,
                                      const std::vector<OutputPlace>& places,
                                      const std::vector<std::string>& channels,
                                      const std::vector<std::string>& outputs) {
  std::vector<RunVariable> out;
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    RunVariable v;
    v.name = outputs[i];
    v.leaf = outputs[i];
    v.column = static_cast<int>(i);
    const auto place = std::find_if(places.begin(), places.end(),
                                    [&](const OutputPlace& p) { return p.name == outputs[i]; });
    if (place != places.end()) {
      v.component = place->component;
      v.unit = place->unit;
      v.quantity = place->quantity;
      if (!place->variable.empty()) {
        v.measures = pathText(place->component);
        v.measures += (v.measures.empty() ? "" : ".") + place->variable;
      }
    }
    out.push_back(std::move(v));
  }
  for (std::size_t i = 0; i < channels.size(); ++i) {
    RunVariable v;
    v.name = channels[i];
    v.fromOutputs = false;
    v.column = static_cast<int>(i);
    const std::string display = channelDisplay(channels[i]);
    const DisplayInfo* info = findDisplay(displays, display);
    v.component = pathFromText(info != nullptr ? info->path : display);
    v.leaf =
        channels[i].size() > display.size() ? channels[i].substr(display.size() + 1) : channels[i];
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace bondsim::modeller
