#include "driven_marker.h"

#include <QApplication>
#include <QIcon>
#include <QMdiSubWindow>
#include <QStyle>

#include "pipe_controller.h"

namespace bondsim::viewer {

DrivenMarker::DrivenMarker(PipeController* pipe,
                           std::function<QMdiSubWindow*(SceneDocument*)> windowOf, QObject* parent)
    : QObject(parent), pipe_(pipe), windowOf_(std::move(windowOf)) {
  connect(pipe_, &PipeController::sessionStarted, this, &DrivenMarker::mark);
  connect(pipe_, &PipeController::sessionEnded, this, &DrivenMarker::unmark);
  connect(pipe_, &PipeController::closed, this, &DrivenMarker::unmark);
}

QString DrivenMarker::suffix(const QString& model) {
  return tr(" - driven by %1").arg(model);
}

void DrivenMarker::mark(SceneDocument* document) {
  unmark();
  QMdiSubWindow* window = windowOf_(document);
  if (window == nullptr) return;
  marked_ = window;
  title_ = window->windowTitle();
  window->setWindowTitle(title_ + suffix(QString::fromStdString(pipe_->modelName())));
  window->setWindowIcon(QApplication::style()->standardIcon(QStyle::SP_MediaPlay));
}

void DrivenMarker::unmark() {
  if (marked_ == nullptr) return;
  marked_->setWindowTitle(title_);
  marked_->setWindowIcon(QIcon());
  marked_.clear();
}

}  // namespace bondsim::viewer
