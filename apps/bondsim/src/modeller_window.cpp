#include "modeller_window.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QGraphicsItem>
#include <QInputDialog>
#include <QMenuBar>
#include <QMimeData>
#include <QStatusBar>
#include <QTabWidget>
#include <QToolBar>
#include <QUndoGroup>
#include <limits>

#include "arrange_edit.h"
#include "bondsim/bondgraph/model_io.h"
#include "bondsim/ui/recent_files.h"
#include "build_panel.h"
#include "component_factory.h"
#include "component_item.h"
#include "diagram_export.h"
#include "diagram_geometry.h"
#include "diagram_print.h"
#include "diagram_scene.h"
#include "diagram_view.h"
#include "document_tab.h"
#include "free_spot_edit.h"
#include "library_folder.h"
#include "model_document.h"
#include "model_edits.h"
#include "palette_widget.h"
#include "parameter_dialog.h"
#include "parameters_panel.h"
#include "plot_panel.h"
#include "port_edits.h"
#include "run_panel.h"
#include "variables_browser.h"

namespace bondsim::modeller {

namespace {
constexpr const char* kClipboardMime = "application/x-bondsim-model";
}

ModellerWindow::ModellerWindow(QWidget* parent, const QString& libraryFolder)
    : QMainWindow(parent),
      documents_(new QTabWidget),
      undo_(new QUndoGroup(this)),
      palette_(new PaletteWidget(libraryFolder.isEmpty() ? defaultLibraryFolder() : libraryFolder)),
      build_(new BuildPanel),
      plots_(new PlotPanel),
      run_(new RunPanel(plots_)),
      parameters_(new ParametersPanel) {
  setWindowTitle("BondSim");
  documents_->setTabsClosable(true);
  documents_->setDocumentMode(true);
  setCentralWidget(documents_);
  connect(documents_, &QTabWidget::currentChanged, this, [this] {
    if (DocumentTab* t = currentTab()) undo_->setActiveStack(t->document()->undoStack());
  });
  connect(documents_, &QTabWidget::tabCloseRequested, this, [this](int i) {
    auto* tab = static_cast<DocumentTab*>(documents_->widget(i));
    if (maySave(tab)) delete tab;
  });

  const auto dock = [this](const QString& title, QWidget* w, Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(title);
    d->setWidget(w);
    addDockWidget(area, d);
    return d;
  };
  QDockWidget* docks[] = {dock(tr("Palette"), palette_, Qt::LeftDockWidgetArea),
                          dock(tr("Build"), build_, Qt::BottomDockWidgetArea),
                          dock(tr("Run"), run_, Qt::BottomDockWidgetArea),
                          dock(tr("Plots"), plots_, Qt::RightDockWidgetArea),
                          dock(tr("Variables"), plots_->variablesBrowser(), Qt::LeftDockWidgetArea),
                          dock(tr("Parameters"), parameters_, Qt::BottomDockWidgetArea)};
  // the Parameters dock beside the Run panel: its rows are wide, the plots keep their height
  splitDockWidget(docks[2], docks[5], Qt::Horizontal);
  // live parameters: the picks go live in the next run, their changes to the run going on
  connect(parameters_, &ParametersPanel::changeRequested, run_, &RunPanel::changeParameter);
  connect(run_, &RunPanel::modelBuilt, this,
          [this] { parameters_->setAvailable(run_->parameters()); });
  connect(run_, &RunPanel::finished, parameters_, [this] { parameters_->setRunning(false); });
  connect(run_, &RunPanel::parameterChanged, parameters_, &ParametersPanel::showRunValue);
  connect(palette_, &PaletteWidget::itemChosen, this, [this](const QString& key) {
    // a part chosen without a place goes to the free spot nearest the middle of the view
    if (DocumentTab* t = currentTab()) {
      const QPointF middle = t->view()->mapToScene(t->view()->viewport()->rect().center());
      placeItem(key, freeSpotFor(*t->document(), t->path(), key, {middle.x(), middle.y()}));
    }
  });
  connect(build_, &BuildPanel::errorActivated, this, &ModellerWindow::showError);
  connect(build_, &BuildPanel::finished, this, [this](bool ok) {
    // the built model's tabs show its causal strokes until it is edited
    if (ok) parameters_->setAvailable(build_->result().compiled->info().parameters);
    for (int i = 0; ok && i < documents_->count(); ++i) {
      auto* tab = static_cast<DocumentTab*>(documents_->widget(i));
      if (tab->document() == build_->source())
        tab->scene()->setCausality(build_->result().compiled->info().causality);
    }
    statusBar()->showMessage(
        ok ? tr("Build: %1").arg(QString::fromStdString(build_->result().sizeReport))
           : tr("Build failed: %1")
                 .arg(QString::fromStdString(build_->result().errors.front().text)));
  });
  connect(run_, &RunPanel::finished, this,
          [this](bool ok) { statusBar()->showMessage(ok ? tr("Run finished") : run_->summary()); });
  connect(run_, &RunPanel::linkStateChanged, this,
          [this](const QString& text) { statusBar()->showMessage(text); });

  QMenu* file = menuBar()->addMenu(tr("&File"));
  addAction(file, "new", tr("&New"), QKeySequence::New, [this] { newModel(); });
  addAction(file, "open", tr("&Open..."), QKeySequence::Open, [this] {
    const QString f =
        QFileDialog::getOpenFileName(this, tr("Open model"), {}, tr("Bond-graph models (*.bgm)"));
    if (!f.isEmpty()) openFile(f);
  });
  QMenu* recent = file->addMenu(tr("Open &Recent"));
  recent->setObjectName("recentFiles");
  connect(recent, &QMenu::aboutToShow, this, [this, recent] {
    ui::RecentFiles().fill(recent, [this](const QString& path) { openFile(path); });
  });
  addAction(file, "save", tr("&Save"), QKeySequence::Save, [this] { saveCurrent(); });
  addAction(file, "saveAs", tr("Save &As..."), QKeySequence::SaveAs, [this] {
    const QString f =
        QFileDialog::getSaveFileName(this, tr("Save model"), {}, tr("Bond-graph models (*.bgm)"));
    if (!f.isEmpty()) saveCurrent(f);
  });
  addAction(file, "close", tr("&Close"), QKeySequence::Close, [this] {
    if (DocumentTab* t = currentTab(); t != nullptr && maySave(t)) delete t;
  });
  addAction(file, "exportDiagram", tr("&Export Diagram..."), QKeySequence(tr("Ctrl+Shift+E")),
            [this] {
              const QString f = QFileDialog::getSaveFileName(
                  this, tr("Export diagram"), {},
                  tr("SVG pictures (*.svg);;PDF documents (*.pdf);;PNG images (*.png)"));
              if (!f.isEmpty()) exportDiagram(f);
            });
  addAction(file, "print", tr("&Print..."), QKeySequence::Print, [this] {
    if (DocumentTab* t = currentTab())
      if (const QString problem = printDiagramWithDialog(*t->scene(), this); !problem.isEmpty())
        statusBar()->showMessage(problem);
  });
  file->addSeparator();
  quit_ = addAction(file, "quit", tr("&Quit"), QKeySequence::Quit, [this] { close(); });

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = undo_->createUndoAction(this, tr("&Undo"));
  undo->setObjectName("undo");
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = undo_->createRedoAction(this, tr("&Redo"));
  redo->setObjectName("redo");
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  addAction(edit, "cut", tr("Cu&t"), QKeySequence::Cut, [this] { copySelection(true); });
  addAction(edit, "copy", tr("&Copy"), QKeySequence::Copy, [this] { copySelection(false); });
  addAction(edit, "paste", tr("&Paste"), QKeySequence::Paste, [this] { paste(); });
  addAction(edit, "delete", tr("&Delete"), QKeySequence::Delete, [this] {
    if (DocumentTab* t = currentTab())
      report(removeItems(*t->document(), t->path(), t->scene()->selection()));
  });
  addAction(edit, "selectAll", tr("Select &All"), QKeySequence::SelectAll, [this] {
    if (DocumentTab* t = currentTab())
      for (QGraphicsItem* i : t->scene()->items())
        i->setSelected(i->flags() & QGraphicsItem::ItemIsSelectable);
  });

  QMenu* comp = menuBar()->addMenu(tr("&Component"));
  addAction(comp, "newComponent", tr("&New Component"), QKeySequence(tr("Ctrl+Shift+N")), [this] {
    DocumentTab* t = currentTab();
    if (t == nullptr) return;
    const QPointF c = t->view()->mapToScene(t->view()->viewport()->rect().center());
    report(newWordComponent(*t->document(), t->path(), snapToGrid({c.x(), c.y()}, 10)));
  });
  addAction(comp, "addPort", tr("Add &Port..."), QKeySequence(), [this] { addPort(); });
  addAction(comp, "parameters", tr("P&arameters..."), QKeySequence(tr("Ctrl+E")),
            [this] { editParameters(); });
  addAction(comp, "openComponent", tr("&Open Component"), QKeySequence(tr("Ctrl+Down")), [this] {
    DocumentTab* t = currentTab();
    if (t != nullptr && t->scene()->selectedComponents().size() == 1)
      t->openComponent(t->scene()->selectedComponents().front());
  });
  addAction(comp, "up", tr("&Up"), QKeySequence(tr("Ctrl+Up")), [this] {
    if (DocumentTab* t = currentTab()) t->goUp();
  });
  comp->addSeparator();
  const auto onSelection = [this](auto edit) {
    return [this, edit] {
      if (DocumentTab* t = currentTab())
        report(edit(*t->document(), t->path(), t->scene()->selectedComponents()));
    };
  };
  addAction(
      comp, "rotate", tr("&Rotate"), QKeySequence(tr("Ctrl+R")),
      onSelection([](ModelDocument& d, const DocumentPath& p, const std::vector<std::string>& n) {
        return rotateComponents(d, p, n, 90);
      }));
  addAction(comp, "flip", tr("&Flip"), QKeySequence(tr("Ctrl+F")),
            onSelection([](ModelDocument& d, const DocumentPath& p,
                           const std::vector<std::string>& n) { return flipComponents(d, p, n); }));
  const std::pair<const char*, AlignEdge> aligns[] = {{"alignLeft", AlignEdge::Left},
                                                      {"alignRight", AlignEdge::Right},
                                                      {"alignTop", AlignEdge::Top},
                                                      {"alignBottom", AlignEdge::Bottom},
                                                      {"alignMiddle", AlignEdge::HorizontalCentre},
                                                      {"alignCentre", AlignEdge::VerticalCentre}};
  QMenu* align = comp->addMenu(tr("A&lign"));
  for (const auto& [name, edge] : aligns) {
    const AlignEdge e = edge;
    addAction(align, name, QString(name).mid(5), QKeySequence(),
              onSelection(
                  [e](ModelDocument& d, const DocumentPath& p, const std::vector<std::string>& n) {
                    return alignComponents(d, p, n, e);
                  }));
  }

  QMenu* view = menuBar()->addMenu(tr("&View"));
  addAction(view, "zoomIn", tr("Zoom &In"), QKeySequence::ZoomIn, [this] {
    if (DocumentTab* t = currentTab()) t->view()->zoomBy(1.25);
  });
  addAction(view, "zoomOut", tr("Zoom &Out"), QKeySequence::ZoomOut, [this] {
    if (DocumentTab* t = currentTab()) t->view()->zoomBy(0.8);
  });
  addAction(view, "fit", tr("&Fit"), QKeySequence(tr("Ctrl+0")), [this] {
    if (DocumentTab* t = currentTab()) t->view()->fitDiagram();
  });
  QAction* snap = addAction(view, "snap", tr("&Snap to Grid"), QKeySequence(), [this] {
    const bool on = action("snap")->isChecked();
    for (int i = 0; i < documents_->count(); ++i)
      static_cast<DocumentTab*>(documents_->widget(i))->scene()->setGrid(on ? 10 : 0);
  });
  snap->setCheckable(true);
  snap->setChecked(true);
  view->addSeparator();
  for (QDockWidget* d : docks) {
    QAction* shown = d->toggleViewAction();
    shown->setObjectName("show" + d->objectName());
    view->addAction(shown);
  }
  addAction(view, "resetLayout", tr("&Reset Layout"), QKeySequence(), [this, docks] {
    restoreState(initialLayout_);
    for (QDockWidget* d : docks) d->show();
  });

  QMenu* model = menuBar()->addMenu(tr("&Model"));
  addAction(model, "build", tr("&Build"), QKeySequence(tr("Ctrl+B")), [this] { build(); });
  addAction(model, "run", tr("&Run..."), QKeySequence(tr("Ctrl+Shift+R")),
            [this] { openRunDialog(); });
  addAction(model, "stop", tr("&Stop"), QKeySequence(), [this] { run_->stop(); });
  addAction(model, "powerFlow", tr("Power &Flow"), QKeySequence(), [this] { showPowerFlow(); });
  model->addSeparator();
  addAction(model, "arrange", tr("&Arrange"), QKeySequence(tr("Ctrl+L")), [this] {
    DocumentTab* t = currentTab();
    if (t == nullptr) return;
    if (auto refusal = arrangeDocument(*t->document(), t->path())) {
      report(refusal);
      return;
    }
    t->scene()->rebuild();
    action("fit")->trigger();
    statusBar()->showMessage(
        tr("Arranged %1")
            .arg(QString::fromStdString(t->path().empty() ? std::string("the top level")
                                                          : pathText(t->path()))));
  });

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About"), this, [this] {
    QMessageBox::about(this, tr("About BondSim"),
                       tr("BondSim %1: a bond-graph modeller.").arg(BONDSIM_VERSION));
  });
  QToolBar* bar = addToolBar(tr("Main"));
  bar->setObjectName("mainToolBar");
  for (const char* n : {"new", "open", "save", "undo", "redo", "rotate", "flip", "newComponent",
                        "up", "build", "run", "stop"})
    bar->addAction(action(n));
  statusBar()->showMessage(tr("Ready"));
  resize(1280, 800);
  // the docks give way to the canvas: narrow side columns, a short bottom row
  resizeDocks({docks[0], docks[3]}, {170, 300}, Qt::Horizontal);
  resizeDocks({docks[1]}, {130}, Qt::Vertical);
  initialLayout_ = saveState();
}

