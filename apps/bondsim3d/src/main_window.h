#pragma once

#include <QMainWindow>
#include <QMessageBox>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "bondsim/render/follow_camera.h"
#include "scene_document.h"
#include "video_recording.h"

class QMdiArea;
class QMdiSubWindow;
class QLabel;
class QAction;
class QMenu;
class QPlainTextEdit;
class QTabWidget;

namespace bondsim::viewer {

class DrivenMarker;
class PipeController;
class PlaybackMenu;

class JointsDock;
class ProbesDock;
class SceneView;
class TreeEditor;
class TreePane;
class XmlHighlighter;

/// the viewer's main window: Tree View and XML Output tabs on the left, the 3D document windows
/// (several at once) on the right, Joints and Probes docks
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  /// an empty main frame, as the paper's Fig. 3 shows it
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  /// opens a scene file as a new document and builds its 3D scene; false with `error`
  /// (file:line: message) when it cannot
  bool openFile(const QString& path, QString* error);
  /// opens the built-in sample scene as a new document
  void openSample();
  /// a new unsaved robot, tool, object or project with a machine-generated id
  SceneDocument* newDocument(ModelKind kind);
  /// imports the URDF `urdfFile` as the robot file `robotFile` (meshes to its model root's
  /// Parts/), then opens it; package:// URIs resolve through $ROS_PACKAGE_PATH and the URDF's
  /// folders. False with `error` (file:line: message) when it cannot; nothing is written then
  bool importUrdf(const QString& urdfFile, const QString& robotFile, QString* error);
  /// saves the active document to `path` (its own path when empty); false with `error`
  bool saveActive(const QString& path, QString* error);
  /// (re)builds the active document's 3D scene from its tree; false with `error`
  bool createScene(QString* error);
  /// closes the active document, asking first when it has unsaved changes; false when kept
  bool closeActive();

  /// the active document, or nullptr
  SceneDocument* activeDocument() const;
  /// The pipe to a simulator (Scene > Open Pipe / Close Pipe).
  PipeController* pipe() const { return pipe_; }
  /// The video recording (File > Start Video / End Video).
  VideoRecording* videoRecording() const { return recording_; }
  /// File > Start Video...: enabled while not recording
  QAction* startVideoAction() const { return startVideo_; }
  /// File > End Video: enabled only while recording
  QAction* endVideoAction() const { return endVideo_; }
  /// Scene > Pause, Step and Speed
  PlaybackMenu* playback() const { return playback_; }
  /// the status bar's simulated time and real-time factor of the pipe session
  QLabel* timeLabel() const { return timeLabel_; }
  /// the mark on the document window the pipe drives
  DrivenMarker* drivenMarker() const { return marker_; }
  /// View > Reset View (Home): the iso view, fitted
  QAction* resetViewAction() const { return resetView_; }
  /// View > Save Screenshot... (Ctrl+Shift+E, as Export Diagram in the modeller)
  QAction* screenshotAction() const { return screenshot_; }
  /// writes the active 3D view as a PNG to `path`; false with `error` naming the file
  bool saveScreenshot(const QString& path, QString* error);
  /// replaces the Save Screenshot file question (an empty answer cancels), e.g. in tests
  void setScreenshotQuestion(std::function<QString()> ask) { askScreenshot_ = std::move(ask); }
  /// the status bar's red "● REC" indicator with the frame count; hidden when not recording
  QLabel* recordingLabel() const { return recLabel_; }
  /// View > Show Probe Trace (checkable): the live views draw the traced probe's path
  QAction* showTraceAction() const { return showTrace_; }
  /// View > Follow: "None", then every probe and element of the active scene (filled on show)
  QMenu* followMenu() const { return followMenu_; }
  /// View > Follow PATH in the active view (an empty path stops following); false with `error`
  /// naming the path and some valid ones when the scene has no such probe or element
  bool followPath(const QString& path, QString* error = nullptr);
  /// replaces the Follow Settings dialog (given the current settings; nullopt cancels), e.g. in
  /// tests
  void setFollowQuestion(
      std::function<std::optional<render::FollowSettings>(const render::FollowSettings&)> ask) {
    askFollow_ = std::move(ask);
  }
  /// what Start Video offers: the active view's size, the pipe's frame rate (else 20), the
  /// view's traced probe
  RecordingRequest defaultVideoRequest() const;
  /// replaces the Start Video dialog (given the defaults and the probe paths; nullopt cancels),
  /// e.g. in tests
  void setVideoQuestion(
      std::function<std::optional<RecordingRequest>(const RecordingRequest&, const QStringList&)>
          ask) {
    askVideo_ = std::move(ask);
  }
  /// the 3D view of the active document, or nullptr
  SceneView* activeView() const;
  /// the number of open documents
  int documentCount() const { return static_cast<int>(documents_.size()); }
  /// makes document `index` (open order) the active one
  void activateDocument(int index);
  /// arranges the document windows side by side
  void tileDocuments();
  /// the Tree View tab
  TreePane* treePane() const { return tree_; }
  /// the tree's Edit actions
  TreeEditor* treeEditor() const { return editor_; }
  /// the XML Output tab
  QPlainTextEdit* xmlPane() const { return xml_; }
  /// the tab widget holding Tree View and XML Output
  QTabWidget* leftTabs() const { return tabs_; }
  /// the Joints dock
  JointsDock* jointsDock() const { return joints_; }
  /// the Probes dock
  ProbesDock* probesDock() const { return probes_; }
  /// replaces the "save changes?" question (Save, Discard or Cancel), e.g. in tests
  void setSaveQuestion(std::function<QMessageBox::StandardButton(const QString&)> ask) {
    askToSave_ = std::move(ask);
  }

