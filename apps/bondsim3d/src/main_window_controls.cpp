// the main window's pipe playback (Pause, Step, Speed, time read-out, driven marker) and
// View > Save Screenshot; colours that follow the palette
#include <QAction>
#include <QEvent>
#include <QFileDialog>
#include <QLabel>
#include <QMdiSubWindow>
#include <QMenu>
#include <QPlainTextEdit>
#include <QStatusBar>

#include "driven_marker.h"
#include "main_window.h"
#include "pipe_controller.h"
#include "playback_menu.h"
#include "scene_view.h"
#include "view_screenshot.h"
#include "xml_highlighter.h"

namespace bondsim::viewer {

void MainWindow::createViewerControls(QMenu* scene, QMenu* view) {
  playback_ = new PlaybackMenu(pipe_, scene, this);
  timeLabel_ = new QLabel;
  timeLabel_->setObjectName("timeLabel");
  connect(pipe_, &PipeController::readoutChanged, timeLabel_, &QLabel::setText);
  marker_ = new DrivenMarker(
      pipe_,
      [this](SceneDocument* document) -> QMdiSubWindow* {
        for (const auto& d : documents_) {
          if (d->document.get() == document) return d->window;
        }
        return nullptr;
      },
      this);

  view->addSeparator();
  screenshot_ = view->addAction(tr("Save &Screenshot..."), this, [this] {
    const QString path = askScreenshot_();
    if (path.isEmpty()) return;
    QString error;
    if (!saveScreenshot(path, &error)) QMessageBox::warning(this, tr("Save Screenshot"), error);
  });
  screenshot_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E));
  askScreenshot_ = [this] {
    return QFileDialog::getSaveFileName(this, tr("Save Screenshot"), QString(),
                                        tr("PNG images (*.png)"));
  };
}

void MainWindow::changeEvent(QEvent* event) {
  QMainWindow::changeEvent(event);
  if (event->type() != QEvent::PaletteChange && event->type() != QEvent::ApplicationPaletteChange) {
    return;
  }
  highlighter_->setPalette(palette());
  showRecordingState();
}

bool MainWindow::saveScreenshot(const QString& path, QString* error) {
  SceneView* view = activeView();
  try {
    if (view == nullptr) throw std::runtime_error("no 3D view is open");
    saveViewScreenshot(*view, path);
  } catch (const std::exception& e) {
    if (error != nullptr) *error = QString::fromStdString(e.what());
    return false;
  }
  statusBar()->showMessage(tr("Saved %1").arg(path), 8000);
  return true;
}

}  // namespace bondsim::viewer
