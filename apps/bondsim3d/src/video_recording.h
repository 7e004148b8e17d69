// File > Start Video / End Video: one video frame per frame the simulator sends
#pragma once

#include <QObject>
#include <QPointer>
#include <QSize>
#include <QString>
#include <memory>
#include <optional>

#include "bondsim/render/rgb_image.h"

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

/// How a recording gets its pictures.
enum class RecordingSource {
  LiveView,   ///< the live view's own rendered frame, read back after a synchronous repaint
  Offscreen,  ///< a copy of the scene rendered offscreen at the video size with the view's camera
};

/// A recording of one document's scene, fed by the pipe: each frame a simulator sends is appended
/// to a fragmented MP4. When the video has the live view's size in device pixels and the trace
/// overlay shows what the view shows (no trace and the view's hidden, or both the same probe), the
/// frame is the live view's own picture; otherwise it is rendered offscreen at the chosen size with
/// the live view's camera. A view that stops matching (resized, trace switched) makes the rest of
/// the recording offscreen (see docs/video.md).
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
  /// of frames(), those that are the live view's own frames (the rest were rendered offscreen)
  long liveFrames() const { return liveFrames_; }
  /// the current (or last) file
  const QString& file() const { return file_; }
  /// the document being recorded; nullptr when idle
  SceneDocument* document() const;
  /// where the next frame comes from (the last recording's source when idle)
  RecordingSource source() const { return source_; }
  /// true when `request` for `view` can be recorded from the view's own frames
  static bool matchesLiveView(const RecordingRequest& request, const SceneView& view);
  /// the offscreen recorder (nullptr when idle), e.g. for a screenshot of the recorded state
  render::SceneRecorder* recorder() const { return recorder_.get(); }

 Q_SIGNALS:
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
  bool liveViewStillMatches() const;
  bool recordLiveFrame(SceneDocument* document, double time);

  PipeController* pipe_;
  QPointer<SceneDocument> document_;
  QPointer<SceneView> view_;
  std::unique_ptr<render::SceneRecorder> recorder_;
  QString file_;
  int fps_ = 0;
  RecordingSource source_ = RecordingSource::Offscreen;
  RecordingRequest request_;                   // what Start Video asked for
  std::optional<render::RgbImage> liveFrame_;  // what the view's frame tap handed over
  long frames_ = 0;
  long liveFrames_ = 0;
  bool paused_ = true;
  bool rateWarned_ = false;
  double lastTime_ = 0.0;  // s, simulated time of the last recorded frame
};

}  // namespace bondsim::viewer