QString ModellerWindow::exportDiagram(const QString& file) {
  DocumentTab* t = currentTab();
  const QString problem = t == nullptr ? tr("there is no diagram to export")
                                       : modeller::exportDiagram(*t->scene(), file);
  statusBar()->showMessage(problem.isEmpty() ? tr("Exported %1").arg(file) : problem);
  return problem;
}

ModellerWindow::~ModellerWindow() {
  // tabs own documents the undo group watches
  while (documents_->count() > 0) delete documents_->widget(0);
}

QAction* ModellerWindow::addAction(QMenu* menu, const QString& name, const QString& text,
                                   const QKeySequence& key, const std::function<void()>& slot) {
  QAction* a = menu->addAction(text, this, slot);
  a->setObjectName(name);
  a->setShortcut(key);
  return a;
}

QAction* ModellerWindow::action(const QString& name) const {
  return findChild<QAction*>(name);
}

DocumentTab* ModellerWindow::currentTab() const {
  return static_cast<DocumentTab*>(documents_->currentWidget());
}

DocumentTab* ModellerWindow::addTab(DocumentTab* tab) {
  undo_->addStack(tab->document()->undoStack());
  tab->scene()->setGrid(action("snap")->isChecked() ? 10 : 0);
  documents_->setCurrentIndex(documents_->addTab(tab, tab->title()));
  undo_->setActiveStack(tab->document()->undoStack());
  connect(tab, &DocumentTab::titleChanged, this, &ModellerWindow::updateTitles);
  connect(tab->document(), &ModelDocument::changed, this, &ModellerWindow::updateTitles);
  connect(tab, &DocumentTab::statusMessage, this,
          [this](const QString& m) { statusBar()->showMessage(m); });
  connect(tab, &DocumentTab::parametersRequested, this, [this, tab](const QString& name) {
    tab->scene()->selectComponent(name.toStdString());
    editParameters();
  });
  connect(tab->view(), &DiagramView::paletteItemDropped, this,
          [this](const QString& key, QPointF at) { placeItem(key, at); });
  return tab;
}

