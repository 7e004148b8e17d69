#include "main_window.h"

#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>

#include "pipe_controller.h"

#include <QApplication>
#include <QCloseEvent>
#include <QFileInfo>
#include <QMdiArea>
#include <QMdiSubWindow>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>

#include "bondsim/scene/xml_reader.h"
#include "joints_dock.h"
#include "probes_dock.h"
#include "sample_scene.h"
#include "scene_view.h"
#include "tree_editor.h"
#include "tree_pane.h"
#include "xml_highlighter.h"

namespace bondsim::viewer {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      tree_(new TreePane),
      editor_(nullptr),
      xml_(new QPlainTextEdit),
      tabs_(new QTabWidget),
      mdi_(new QMdiArea),
      joints_(new JointsDock(this)),
      probes_(new ProbesDock(this)) {
  setWindowTitle("BondSim3D");
  editor_ = new TreeEditor(tree_, this);
  connect(editor_, &TreeEditor::message, this,
          [this](const QString& text) { statusBar()->showMessage(text, 8000); });
  xml_->setReadOnly(true);
  xml_->setLineWrapMode(QPlainTextEdit::NoWrap);
  xml_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  highlighter_ = new XmlHighlighter(xml_->document(), xml_->palette());
  tabs_->addTab(tree_, tr("Tree View"));
  tabs_->addTab(xml_, tr("XML Output"));

  auto* split = new QSplitter(Qt::Horizontal);
  split->addWidget(tabs_);
  split->addWidget(mdi_);
  split->setStretchFactor(0, 0);
  split->setStretchFactor(1, 1);
  split->setSizes({340, 860});
  setCentralWidget(split);
  mdi_->setViewMode(QMdiArea::SubWindowView);
  connect(mdi_, &QMdiArea::subWindowActivated, this, &MainWindow::showDocument);
  addDockWidget(Qt::RightDockWidgetArea, joints_);
  addDockWidget(Qt::RightDockWidgetArea, probes_);

  askToSave_ = [this](const QString& title) {
    return QMessageBox::question(this, tr("Unsaved changes"),
                                 tr("%1 has unsaved changes. Save them?").arg(title),
                                 QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  };
  pipe_ = new PipeController(this);
  recording_ = new VideoRecording(pipe_, this);
  createMenus();
  pipeLabel_ = new QLabel(pipe_->statusText());
  recLabel_ = new QLabel;
  recLabel_->setObjectName("recordingLabel");
  recLabel_->hide();
  statusBar()->addPermanentWidget(recLabel_);
  statusBar()->addPermanentWidget(timeLabel_);
  statusBar()->addPermanentWidget(pipeLabel_);
  connect(pipe_, &PipeController::statusChanged, pipeLabel_, &QLabel::setText);
  statusBar()->showMessage(tr("Ready"));
  resize(1280, 800);
}

MainWindow::~MainWindow() {
  recording_->stop();  // the file is finished while the views still exist
  // the mdi area announces activations while it is torn down
  disconnect(mdi_, nullptr, this, nullptr);
  joints_->setDocument(nullptr);
  probes_->setDocument(nullptr);
  editor_->setDocument(nullptr);
}

void MainWindow::createMenus() {
  createFileMenu();
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addActions(editor_->actions());

  QMenu* sceneMenu = menuBar()->addMenu(tr("&Scene"));
  QAction* create = sceneMenu->addAction(tr("&Create 3D Scene"), this, [this] {
    QString error;
    if (!createScene(&error)) QMessageBox::warning(this, tr("Create 3D Scene"), error);
  });
  create->setShortcut(QKeySequence::Refresh);  // F5

  sceneMenu->addSeparator();
  sceneMenu->addAction(tr("&Open Pipe..."), this, [this] {
    bool ok = false;
    const QString name =
        QInputDialog::getText(this, tr("Open Pipe"), tr("Pipe name (empty for the default):"),
                              QLineEdit::Normal, QString(), &ok);
    if (!ok) return;
    QString error;
    if (!pipe_->open(name, &error)) QMessageBox::warning(this, tr("Open Pipe"), error);
  });
  sceneMenu->addAction(tr("C&lose Pipe"), this, [this] { pipe_->close(); });
  sceneMenu->addSeparator();

  QMenu* view = menuBar()->addMenu(tr("&View"));
  auto addView = [&](const QString& label, render::CameraView which, QKeySequence key) {
    QAction* a = view->addAction(label, this, [this, which] {
      if (SceneView* v = activeView()) v->setCameraView(which);
    });
    a->setShortcut(key);
    return a;
  };
  // Home, not Ctrl+R: the modeller's Ctrl+R rotates a component
  resetView_ = addView(tr("&Reset View"), render::CameraView::Iso, QKeySequence(Qt::Key_Home));
  addView(tr("&Top"), render::CameraView::Top, QKeySequence(Qt::CTRL | Qt::Key_1));
  addView(tr("&Front"), render::CameraView::Front, QKeySequence(Qt::CTRL | Qt::Key_2));
  addView(tr("&Iso"), render::CameraView::Iso, QKeySequence(Qt::CTRL | Qt::Key_3));
  createViewerControls(sceneMenu, view);
  view->addSeparator();
  view->addAction(joints_->toggleViewAction());
  view->addAction(probes_->toggleViewAction());
  view->addSeparator();
  createTraceActions(view);
  createFollowActions(view);
  view->addSeparator();
  view->addAction(tr("&Tile Windows"), mdi_, &QMdiArea::tileSubWindows);
  view->addAction(tr("&Cascade Windows"), mdi_, &QMdiArea::cascadeSubWindows);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About"), this, [this] {
    QMessageBox::about(this, tr("About BondSim3D"),
                       tr("BondSim3D %1: the 3D viewer of BondSim.").arg(BONDSIM_VERSION));
  });
}

