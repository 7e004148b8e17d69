#pragma once

#include <QMainWindow>
#include <QMessageBox>
#include <functional>

#include "bondsim/bondgraph/model.h"
#include "document_path.h"
#include "run_dialog.h"

class QTabWidget;
class QUndoGroup;

namespace bondsim::modeller {

class BuildPanel;
class DocumentTab;
class PaletteWidget;
class ParametersPanel;
class PlotPanel;
class RunPanel;
struct BuildError;

/// The modeller's main window: tabbed models, each with a canvas; the palette; Build
/// messages; the run panel and its plots; and the File, Edit, Component, View and Model menus.
class ModellerWindow : public QMainWindow {
  Q_OBJECT

 public:
  /// A window with no model open; `libraryFolder` fills the palette's library group
  /// (defaultLibraryFolder() when empty).
  explicit ModellerWindow(QWidget* parent = nullptr, const QString& libraryFolder = {});
  ~ModellerWindow() override;
  /// The tab widget holding the models.
  QTabWidget* documents() const { return documents_; }
  /// The File > Quit action.
  QAction* quitAction() const { return quit_; }
  /// The tab shown, or nullptr.
  DocumentTab* currentTab() const;
  /// Opens a model file in a new tab; on failure shows the error and returns false.
  bool openFile(const QString& file);
  /// A new, empty model in a new tab.
  DocumentTab* newModel(const QString& name = "untitled");
  /// Saves the current model (to `file`, or to its own file when empty); false on failure.
  bool saveCurrent(const QString& file = {});
  /// Places palette item `key` ("kind:C", "library:<folder>|Name") at `scenePos` of the
  /// current document; returns the new component's name ("" when refused).
  std::string placeItem(const QString& key, QPointF scenePos);
  /// Starts building the current model (Model > Build).
  bool build();
  /// Model > Power Flow: colours the bonds of the current model's tabs by their mean |power|
  /// over its last run, with a legend; false (and a status message) without such a run.
  bool showPowerFlow();
  /// Starts a run of the current model with `choice` (what the Run dialog does on OK).
  bool run(const RunChoice& choice);
  /// Exports the current document's diagram to `file` (.svg, .pdf or .png, see
  /// exportDiagram() in diagram_export.h); "" on success, else why not (also in the status bar).
  QString exportDiagram(const QString& file);
  /// Shows the component a Build error names (opening its document).
  void showError(const BuildError& error);
  /// Opens the parameter dialog of the selected component.
  void editParameters();
  /// The Build list.
  BuildPanel* buildPanel() const { return build_; }
  /// The run panel.
  RunPanel* runPanel() const { return run_; }
  /// The plots.
  PlotPanel* plotPanel() const { return plots_; }
  /// The Parameters dock's panel (live parameters).
  ParametersPanel* parametersPanel() const { return parameters_; }
  /// The palette.
  PaletteWidget* palette() const { return palette_; }
  /// An action by its object name (e.g. "undo", "rotate", "build"), or nullptr.
  QAction* action(const QString& name) const;
  /// Replaces the "save changes?" question on close (tests); returns Save, Discard or Cancel.
  void setSaveQuestion(std::function<QMessageBox::StandardButton(const QString&)> ask) {
    askSave_ = std::move(ask);
  }

 protected:
  /// Asks about unsaved work before closing.
  void closeEvent(QCloseEvent* event) override;

 private:
  QAction* addAction(QMenu* menu, const QString& name, const QString& text, const QKeySequence& key,
                     const std::function<void()>& slot);
  DocumentTab* addTab(DocumentTab* tab);
  bool maySave(DocumentTab* tab);
  void report(const std::optional<std::string>& refusal);
  void copySelection(bool cut);
  void paste();
  void addPort();
  void openRunDialog();
  void updateTitles();

  QTabWidget* documents_;
  QUndoGroup* undo_;
  PaletteWidget* palette_;
  BuildPanel* build_;
  PlotPanel* plots_;
  RunPanel* run_;
  ParametersPanel* parameters_;
  QAction* quit_;
  int pasteCount_ = 0;
  QByteArray initialLayout_;  ///< the docks as first laid out (View > Reset Layout)
  std::function<QMessageBox::StandardButton(const QString&)> askSave_;
};

}  // namespace bondsim::modeller
