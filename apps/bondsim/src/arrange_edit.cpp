#include "arrange_edit.h"

#include <QObject>
#include <stdexcept>

#include "bondsim/diagram/arrange.h"
#include "model_document.h"

namespace bondsim::modeller {

EditResult arrangeDocument(ModelDocument& doc, const DocumentPath& path) {
  bool readOnly = false;
  const bondgraph::Document* view = doc.document(path, &readOnly);
  if (view == nullptr) return "there is no document '" + pathText(path) + "'";
  if (view->components.empty()) return std::string("there is nothing to arrange");
  diagram::Arrangement layout;
  try {
    layout = diagram::arrange(*view, [&](const bondgraph::Component& c) { return doc.portsOf(c); });
  } catch (const std::exception& e) {
    return std::string("Arrange failed: ") + e.what();
  }
  return doc.edit(QObject::tr("Arrange"), [&](bondgraph::Model& m) {
    diagram::applyArrangement(layout, ModelDocument::editableDocument(m, path));
  });
}

}  // namespace bondsim::modeller
