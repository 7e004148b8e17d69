#pragma once

#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>
#include <memory>
#include <string>
#include <vector>

#include "frame_gate.h"
#include "scene_document.h"
#include "time_readout.h"

namespace bondsim::ipc {
class ViewerLink;
}

namespace bondsim::viewer {

class MainWindow;

/// The viewer's end of the pipe in the GUI: Open Pipe creates the channel, a
/// timer polls it from the event loop, a simulator binds to the active document
/// (which it then drives until the session ends, whichever document is active), each
/// frame moves that document's scene and is answered with its probes; Close Pipe ends
/// it. Pause holds the frames in the pipe unanswered (the simulator waits for its
/// replies), Step lets one through, a speed factor paces them.
class PipeController : public QObject {
  Q_OBJECT

 public:
  /// A closed pipe serving `window`'s active document.
  explicit PipeController(MainWindow* window);
  ~PipeController() override;

  /// Opens the pipe `name` ("" = the default); false with the reason in `error`.
  bool open(const QString& name, QString* error);
  /// Ends any session with a bye and removes the channel.
  void close();
  /// True while the pipe is open.
  bool isOpen() const { return link_ != nullptr; }
  /// The status-bar text: closed, waiting, connected to a model, or the last error.
  const QString& statusText() const { return status_; }
  /// Frames answered since the pipe was opened.
  long framesServed() const { return frames_; }
  /// True while a simulator is bound and sending frames.
  bool isConnected() const { return connected_; }
  /// The simulator's frame rate, 1 / (simulated time between its last two frames), rounded;
  /// 0 before two frames of a session arrived.
  int frameRate() const { return frameRate_; }
  /// The model name the current (or last) session's simulator gave in its hello.
  const std::string& modelName() const { return model_; }
  /// The document the current session drives; nullptr when none.
  SceneDocument* drivenDocument() const { return connected_ ? driven_.data() : nullptr; }

  /// Holds the frames (the simulator waits, up to its --viewer-timeout) or lets them pass.
  void setPaused(bool paused);
  /// True while frames are held.
  bool isPaused() const { return gate_.paused(); }
  /// Lets one frame through (pausing first when running).
  void step();
  /// Simulated seconds per wall second shown; 0 takes frames as the simulator sends them.
  void setSpeed(double factor);
  /// The speed factor; 0 for "as sent".
  double speed() const { return gate_.speed(); }
  /// "t = 12.350 s  1.00× real time" for the current session; empty before its first frame.
  QString readoutText() const;

 Q_SIGNALS:
  /// The connection state changed; `text` is for the status bar.
  void statusChanged(const QString& text);
  /// A simulator bound to `document`'s scene; its frames follow.
  void sessionStarted(SceneDocument* document);
  /// The simulator's session ended (bye, death, error) or the pipe was closed.
  void sessionEnded();
  /// A frame at simulated `time` (s) posed `document`; emitted before the frame is answered.
  void frameApplied(SceneDocument* document, double time);
  /// Close Pipe (or the controller's end) removed the channel.
  void closed();
  /// Pause was switched on or off.
  void pausedChanged(bool paused);
  /// The time read-out changed (a frame, a pause, a new session); `text` as readoutText().
  void readoutChanged(const QString& text);

 private:
  void setStatus(const QString& text);
  void serve();

  MainWindow* window_;
  std::unique_ptr<ipc::ViewerLink> link_;
  QTimer timer_;
  QString status_;
  std::vector<std::string> joints_;  // the session's joint order
  std::vector<std::string> probes_;  // the session's probe order
  long frames_ = 0;
  bool connected_ = false;
  double lastTime_ = 0.0;  // s, simulated time of the session's last frame
  long sessionFrames_ = 0;
  int frameRate_ = 0;                   // frames per simulated second
  QPointer<SceneDocument> driven_;      // the document the session bound to
  std::string model_;                   // the session's model name
  QMetaObject::Connection drivenGone_;  // ends the session when that document goes
  FrameGate gate_;
  TimeReadout readout_;
};

}  // namespace bondsim::viewer
