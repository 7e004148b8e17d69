#include "free_spot_edit.h"

#include "bondsim/diagram/free_spot.h"
#include "component_factory.h"
#include "model_document.h"

namespace bondsim::modeller {

QPointF freeSpotFor(const ModelDocument& doc, const DocumentPath& path, const QString& key,
                    bondgraph::Point wanted) {
  const bondgraph::Document* d = doc.document(path);
  if (d == nullptr) return {wanted.x, wanted.y};
  std::vector<diagram::Rect> taken;
  for (const auto& c : d->components) taken.push_back(diagram::footprint(c, doc.portsOf(c)));
  // the new part's footprint around its centre; a library part is sized like a word model
  diagram::Rect shape{-75, -50, 75, 50};
  if (key.startsWith("kind:")) {
    if (const auto kind = bondgraph::kindFromName(key.mid(5).toStdString())) {
      const bondgraph::Component c = makeComponent(*kind, nameStem(*kind) + "1", {0, 0});
      shape = diagram::footprint(c, doc.portsOf(c));
    }
  }
  const bondgraph::Point p = diagram::freeSpot(taken, shape, wanted);
  return {p.x, p.y};
}

}  // namespace bondsim::modeller
