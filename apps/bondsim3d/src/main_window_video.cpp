// the main window's video and trace actions: File > Start Video / End Video, the REC indicator,
// View > Show Probe Trace and Trace Probe
#include <QActionGroup>
#include <QDir>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QStatusBar>

#include "live_scene.h"
#include "main_window.h"
#include "pipe_controller.h"
#include "scene_view.h"
#include "video_dialog.h"
#include "viewer_palette.h"

namespace bondsim::viewer {

namespace {

// the scene's probe paths, in SceneInstance::probes order
QStringList probePaths(const SceneDocument* doc) {
  QStringList paths;
  if (doc == nullptr || doc->liveScene() == nullptr) return paths;
  for (const auto& p : doc->liveScene()->instance().probes) {
    paths << QString::fromStdString(p.path);
  }
  return paths;
}

}  // namespace

void MainWindow::createVideoActions(QMenu* file) {
  startVideo_ = file->addAction(tr("Start &Video..."), this, &MainWindow::startVideoWithDialog);
  endVideo_ = file->addAction(tr("&End Video"), this, [this] {
    QString error;
    if (!recording_->stop(&error)) QMessageBox::warning(this, tr("End Video"), error);
  });
  endVideo_->setEnabled(false);
  connect(recording_, &VideoRecording::recordingChanged, this, &MainWindow::showRecordingState);
  connect(recording_, &VideoRecording::framesChanged, this, &MainWindow::showRecordingState);
  connect(recording_, &VideoRecording::pausedChanged, this, &MainWindow::showRecordingState);
  connect(recording_, &VideoRecording::message, this,
          [this](const QString& text) { statusBar()->showMessage(text, 10000); });
}

void MainWindow::createTraceActions(QMenu* view) {
  showTrace_ = view->addAction(tr("Show Probe &Trace"));
  showTrace_->setCheckable(true);
  connect(showTrace_, &QAction::toggled, this, [this](bool on) {
    for (const auto& d : documents_) d->view->setTraceVisible(on);
  });
  traceMenu_ = view->addMenu(tr("Trace &Probe"));
  connect(traceMenu_, &QMenu::aboutToShow, this, &MainWindow::fillTraceMenu);
  view->addAction(tr("C&lear Probe Trace"), this, [this] {
    if (SceneView* v = activeView()) v->clearTrace();
  });
  // a new simulator run draws a new path
  connect(pipe_, &PipeController::sessionStarted, this, [this](SceneDocument* doc) {
    if (SceneView* v = viewOf(doc)) v->clearTrace();
  });
}

void MainWindow::fillTraceMenu() {
  traceMenu_->clear();
  SceneView* view = activeView();
  const QStringList probes = probePaths(activeDocument());
  if (view == nullptr || probes.isEmpty()) {
    traceMenu_->addAction(tr("(no probes)"))->setEnabled(false);
    return;
  }
  auto* group = new QActionGroup(traceMenu_);
  for (int i = 0; i < probes.size(); ++i) {
    QAction* a = traceMenu_->addAction(probes[i], this, [view, i] { view->setTraceProbe(i); });
    a->setCheckable(true);
    a->setChecked(view->traceProbe() == i);
    group->addAction(a);
  }
}

SceneView* MainWindow::viewOf(const SceneDocument* document) const {
  for (const auto& d : documents_) {
    if (d->document.get() == document) return d->view;
  }
  return nullptr;
}

RecordingRequest MainWindow::defaultVideoRequest() const {
  RecordingRequest r;
  r.file = QDir::current().filePath("bondsim-recording.mp4");
  if (SceneDocument* doc = activeDocument(); doc != nullptr && !doc->path().isEmpty()) {
    r.file = QDir::current().filePath(QFileInfo(doc->path()).completeBaseName() + ".mp4");
  }
  if (SceneView* view = activeView()) {
    const QSize size = view->pixelSize();
    if (size.width() >= 16 && size.height() >= 16) {
      r.width = size.width();
      r.height = size.height();
    }
    r.traceProbe = view->traceProbe();
  }
  r.fps = pipe_->isConnected() && pipe_->frameRate() > 0 ? pipe_->frameRate() : 20;
  return r;
}

void MainWindow::startVideoWithDialog() {
  SceneDocument* doc = activeDocument();
  SceneView* view = activeView();
  if (doc == nullptr || doc->liveScene() == nullptr || view == nullptr) {
    QMessageBox::warning(this, tr("Start Video"),
                         tr("There is no 3D scene to record: open a project first."));
    return;
  }
  const RecordingRequest defaults = defaultVideoRequest();
  std::optional<RecordingRequest> request;
  if (askVideo_) {
    request = askVideo_(defaults, probePaths(doc));
  } else {
    StartVideoDialog dialog(defaults, view->pixelSize(), probePaths(doc), this);
    if (dialog.exec() == QDialog::Accepted) request = dialog.request();
  }
  if (!request) return;
  QString error;
  if (!recording_->start(doc, view, *request, &error)) {
    QMessageBox::warning(this, tr("Start Video"), error);
    return;
  }
  statusBar()->showMessage(tr("Recording %1 at %2x%3, %4 fps: one frame per simulator frame")
                               .arg(request->file)
                               .arg(request->width)
                               .arg(request->height)
                               .arg(request->fps),
                           10000);
}

void MainWindow::showRecordingState() {
  const bool on = recording_->isRecording();
  startVideo_->setEnabled(!on);
  endVideo_->setEnabled(on);
  if (!on) {
    recLabel_->hide();
    recLabel_->clear();
    return;
  }
  const long n = recording_->frames();
  const QString count = n == 1 ? tr("1 frame") : tr("%1 frames").arg(n);
  const QString state = recording_->isPaused() ? tr(" (paused)") : QString();
  recLabel_->setText(QString("<span style=\"color:%1; font-weight:bold\">\u25cf REC</span>"
                             "%2 %3")
                         .arg(viewerColours(palette()).warning.name(), state, count));
  recLabel_->setToolTip(recording_->file());
  recLabel_->show();
}

}  // namespace bondsim::viewer
