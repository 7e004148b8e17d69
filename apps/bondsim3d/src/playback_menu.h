#pragma once

#include <QList>
#include <QObject>

class QAction;
class QMenu;

namespace bondsim::viewer {

class PipeController;

/// Scene > Pause, Step and Speed: the playback of a pipe session (PipeController). Keys after
/// the mpv player: Space pauses and resumes, '.' steps one frame, '[' and ']' halve and double
/// the speed factor.
class PlaybackMenu : public QObject {
  Q_OBJECT

 public:
  /// adds the actions to `menu`, driving `pipe`
  PlaybackMenu(PipeController* pipe, QMenu* menu, QObject* parent);

  /// Pause (checkable): holds the simulator's frames
  QAction* pauseAction() const { return pause_; }
  /// Step: lets one frame through, pausing first
  QAction* stepAction() const { return step_; }
  /// Slower ('['): the next lower speed factor
  QAction* slowerAction() const { return slower_; }
  /// Faster (']'): the next higher speed factor
  QAction* fasterAction() const { return faster_; }
  /// the Speed submenu (checkable, exclusive): "As Sent" (factor 0) first, then 0.1x to 4x;
  /// each action's data() is its factor
  const QList<QAction*>& speedActions() const { return speeds_; }

 private:
  void chooseSpeed(int index);

  PipeController* pipe_;
  QAction* pause_;
  QAction* step_;
  QAction* slower_;
  QAction* faster_;
  QList<QAction*> speeds_;
};

}  // namespace bondsim::viewer