void ModellerWindow::updateTitles() {
  for (int i = 0; i < documents_->count(); ++i)
    documents_->setTabText(i, static_cast<DocumentTab*>(documents_->widget(i))->title());
}

bool ModellerWindow::openFile(const QString& file) {
  try {
    addTab(new DocumentTab(ModelDocument::open(file)));
    ui::RecentFiles().remember(file);
    statusBar()->showMessage(tr("Opened %1").arg(file));
    return true;
  } catch (const std::exception& e) {
    statusBar()->showMessage(QString::fromStdString(e.what()));
    if (!askSave_) QMessageBox::warning(this, tr("Open"), QString::fromStdString(e.what()));
    return false;
  }
}

DocumentTab* ModellerWindow::newModel(const QString& name) {
  return addTab(new DocumentTab(ModelDocument::createEmpty(name.toStdString())));
}

bool ModellerWindow::saveCurrent(const QString& file) {
  DocumentTab* t = currentTab();
  if (t == nullptr) return false;
  QString target = file.isEmpty() ? t->document()->filePath() : file;
  if (target.isEmpty()) {
    target =
        QFileDialog::getSaveFileName(this, tr("Save model"), {}, tr("Bond-graph models (*.bgm)"));
    if (target.isEmpty()) return false;
  }
  try {
    t->document()->save(target);
    ui::RecentFiles().remember(target);
    statusBar()->showMessage(tr("Saved %1").arg(target));
    updateTitles();
    return true;
  } catch (const std::exception& e) {
    statusBar()->showMessage(QString::fromStdString(e.what()));
    return false;
  }
}