bool MainWindow::openFile(const QString& path, QString* error) {
  scene::Document document;
  try {
    document = scene::readFile(path.toStdString());
  } catch (const std::exception& e) {
    if (error != nullptr) *error = QString::fromStdString(e.what());
    statusBar()->showMessage(QString::fromStdString(e.what()));
    return false;
  }
  auto doc = std::make_unique<SceneDocument>(std::move(document), path);
  if (addDocument(std::move(doc), error) == nullptr) return false;
  rememberRecent(QFileInfo(path).absoluteFilePath());
  return true;
}

void MainWindow::openSample() {
  QString error;
  auto doc = std::make_unique<SceneDocument>(loadSampleScene(), QString());
  if (addDocument(std::move(doc), &error) == nullptr) {
    QMessageBox::warning(this, tr("Sample scene"), error);
  }
}

SceneDocument* MainWindow::newDocument(ModelKind kind) {
  static const char* const names[] = {"NewRobot", "NewTool", "NewObject", "NewProject"};
  QString error;
  return addDocument(SceneDocument::createNew(kind, names[static_cast<int>(kind)]), &error);
}

SceneDocument* MainWindow::addDocument(std::unique_ptr<SceneDocument> document, QString* error) {
  auto doc = std::make_unique<OpenDocument>();
  doc->document = std::move(document);
  doc->view = new SceneView;
  // an empty new model has nothing to draw; every other document gets its scene at once
  if (!doc->document->root().children.empty() || !doc->document->path().isEmpty()) {
    try {
      doc->document->createScene();
      doc->view->showScene(*doc->document->liveScene());
    } catch (const std::exception& e) {
      delete doc->view;
      if (error != nullptr) *error = QString::fromStdString(e.what());
      statusBar()->showMessage(QString::fromStdString(e.what()));
      return nullptr;
    }
  }
  SceneDocument* model = doc->document.get();
  SceneView* view = doc->view;
  view->setTraceVisible(showTrace_->isChecked());
  connect(model, &SceneDocument::treeChanged, this, [this, model] {
    if (model == activeDocument()) refreshTree();
  });
  connect(model, &SceneDocument::sceneRebuilt, view,
          [view, model] { view->showScene(*model->liveScene()); });
  connect(model, &SceneDocument::sceneRefreshed, view,
          [view, model] { view->replaceScene(*model->liveScene()); });
  connect(model, &SceneDocument::sceneError, this, [this](const QString& message) {
    statusBar()->showMessage(tr("3D scene not updated: %1").arg(message));
  });
  connect(model, &SceneDocument::jointsChanged, view,
          [view, model] { view->updateTransforms(*model->liveScene()); });
  doc->window = mdi_->addSubWindow(view);
  doc->window->setWindowTitle(model->title() + "[*]");
  connect(model, &SceneDocument::modifiedChanged, doc->window, &QWidget::setWindowModified);
  doc->window->installEventFilter(this);
  editor_->addDocument(model);
  documents_.push_back(std::move(doc));
  documents_.back()->window->showMaximized();
  showDocument(documents_.back()->window);
  statusBar()->showMessage(tr("Opened %1").arg(model->title()));
  return model;
}

