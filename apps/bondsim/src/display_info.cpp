#include "display_info.h"

#include <functional>

#include "model_document.h"

namespace bondsim::modeller {

using bondgraph::ElementKind;

std::vector<DisplayInfo> collectDisplays(const ModelDocument& doc) {
  std::vector<DisplayInfo> out;
  std::function<void(const DocumentPath&, int)> walk = [&](const DocumentPath& path, int depth) {
    const bondgraph::Document* d = doc.document(path);
    if (d == nullptr || depth > 64) return;
    for (const auto& c : d->components) {
      DocumentPath p = path;
      p.push_back(c.name);
      if (c.kind == ElementKind::XTPlot || c.kind == ElementKind::XYPlot) {
        const std::string* title = c.property("title");
        out.push_back({pathText(p), c.kind, title != nullptr ? *title : std::string()});
      }
      if (c.kind == ElementKind::Word) walk(p, depth + 1);
    }
  };
  walk({}, 0);
  return out;
}

const DisplayInfo* findDisplay(const std::vector<DisplayInfo>& displays,
                               const std::string& prefix) {
  const DisplayInfo* info = nullptr;
  for (const auto& d : displays) {
    const bool tail = d.path.size() > prefix.size() &&
                      d.path.compare(d.path.size() - prefix.size(), prefix.size(), prefix) == 0 &&
                      d.path[d.path.size() - prefix.size() - 1] == '.';
    if (d.path == prefix) return &d;
    if (info == nullptr && tail) info = &d;
  }
  return info;
}

std::string channelDisplay(const std::string& channel) {
  const auto dot = channel.rfind('.');
  return dot == std::string::npos ? channel : channel.substr(0, dot);
}

}  // namespace bondsim::modeller
