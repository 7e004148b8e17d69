// File > Start Video / End Video: one video frame per frame the simulator sends
#pragma once

#include <QObject>
#include <QPointer>
#include <QString>
#include <memory>

namespace bondsim::render {
class SceneRecorder;
}

namespace bondsim::viewer {

class PipeController;
class SceneDocument;
class SceneView;

/// What File > Start Video asks for.
struct RecordingRequest {
  QString file;                  ///< the MP4 file to write
  int width = 1280;              ///< px
  int height = 720;              ///< px
  int fps = 20;                  ///< video frames per second (= simulator frames per second)
  QString preset = "ultrafast";  ///< libx264 speed preset
  int crf = 20;                  ///< libx264 constant rate factor, 0-51 (lower is better)
  bool timeStamp = true;         ///< burn the simulated time into each frame
  int traceProbe = -1;           ///< probe index whose path is drawn; -1: no trace
};

/// A recording of one document's scene, fed by the pipe: each frame a simulator sends is rendered
/// offscreen at the chosen size with the live view's camera and appended to a fragmented MP4.
/// A simulator that leaves pauses the recording (the file is flushed and plays every frame so
/// far); End Video, Close Pipe, closing the document or the window finish the file.
class VideoRecording : public QObject {
  Q_OBJECT

 public:
  /// an idle recording listening to `pipe`
  VideoRecording(PipeController* pipe, QObject* parent = nullptr);
  ~VideoRecording() override;

  /// starts recording `document` as `view` shows it; false with the reason in `error`
  bool start(SceneDocument* document, SceneView* view, const RecordingRequest& request,
             QString* error);
  /// finishes the file (End Video); false with the reason in `error`; nothing to do when idle
  bool stop(QString* error = nullptr);
  /// true between start() and stop()
  bool isRecording() const;
  /// true while recording with no simulator connected
  bool isPaused() const { return isRecording() && paused_; }
  /// frames written to the current (or last) file
  long frames() const { return frames_; }
  /// the current (or last) file
  const QString& file() const { return file_; }
  /// the document being recorded; nullptr when idle
  SceneDocument* document() const;
  /// the offscreen recorder (nullptr when idle), e.g. for a screenshot of the recorded state
  render::SceneRecorder* recorder() const { return recorder_.get(); }

 signals:
  /// recording started or stopped
  void recordingChanged(bool recording);
  /// a frame was written; `frames` so far
  void framesChanged(long frames);
  /// paused (simulator gone, file flushed) or resumed
  void pausedChanged(bool paused);
  /// something worth telling the user (status bar): a finished file, an error, a warning
  void message(const QString& text);

 private:
  void onFrame(SceneDocument* document, double time);
  void onSessionStarted(SceneDocument* document);
  void onSessionEnded();
  void fail(const QString& text);

  PipeController* pipe_;
  QPointer<SceneDocument> document_;
  QPointer<SceneView> view_;
  std::unique_ptr<render::SceneRecorder> recorder_;
  QString file_;
  int fps_ = 0;
  long frames_ = 0;
  bool paused_ = true;
  bool rateWarned_ = false;
  double lastTime_ = 0.0;  // s, simulated time of the last recorded frame
};

}  // namespace bondsim::viewer