std::string ModellerWindow::placeItem(const QString& key, QPointF scenePos) {
  DocumentTab* t = currentTab();
  if (t == nullptr) return {};
  const bondgraph::Point at = snapToGrid({scenePos.x(), scenePos.y()}, t->scene()->grid());
  std::string name;
  if (key.startsWith("kind:")) {
    const auto kind = bondgraph::kindFromName(key.mid(5).toStdString());
    const bondgraph::Document* d = t->document()->document(t->path());
    if (!kind || d == nullptr) return {};
    report(addComponent(*t->document(), t->path(),
                        makeComponent(*kind, uniqueName(*d, nameStem(*kind)), at), &name));
  } else if (key.startsWith("library:")) {
    const QStringList parts = key.mid(8).split('|');
    if (parts.size() != 2) return {};
    report(addLibraryComponent(*t->document(), t->path(), parts[0].toStdString(),
                               parts[1].toStdString(), at, &name));
  }
  return name;
}

void ModellerWindow::report(const std::optional<std::string>& refusal) {
  if (refusal) statusBar()->showMessage(QString::fromStdString(*refusal));
}

void ModellerWindow::copySelection(bool cut) {
  DocumentTab* t = currentTab();
  if (t == nullptr) return;
  const Selection s = t->scene()->selection();
  const std::string text = copyItems(*t->document(), t->path(), s);
  if (text.empty()) {
    statusBar()->showMessage(tr("Select components to copy"));
    return;
  }
  auto* data = new QMimeData;
  data->setData(kClipboardMime, QByteArray::fromStdString(text));
  data->setText(QString::fromStdString(text));
  QApplication::clipboard()->setMimeData(data);
  pasteCount_ = 0;
  if (cut) report(removeItems(*t->document(), t->path(), s));
}

