#pragma once

#include <QWidget>
#include <map>
#include <memory>
#include <string>

#include "diagram_view.h"
#include "document_path.h"

class QHBoxLayout;

namespace bondsim::modeller {

class DiagramScene;
class ModelDocument;

/// One tab of the main window: a model, the canvas of one of its documents and a breadcrumb
/// (model > component > ...) whose buttons go back up the hierarchy.
class DocumentTab : public QWidget {
  Q_OBJECT

 public:
  /// A tab that owns `doc` and shows its top document.
  explicit DocumentTab(std::unique_ptr<ModelDocument> doc, QWidget* parent = nullptr);
  ~DocumentTab() override;
  /// The model.
  ModelDocument* document() const { return doc_; }
  /// The canvas.
  DiagramScene* scene() const { return scene_; }
  /// The view.
  DiagramView* view() const { return view_; }
  /// The document shown.
  const DocumentPath& path() const;
  /// Shows another document of the model (false when there is none at `path`); each document
  /// comes back with the zoom and centre it had when it was left (a new one fitted).
  bool openPath(const DocumentPath& path);
  /// Opens the document of component `name` of the current document (false if not a word model).
  bool openComponent(const std::string& name);
  /// Goes one level up (false at the top).
  bool goUp();
  /// The breadcrumb texts, top first.
  QStringList breadcrumb() const;
  /// The tab title: the model name, a '*' when modified.
  QString title() const;

 Q_SIGNALS:
  /// The title changed (modified state or name).
  void titleChanged();
  /// A message for the status bar.
  void statusMessage(const QString& text);
  /// A component without a document was double-clicked: edit its parameters.
  void parametersRequested(const QString& name);

 protected:
  /// Fits the view to the document when it is shown, unless the user zoomed or panned it.
  void showEvent(QShowEvent* event) override;

 private:
  void rebuildBreadcrumb();
  void centreLater();

  ModelDocument* doc_;
  DiagramScene* scene_;
  DiagramView* view_;
  QHBoxLayout* crumbs_;
  std::map<std::string, DiagramView::Look> looks_;  ///< by pathText of the documents left
};

}  // namespace bondsim::modeller
