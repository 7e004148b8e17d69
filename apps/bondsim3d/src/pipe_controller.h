#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <memory>
#include <string>
#include <vector>

namespace bondsim::ipc {
class ViewerLink;
}

namespace bondsim::viewer {

class MainWindow;
class SceneDocument;

/// The viewer's end of the pipe in the GUI: Open Pipe creates the channel, a
/// timer polls it from the event loop, each frame moves the active document's
/// scene and is answered with its probes; Close Pipe ends it.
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

 signals:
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

 private:
  void setStatus(const QString& text);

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
  int frameRate_ = 0;  // frames per simulated second
};

}  // namespace bondsim::viewer