void ModellerWindow::paste() {
  DocumentTab* t = currentTab();
  if (t == nullptr) return;
  const QMimeData* data = QApplication::clipboard()->mimeData();
  const QByteArray bytes = data == nullptr                   ? QByteArray()
                           : data->hasFormat(kClipboardMime) ? data->data(kClipboardMime)
                                                             : data->text().toUtf8();
  std::vector<std::string> names;
  const double shift = 20.0 * ++pasteCount_;
  report(pasteItems(*t->document(), t->path(), bytes.toStdString(), {shift, shift}, &names));
  t->scene()->rebuild();
  for (const auto& n : names)
    if (auto* item = t->scene()->componentItem(n)) item->setSelected(true);
}

void ModellerWindow::addPort() {
  DocumentTab* t = currentTab();
  if (t == nullptr) return;
  const auto selected = t->scene()->selectedComponents();
  if (t->path().empty() && selected.size() != 1) {
    statusBar()->showMessage(
        tr("Select one component to add a port to it, or open a component: the top document "
           "has no ports"));
    return;
  }
  bool ok = false;
  const QStringList kinds{tr("power in"), tr("power out"), tr("signal in"), tr("signal out")};
  const QString kind =
      QInputDialog::getItem(this, tr("Add port"), tr("Kind"), kinds, 0, false, &ok);
  if (!ok) return;
  const QString name =
      QInputDialog::getText(this, tr("Add port"), tr("Name"), QLineEdit::Normal, "p", &ok);
  if (!ok) return;
  if (selected.size() == 1) {
    // a port on the selected component (a junction, a block, or a signal input of an element)
    const QStringList sides{"left", "right", "top", "bottom"};
    const QString side =
        QInputDialog::getItem(this, tr("Add port"), tr("Side"), sides, 0, false, &ok);
    if (!ok) return;
    const auto* d = t->document()->document(t->path());
    const auto* c = d == nullptr ? nullptr : d->component(selected.front());
    if (c == nullptr) return;
    bondgraph::Port port;
    port.spec.name = name.toStdString();
    const int k = static_cast<int>(kinds.indexOf(kind));
    port.spec.kind = k < 2    ? bondgraph::PortKind::Power
                     : k == 2 ? bondgraph::PortKind::SignalIn
                              : bondgraph::PortKind::SignalOut;
    port.spec.direction =
        k == 1 || k == 3 ? bondgraph::PowerDirection::Out : bondgraph::PowerDirection::In;
    port.side = side.toStdString();
    port.offset = freePortOffset(*c, port.side);
    report(addComponentPort(*t->document(), t->path(), selected.front(), port));
    return;
  }
  bondgraph::PortSpec spec;
  spec.name = name.toStdString();
  const int k = static_cast<int>(kinds.indexOf(kind));
  spec.kind = k < 2    ? bondgraph::PortKind::Power
              : k == 2 ? bondgraph::PortKind::SignalIn
                       : bondgraph::PortKind::SignalOut;
  spec.direction = k == 1 ? bondgraph::PowerDirection::Out : bondgraph::PowerDirection::In;
  const bool left = k == 0 || k == 2;
  const auto* d = t->document()->document(t->path());
  const double y = 80.0 + 60.0 * static_cast<double>(d == nullptr ? 0 : d->ports.size() % 5);
  report(addDocumentPort(*t->document(), t->path(), spec, {left ? 0.0 : 600.0, y}));
}

