#include "video_recording.h"

#include <vtkRenderer.h>

#include <QDir>
#include <cmath>
#include <utility>

#include "bondsim/render/scene_recorder.h"
#include "bondsim/ui/vtk_widget.h"
#include "live_scene.h"
#include "pipe_controller.h"
#include "scene_document.h"
#include "scene_view.h"

namespace bondsim::viewer {

VideoRecording::VideoRecording(PipeController* pipe, QObject* parent)
    : QObject(parent), pipe_(pipe) {
  connect(pipe_, &PipeController::frameApplied, this, &VideoRecording::onFrame);
  connect(pipe_, &PipeController::sessionStarted, this, &VideoRecording::onSessionStarted);
  connect(pipe_, &PipeController::sessionEnded, this, &VideoRecording::onSessionEnded);
  connect(pipe_, &PipeController::closed, this, [this] { stop(); });
}

VideoRecording::~VideoRecording() {
  stop();
}

SceneDocument* VideoRecording::document() const {
  return document_.data();
}

bool VideoRecording::isRecording() const {
  return recorder_ != nullptr;
}

bool VideoRecording::matchesLiveView(const RecordingRequest& request, const SceneView& view) {
  // the probe whose path the view draws; -1 when it draws none
  const int shown = view.trace().isVisible() ? view.traceProbe() : -1;
  const int wanted = request.traceProbe >= 0 ? request.traceProbe : -1;
  return view.isVisible() && view.pixelSize() == QSize(request.width, request.height) &&
         shown == wanted;
}

bool VideoRecording::start(SceneDocument* document, SceneView* view,
                           const RecordingRequest& request, QString* error) {
  auto refuse = [error](const QString& text) {
    if (error != nullptr) *error = text;
    return false;
  };
  if (isRecording()) return refuse(tr("a video is already being recorded to %1").arg(file_));
  if (document == nullptr || document->liveScene() == nullptr || view == nullptr) {
    return refuse(tr("there is no 3D scene to record (open a project and Create 3D Scene)"));
  }
  if (request.file.isEmpty()) return refuse(tr("no video file was given"));
  try {
    const LiveScene& live = *document->liveScene();
    render::RecordingOverlays overlays;
    overlays.timeStamp = request.timeStamp;
    overlays.traceProbe = request.traceProbe;
    overlays.colour = live.traceColour();  // the driving session's trace colour channel
    auto recorder = std::make_unique<render::SceneRecorder>(
        live.instance(), live.kinematics(), request.width, request.height, overlays);
    recorder->setBackground({kBackground[0], kBackground[1], kBackground[2]});
    // a trace that follows the view's probe starts with the path the view has drawn so far
    if (request.traceProbe >= 0 && request.traceProbe == view->traceProbe()) {
      recorder->trace().setPoints(view->trace().points(), view->trace().values());
    }
    render::VideoSettings settings;
    settings.preset = request.preset.toStdString();
    settings.crf = request.crf;
    settings.fragmented = true;   // playable at every pause, and after a crash
    settings.zeroLatency = true;  // so a pause puts every frame so far into the file
    recorder->open(QDir::cleanPath(request.file).toStdString(), request.fps, settings);
    recorder_ = std::move(recorder);
  } catch (const std::exception& e) {
    return refuse(QString::fromStdString(e.what()));
  }
  document_ = document;
  view_ = view;
  file_ = request.file;
  fps_ = request.fps;
  request_ = request;
  source_ =
      matchesLiveView(request, *view) ? RecordingSource::LiveView : RecordingSource::Offscreen;
  frames_ = 0;
  liveFrames_ = 0;
  rateWarned_ = false;
  paused_ = !pipe_->isConnected();
  // a rebuilt scene has other actors: the recording ends with the scene it was started on
  connect(document, &SceneDocument::sceneRebuilt, this, [this] {
    stop();
    emit message(tr("the 3D scene was rebuilt: recording ended"));
  });
  connect(document, &SceneDocument::sceneRefreshed, this, [this] {
    stop();
    emit message(tr("the 3D scene was edited: recording ended"));
  });
  connect(document, &QObject::destroyed, this, [this] { stop(); });
  emit recordingChanged(true);
  emit framesChanged(0);
  return true;
}

bool VideoRecording::stop(QString* error) {
  if (!recorder_) return true;
  if (document_ != nullptr) disconnect(document_, nullptr, this, nullptr);
  std::unique_ptr<render::SceneRecorder> recorder = std::move(recorder_);
  bool ok = true;
  try {
    recorder->video().close();
  } catch (const std::exception& e) {
    ok = false;
    if (error != nullptr) *error = QString::fromStdString(e.what());
    emit message(QString::fromStdString(e.what()));
  }
  recorder.reset();
  document_ = nullptr;
  view_ = nullptr;
  paused_ = true;
  if (ok) emit message(tr("Video %1 written: %2 frames").arg(file_).arg(frames_));
  emit recordingChanged(false);
  return ok;
}

void VideoRecording::fail(const QString& text) {
  QString closing;
  stop(&closing);
  emit message(tr("Recording stopped: %1").arg(text));
}

void VideoRecording::onSessionStarted(SceneDocument* document) {
  if (!recorder_ || document != document_) return;
  recorder_->trace().clear();  // a new run draws a new path, coloured as its hello says
  if (document->liveScene() != nullptr) {
    recorder_->setColourScale(document->liveScene()->traceColour());
  }
  lastTime_ = 0.0;
  if (paused_) {
    paused_ = false;
    emit pausedChanged(false);
  }
}

void VideoRecording::onSessionEnded() {
  if (!recorder_ || paused_) return;
  paused_ = true;
  try {
    recorder_->video().flush();  // the file plays every frame received so far
  } catch (const std::exception& e) {
    fail(QString::fromStdString(e.what()));
    return;
  }
  emit pausedChanged(true);
}

void VideoRecording::onFrame(SceneDocument* document, double time) {
  if (!recorder_ || document != document_ || document->liveScene() == nullptr) return;
  if (paused_) {
    paused_ = false;
    emit pausedChanged(false);
  }
  try {
    if (source_ == RecordingSource::LiveView && !liveViewStillMatches()) {
      source_ = RecordingSource::Offscreen;
      emit message(
          tr("The view no longer matches the video (size or trace changed): the rest "
             "of the recording is rendered offscreen"));
    }
    if (source_ != RecordingSource::LiveView || !recordLiveFrame(document, time)) {
      if (view_ != nullptr) {
        recorder_->copyCamera(view_->vtkWidget()->renderer()->GetActiveCamera());
      }
      recorder_->record(document->liveScene()->kinematics(), time,
                        document->liveScene()->traceValue());
    }
  } catch (const std::exception& e) {
    fail(QString::fromStdString(e.what()));
    return;
  }
  // video time is frames / fps: say so when the simulator's step does not match
  if (frames_ > 0 && !rateWarned_ && time > lastTime_) {
    const double rate = 1.0 / (time - lastTime_);
    if (std::abs(rate - fps_) > 0.01 * fps_) {
      rateWarned_ = true;
      emit message(tr("The simulator sends %1 frames per simulated second, the video plays %2: "
                      "video time is not simulated time")
                       .arg(rate, 0, 'f', 1)
                       .arg(fps_));
    }
  }
  lastTime_ = time;
  ++frames_;
  emit framesChanged(frames_);
}

bool VideoRecording::liveViewStillMatches() const {
  return view_ != nullptr && matchesLiveView(request_, *view_);
}

bool VideoRecording::recordLiveFrame(SceneDocument* document, double time) {
  // the posed view rendered at once, its framebuffer read back by the tap
  ui::VtkWidget* vtk = view_->vtkWidget();
  liveFrame_.reset();
  vtk->armFrameTap([this](render::RgbImage& frame) { liveFrame_ = std::move(frame); });
  vtk->renderNow();
  vtk->disarmFrameTap();
  if (!liveFrame_ || liveFrame_->width() != recorder_->width() ||
      liveFrame_->height() != recorder_->height()) {
    return false;  // no paint happened (or another size): this frame is rendered offscreen
  }
  recorder_->recordRendered(document->liveScene()->kinematics(), std::move(*liveFrame_), time,
                            document->liveScene()->traceValue());
  liveFrame_.reset();
  ++liveFrames_;
  return true;
}

}  // namespace bondsim::viewer
