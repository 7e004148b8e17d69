#pragma once

#include <QMdiSubWindow>
#include <QObject>
#include <QPointer>
#include <QString>
#include <functional>

namespace bondsim::viewer {

class PipeController;
class SceneDocument;

/// Marks the document window that a pipe session drives: its title gets the suffix
/// " - driven by <model>" and the window the pipe's icon, until the session ends.
class DrivenMarker : public QObject {
  Q_OBJECT

 public:
  /// watches `pipe`; `windowOf` finds a document's window (nullptr when it has none)
  DrivenMarker(PipeController* pipe, std::function<QMdiSubWindow*(SceneDocument*)> windowOf,
               QObject* parent);
  /// the suffix shown while `model` drives a window: " - driven by <model>"
  static QString suffix(const QString& model);
  /// the marked window; nullptr while no session runs
  QMdiSubWindow* markedWindow() const { return marked_.data(); }

 private:
  void mark(SceneDocument* document);
  void unmark();

  PipeController* pipe_;
  std::function<QMdiSubWindow*(SceneDocument*)> windowOf_;
  QPointer<QMdiSubWindow> marked_;
  QString title_;  // the window's title before it was marked
};

}  // namespace bondsim::viewer