void ModellerWindow::editParameters() {
  DocumentTab* t = currentTab();
  if (t == nullptr) return;
  const auto names = t->scene()->selectedComponents();
  const bondgraph::Document* d = t->document()->document(t->path());
  if (d != nullptr && names.empty()) {
    // nothing selected: the parameters of the document shown (the model's own at the top)
    bondgraph::Component owner;
    owner.kind = bondgraph::ElementKind::Word;
    owner.name = t->path().empty() ? t->document()->model().name : t->path().back();
    owner.parameters = d->parameters;
    ParameterDialog dialog(owner, this);
    if (dialog.exec() != QDialog::Accepted) return;
    report(setDocumentParameters(*t->document(), t->path(), dialog.parameters()));
    return;
  }
  if (names.size() != 1 || d == nullptr || d->component(names.front()) == nullptr) {
    statusBar()->showMessage(tr("Select one component to edit its parameters"));
    return;
  }
  ParameterDialog dialog(*d->component(names.front()), this);
  if (dialog.exec() != QDialog::Accepted) return;
  report(setComponentValues(*t->document(), t->path(), names.front(), dialog.properties(),
                            dialog.parameters()));
}

bool ModellerWindow::build() {
  DocumentTab* t = currentTab();
  if (t == nullptr) return false;
  statusBar()->showMessage(tr("Building ..."));
  return build_->start(t->document()->model(), t->document());
}

