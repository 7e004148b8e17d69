#include "document_tab.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>

#include "diagram_scene.h"
#include "diagram_view.h"
#include "model_document.h"

namespace bondsim::modeller {

DocumentTab::DocumentTab(std::unique_ptr<ModelDocument> doc, QWidget* parent)
    : QWidget(parent), doc_(doc.release()), crumbs_(new QHBoxLayout) {
  doc_->setParent(this);
  scene_ = new DiagramScene(doc_, {}, this);
  view_ = new DiagramView(scene_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  crumbs_->setSpacing(2);
  layout->addLayout(crumbs_);
  layout->addWidget(view_, 1);
  connect(scene_, &DiagramScene::componentActivated, this, [this](const QString& name) {
    // word models open; other components show their parameters
    if (!openComponent(name.toStdString())) Q_EMIT parametersRequested(name);
  });
  connect(scene_, &DiagramScene::statusMessage, this, &DocumentTab::statusMessage);
  connect(doc_->undoStack(), &QUndoStack::cleanChanged, this, &DocumentTab::titleChanged);
  connect(doc_, &ModelDocument::changed, this, &DocumentTab::rebuildBreadcrumb);
  rebuildBreadcrumb();
  centreLater();
}

void DocumentTab::centreLater() {
  // once the view has its size, show the whole document
  QTimer::singleShot(0, view_, [this] { view_->fitDiagram(); });
}

void DocumentTab::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  // a view the user zoomed or panned stays as it was (the first fit comes from the constructor)
  if (view_->isFitted()) centreLater();
}

DocumentTab::~DocumentTab() {
  // the scene refers to the document: delete it first
  delete view_;
  delete scene_;
  doc_->undoStack()->disconnect(this);
  doc_->disconnect(this);
  delete doc_;
}

const DocumentPath& DocumentTab::path() const {
  return scene_->path();
}

bool DocumentTab::openPath(const DocumentPath& path) {
  if (doc_->document(path) == nullptr) return false;
  looks_[pathText(scene_->path())] = view_->look();
  scene_->setPath(path);
  rebuildBreadcrumb();
  const auto kept = looks_.find(pathText(path));
  if (kept == looks_.end() || kept->second.fitted) {
    centreLater();
  } else {
    view_->setLook(kept->second);
  }
  return true;
}

bool DocumentTab::openComponent(const std::string& name) {
  DocumentPath p = path();
  p.push_back(name);
  const auto* c = doc_->component(p);
  if (c == nullptr || c->kind != bondgraph::ElementKind::Word) return false;
  return openPath(p);
}

bool DocumentTab::goUp() {
  if (path().empty()) return false;
  return openPath(DocumentPath(path().begin(), path().end() - 1));
}

QStringList DocumentTab::breadcrumb() const {
  QStringList out{QString::fromStdString(doc_->model().name)};
  for (const auto& n : path()) out << QString::fromStdString(n);
  return out;
}

QString DocumentTab::title() const {
  return QString::fromStdString(doc_->model().name) + (doc_->isModified() ? "*" : "");
}

void DocumentTab::rebuildBreadcrumb() {
  while (QLayoutItem* item = crumbs_->takeAt(0)) {
    // a button may be inside its own clicked() here
    if (QWidget* w = item->widget()) {
      w->hide();
      w->deleteLater();
    }
    delete item;
  }
  const QStringList parts = breadcrumb();
  for (int i = 0; i < parts.size(); ++i) {
    if (i > 0) crumbs_->addWidget(new QLabel(QString::fromUtf8("\u203a")));
    auto* button = new QPushButton(parts[i]);
    button->setFlat(true);
    button->setObjectName(QString("crumb%1").arg(i));
    button->setEnabled(i + 1 < parts.size());
    connect(button, &QPushButton::clicked, this,
            [this, i] { openPath(DocumentPath(path().begin(), path().begin() + i)); });
    crumbs_->addWidget(button);
  }
  bool readOnly = false;
  doc_->document(path(), &readOnly);
  if (readOnly) crumbs_->addWidget(new QLabel(tr("(library component, read-only)")));
  crumbs_->addStretch(1);
}

}  // namespace bondsim::modeller
