#include "pipe_controller.h"

#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>
#include <thread>

#include "bondsim/ipc/binding.h"
#include "bondsim/ipc/channel_name.h"
#include "bondsim/ipc/viewer_link.h"
#include "live_scene.h"
#include "main_window.h"
#include "scene_document.h"

namespace bondsim::viewer {

PipeController::PipeController(MainWindow* window) : QObject(window), window_(window) {
  timer_.setInterval(16);
  connect(&timer_, &QTimer::timeout, this, &PipeController::serve);
  status_ = tr("Pipe closed");
}

PipeController::~PipeController() {
  close();
}

void PipeController::serve() {
  // back-to-back frames within the budget, the rest of the time for the GUI; a held or not yet
  // due frame stays in the pipe, unanswered
  using Clock = FrameGate::Clock;
  const auto end = Clock::now() + std::chrono::milliseconds(10);
  for (auto now = Clock::now(); link_ && now < end; now = Clock::now()) {
    if (connected_ && !gate_.mayTake(now)) {
      const std::optional<Clock::time_point> due = gate_.nextDue();
      if (!due || *due >= end) return;
      std::this_thread::sleep_until(*due);
      continue;
    }
    if (!link_->poll(std::chrono::ceil<std::chrono::milliseconds>(end - now))) return;
  }
}

void PipeController::setPaused(bool paused) {
  if (gate_.paused() == paused) return;
  gate_.setPaused(paused);
  emit pausedChanged(paused);
  emit readoutChanged(readoutText());
}

void PipeController::step() {
  const bool was = gate_.paused();
  gate_.step();
  if (!was) emit pausedChanged(true);
  emit readoutChanged(readoutText());
}

void PipeController::setSpeed(double factor) {
  gate_.setSpeed(factor);
}

QString PipeController::readoutText() const {
  return QString::fromStdString(readout_.text(gate_.paused()));
}

void PipeController::setStatus(const QString& text) {
  status_ = text;
  emit statusChanged(text);
}

bool PipeController::open(const QString& name, QString* error) {
  close();
  ipc::ViewerHandlers handlers;
  handlers.bind = [this](const ipc::Hello& hello) {
    SceneDocument* doc = window_->activeDocument();
    if (doc == nullptr || doc->liveScene() == nullptr) {
      ipc::BindingReport refused;
      refused.ok = false;
      refused.errors.push_back("the viewer has no 3D scene (open a project and Create 3D Scene)");
      return refused;
    }
    ipc::SceneNames names;
    names.joints = doc->liveScene()->instance().jointPaths();
    for (const auto& p : doc->liveScene()->instance().probes) names.probes.push_back(p.path);
    joints_ = hello.jointNames;
    probes_ = hello.probeNames;
    ipc::BindingReport report = ipc::bindToScene(hello, names);
    if (report.ok) {
      // the trace is coloured by the hello's colour channel, if it names one
      std::optional<render::ColourScale> scale;
      if (!hello.colourName.empty()) {
        scale = render::ColourScale{render::colourTitle(hello.colourName, hello.colourUnits),
                                    hello.colourMin, hello.colourMax};
      }
      doc->liveScene()->setTraceColour(scale);
      doc->liveScene()->setTraceValue(std::nullopt);
      sessionFrames_ = 0;
      frameRate_ = 0;
      driven_ = doc;
      model_ = hello.modelName;
      disconnect(drivenGone_);
      drivenGone_ = connect(doc, &QObject::destroyed, this, [this] {
        if (link_ && connected_) link_->disconnect("the document the simulator drove was closed");
      });
      gate_.restart();
      readout_.restart();
      emit readoutChanged(QString());
      emit sessionStarted(doc);
    }
    return report;
  };
  handlers.onFrame = [this](const ipc::Frame& frame) {
    std::vector<ipc::ProbePoint> reply;
    SceneDocument* doc = driven_.data();
    if (doc == nullptr || doc->liveScene() == nullptr) {
      throw std::runtime_error("the document the simulator drives was closed");
    }
    std::map<std::string, double> values;
    for (size_t i = 0; i < joints_.size() && i < frame.jointValues.size(); ++i) {
      values[joints_[i]] = frame.jointValues[i];
    }
    doc->liveScene()->setTraceValue(
        frame.colour.empty() ? std::nullopt : std::optional<double>(frame.colour.front()));
    doc->applyJointValues(values);  // the view repaints from the event loop
    // the frame rate from the simulated time step
    if (sessionFrames_ > 0 && frame.time > lastTime_) {
      frameRate_ = static_cast<int>(std::lround(1.0 / (frame.time - lastTime_)));
    }
    lastTime_ = frame.time;
    ++sessionFrames_;
    const auto now = FrameGate::Clock::now();
    gate_.taken(frame.time, now);
    readout_.frame(frame.time, now);
    emit readoutChanged(readoutText());
    emit frameApplied(doc, frame.time);  // e.g. a recording renders it before the reply
    const auto& instance = doc->liveScene()->instance();
    const std::vector<ProbeReading> all = doc->probes();
    for (const std::string& p : probes_) {
      const int i = instance.findProbe(p);
      if (i < 0) throw std::runtime_error("the edited scene has no probe '" + p + "'");
      reply.push_back({all[i].world.x, all[i].world.y, all[i].world.z});
    }
    ++frames_;
    return reply;
  };
  handlers.onStateChange = [this](const ipc::ViewerStatus& s) {
    const bool wasConnected = connected_;
    connected_ = s.state == ipc::ViewerState::Connected;
    setStatus(QString::fromStdString(ipc::statusLine(s)));
    if (wasConnected && !connected_) emit sessionEnded();
  };
  try {
    const std::string channel = name.isEmpty() ? ipc::defaultChannelName() : name.toStdString();
    link_ = std::make_unique<ipc::ViewerLink>(channel, handlers);
    frames_ = 0;
    timer_.start();
    setStatus(tr("Pipe '%1' open, waiting for a simulator").arg(QString::fromStdString(channel)));
    return true;
  } catch (const std::exception& e) {
    if (error != nullptr) *error = QString::fromStdString(e.what());
    setStatus(tr("Pipe error: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
}

void PipeController::close() {
  timer_.stop();
  if (!link_) return;
  link_.reset();  // says bye to a connected simulator and removes the queues
  if (connected_) {
    connected_ = false;
    emit sessionEnded();
  }
  setStatus(tr("Pipe closed"));
  emit closed();
}

}  // namespace bondsim::viewer