void ModellerWindow::showError(const BuildError& error) {
  // the model that was built, saved or not; never another model that merely has such a path
  DocumentTab* built = nullptr;
  for (int i = 0; i < documents_->count(); ++i) {
    auto* tab = static_cast<DocumentTab*>(documents_->widget(i));
    if (tab->document() == build_->source()) built = tab;
  }
  if (built == nullptr) {
    statusBar()->showMessage(tr("The model of this error is no longer open"));
    return;
  }
  documents_->setCurrentWidget(built);
  if (!built->openPath(error.document)) return;
  if (!error.component.empty()) built->scene()->selectComponent(error.component, error.port);
  statusBar()->showMessage(QString::fromStdString(error.text));
}

bool ModellerWindow::run(const RunChoice& choice) {
  DocumentTab* t = currentTab();
  if (t == nullptr) return false;
  if (!(choice.run == t->document()->model().run))
    report(setRunSettings(*t->document(), choice.run));
  statusBar()->showMessage(tr("Running ..."));
  if (run_->isRunning()) return false;
  run_->setLiveParameters(parameters_->liveNames());
  // values set before the run apply at its first output time (t0), as changes that are logged
  for (const auto& [name, value] : parameters_->changedValues())
    run_->scheduleChange({-std::numeric_limits<double>::infinity(), name.toStdString(), value});
  if (!run_->start(*t->document(), choice)) return false;
  parameters_->setRunning(true, run_->runLiveParameters());
  for (QDockWidget* d : findChildren<QDockWidget*>()) {
    if (d->widget() == parameters_) d->show();  // shown during a run, connected or not
  }
  return true;
}

bool ModellerWindow::showPowerFlow() {
  DocumentTab* t = currentTab();
  if (t == nullptr) return false;
  if (run_->powerFlowSource() != t->document()) {
    statusBar()->showMessage(tr("Power Flow shows the last run of this model: run it first"));
    return false;
  }
  // every tab of the model that ran: its bonds coloured by their mean |power|, with a legend
  for (int i = 0; i < documents_->count(); ++i) {
    auto* tab = static_cast<DocumentTab*>(documents_->widget(i));
    if (tab->document() == t->document()) tab->scene()->setPowerFlow(run_->powerFlow());
  }
  action("fit")->trigger();  // the legend under the diagram in view
  statusBar()->showMessage(tr("Power Flow: the bonds' mean |power| over the last run, up to %1 W")
                               .arg(QString::number(largestBondPower(run_->powerFlow()), 'g', 3)));
  return true;
}

void ModellerWindow::openRunDialog() {
  DocumentTab* t = currentTab();
  if (t == nullptr) return;
  RunDialog dialog(t->document()->model().run, this,
                   QString::fromStdString(t->document()->model().name));
  if (dialog.exec() == QDialog::Accepted) run(dialog.choice());
}

bool ModellerWindow::maySave(DocumentTab* tab) {
  if (tab == nullptr || !tab->document()->isModified()) return true;
  const QString name = QString::fromStdString(tab->document()->model().name);
  const auto answer =
      askSave_
          ? askSave_(name)
          : QMessageBox::warning(this, tr("Unsaved changes"),
                                 tr("'%1' has unsaved changes. Save them?").arg(name),
                                 QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Discard) return true;
  documents_->setCurrentWidget(tab);
  return saveCurrent();
}

void ModellerWindow::closeEvent(QCloseEvent* event) {
  for (int i = 0; i < documents_->count(); ++i) {
    if (!maySave(static_cast<DocumentTab*>(documents_->widget(i)))) {
      event->ignore();
      return;
    }
  }
  event->accept();
}

}  // namespace bondsim::modeller