MainWindow::OpenDocument* MainWindow::documentOf(QMdiSubWindow* window) const {
  for (const auto& d : documents_) {
    if (d->window == window) return d.get();
  }
  return nullptr;
}

SceneDocument* MainWindow::activeDocument() const {
  QMdiSubWindow* active = mdi_->activeSubWindow();
  if (active == nullptr && !documents_.empty()) active = documents_.back()->window;
  OpenDocument* d = documentOf(active);
  return d != nullptr ? d->document.get() : nullptr;
}

SceneView* MainWindow::activeView() const {
  QMdiSubWindow* active = mdi_->activeSubWindow();
  if (active == nullptr && !documents_.empty()) active = documents_.back()->window;
  OpenDocument* d = documentOf(active);
  return d != nullptr ? d->view : nullptr;
}

void MainWindow::activateDocument(int index) {
  if (index < 0 || index >= documentCount()) return;
  mdi_->setActiveSubWindow(documents_[static_cast<size_t>(index)]->window);
  showDocument(documents_[static_cast<size_t>(index)]->window);
}

void MainWindow::tileDocuments() {
  mdi_->tileSubWindows();
}

void MainWindow::showDocument(QMdiSubWindow* window) {
  OpenDocument* d = documentOf(window);
  if (d == nullptr) return;
  editor_->setDocument(d->document.get());
  joints_->setDocument(d->document.get());
  probes_->setDocument(d->document.get());
  tree_->clearTree();
  refreshTree();
}

void MainWindow::refreshTree() {
  SceneDocument* doc = activeDocument();
  if (doc == nullptr) {
    tree_->clearTree();
    xml_->clear();
    return;
  }
  tree_->showTree(doc->root());
  xml_->setPlainText(doc->xmlText());
}

bool MainWindow::createScene(QString* error) {
  SceneDocument* doc = activeDocument();
  if (doc == nullptr) return false;
  try {
    doc->createScene();
  } catch (const std::exception& e) {
    if (error != nullptr) *error = QString::fromStdString(e.what());
    statusBar()->showMessage(QString::fromStdString(e.what()));
    return false;
  }
  statusBar()->showMessage(tr("3D scene created: %1 objects").arg(activeView()->actorCount()));
  return true;
}

bool MainWindow::confirmClose(OpenDocument& doc) {
  if (!doc.document->isModified()) return true;
  switch (askToSave_(doc.document->title())) {
    case QMessageBox::Save: {
      mdi_->setActiveSubWindow(doc.window);
      saveWithDialog(false);
      return !doc.document->isModified();
    }
    case QMessageBox::Discard:
      return true;
    default:
      return false;
  }
}

bool MainWindow::closeActive() {
  QMdiSubWindow* w = mdi_->activeSubWindow();
  if (w == nullptr && !documents_.empty()) w = documents_.back()->window;
  if (w == nullptr) return false;
  return w->close();
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() != QEvent::Close) return QMainWindow::eventFilter(watched, event);
  auto* window = qobject_cast<QMdiSubWindow*>(watched);
  OpenDocument* d = documentOf(window);
  if (d == nullptr) return false;
  if (!confirmClose(*d)) {
    event->ignore();
    return true;
  }
  // forget the document; the window goes once its close event is done
  for (auto it = documents_.begin(); it != documents_.end(); ++it) {
    if (it->get() != d) continue;
    if (activeDocument() == d->document.get() || documents_.size() == 1) {
      editor_->setDocument(nullptr);
      joints_->setDocument(nullptr);
      probes_->setDocument(nullptr);
    }
    if (recording_->document() == d->document.get()) recording_->stop();
    window->removeEventFilter(this);
    mdi_->removeSubWindow(window);
    window->deleteLater();
    std::unique_ptr<OpenDocument> gone = std::move(*it);
    documents_.erase(it);
    gone->document.release()->deleteLater();
    break;
  }
  refreshTree();
  if (!documents_.empty()) showDocument(documents_.back()->window);
  return true;
}

void MainWindow::closeEvent(QCloseEvent* event) {
  for (const auto& d : documents_) {
    if (!confirmClose(*d)) {
      event->ignore();
      return;
    }
  }
  recording_->stop();  // closing the window finishes the video
  event->accept();
}

}  // namespace bondsim::viewer