 protected:
  /// asks about unsaved changes of every document before the window closes
  void closeEvent(QCloseEvent* event) override;
  /// a new palette (theme) recolours the XML pane and the REC indicator
  void changeEvent(QEvent* event) override;
  /// catches a document window's close to ask about unsaved changes
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  PipeController* pipe_ = nullptr;
  QLabel* pipeLabel_ = nullptr;
  VideoRecording* recording_ = nullptr;
  QLabel* recLabel_ = nullptr;
  QAction* startVideo_ = nullptr;
  QAction* endVideo_ = nullptr;
  QAction* showTrace_ = nullptr;
  QMenu* traceMenu_ = nullptr;
  QMenu* followMenu_ = nullptr;
  std::function<std::optional<render::FollowSettings>(const render::FollowSettings&)> askFollow_;
  std::function<std::optional<RecordingRequest>(const RecordingRequest&, const QStringList&)>
      askVideo_;
  XmlHighlighter* highlighter_ = nullptr;
  PlaybackMenu* playback_ = nullptr;
  QLabel* timeLabel_ = nullptr;
  DrivenMarker* marker_ = nullptr;
  QAction* resetView_ = nullptr;
  QAction* screenshot_ = nullptr;
  std::function<QString()> askScreenshot_;
  void createViewerControls(QMenu* scene, QMenu* view);
  void createVideoActions(QMenu* file);
  void createTraceActions(QMenu* view);
  void fillTraceMenu();
  void createFollowActions(QMenu* view);
  void fillFollowMenu();
  void startVideoWithDialog();
  void showRecordingState();
  SceneView* viewOf(const SceneDocument* document) const;
  // one open document and its 3D window
  struct OpenDocument {
    std::unique_ptr<SceneDocument> document;
    QMdiSubWindow* window = nullptr;
    SceneView* view = nullptr;
  };
  void createMenus();
  void createFileMenu();
  void showDocument(QMdiSubWindow* window);
  void refreshTree();
  void openWithDialog(const QString& folderHint);
  void saveWithDialog(bool askName);
  void importUrdfWithDialog();
  void rememberRecent(const QString& path);
  void fillRecentMenu();
  bool confirmClose(OpenDocument& doc);
  OpenDocument* documentOf(QMdiSubWindow* window) const;
  SceneDocument* addDocument(std::unique_ptr<SceneDocument> document, QString* error);

  TreePane* tree_;
  TreeEditor* editor_;
  QPlainTextEdit* xml_;
  QTabWidget* tabs_;
  QMdiArea* mdi_;
  JointsDock* joints_;
  ProbesDock* probes_;
  QMenu* recentMenu_ = nullptr;
  std::vector<std::unique_ptr<OpenDocument>> documents_;
  std::function<QMessageBox::StandardButton(const QString&)> askToSave_;
};

}  // namespace bondsim::viewer
