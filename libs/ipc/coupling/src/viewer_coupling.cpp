#include "bondsim/coupling/viewer_coupling.h"

#include <array>
#include <span>

#include <algorithm>
#include <chrono>
#include <string>
#include "bondsim/coupling/frame_grid.h"
#include "bondsim/dae/model_dae.h"

#include "bondsim/ipc/channel.h"
#include "bondsim/ipc/channel_error.h"
#include "bondsim/ipc/channel_name.h"
#include "bondsim/ipc/link_error.h"

namespace bondsim::coupling {

namespace {

using Clock = std::chrono::steady_clock;

// waits until a viewer serves `channel`, polling `cancelled`; returns the time left of `timeout`
std::chrono::milliseconds awaitViewer(const std::string& channel, std::chrono::milliseconds timeout,
                                      const std::function<bool()>& cancelled) {
  using std::chrono::milliseconds;
  const auto deadline = Clock::now() + timeout;
  while (true) {
    if (cancelled()) throw ConnectCancelled(channel);
    const auto left = std::chrono::duration_cast<milliseconds>(deadline - Clock::now());
    try {
      // the viewer's queues exist: it serves the channel (the probe sends nothing)
      ipc::Channel::openClient(channel, std::clamp(left, milliseconds(0), milliseconds(200)));
      return std::max(left, milliseconds(1));
    } catch (const ipc::ChannelError&) {
      if (Clock::now() >= deadline) {
        throw ipc::LinkError("no viewer is serving channel '" + channel + "' after " +
                             std::to_string(timeout.count()) + " ms");
      }
    }
  }
}

}  // namespace

ConnectCancelled::ConnectCancelled(const std::string& channel)
    : std::runtime_error("stopped while waiting for a viewer on pipe '" + channel + "'") {}

ViewerCoupling::ViewerCoupling(const bondgraph::Model& model, const dae::CompiledModel& compiled,
                               const CouplingOptions& options)
    : binding_(bindToViewer(model, compiled)),
      channel_(options.channel.empty() ? ipc::defaultChannelName() : options.channel),
      pacing_(options.pacing) {
  ipc::validateFps(pacing_.fps);
  auto timeout = options.connectTimeout;
  if (options.cancelled) timeout = awaitViewer(channel_, timeout, options.cancelled);
  ipc::SimulatorLinkOptions linkOptions;
  linkOptions.viewerTimeout = options.viewerTimeout;
  link_ = std::make_unique<ipc::SimulatorLink>(
      ipc::SimulatorLink::connect(channel_, binding_.hello, timeout, linkOptions));
  if (options.onLost) link_->setLostHandler(options.onLost);
  pacer_ = std::make_unique<ipc::FramePacer>(*link_, pacing_);
}

ViewerCoupling::~ViewerCoupling() {
  if (link_) link_->close();
}

double ViewerCoupling::solverInterval(double h) const {
  return commonGrid(h, pacing_.fps);
}

bool ViewerCoupling::atRow(const dae::OutputRow& row, dae::ModelDae& system) {
  // the row was computed with the reply applied before it
  rowReply_.rowTime = row.time;
  rowReply_.replyTime = appliedReply_;
  rowReply_.delayFrames = delayInFrames(row.time, appliedReply_, pacing_.fps);
  rowReply_.values = held_;
  delays_.add(rowReply_);
  // frame out
  joints_.clear();
  for (std::size_t c : binding_.channels) joints_.push_back(row.channels[c]);
  std::array<double, 1> colour{};
  std::span<const double> colours;
  if (binding_.colourChannel >= 0) {
    colour[0] = row.channels[static_cast<std::size_t>(binding_.colourChannel)];
    colours = colour;
  }
  if (pacer_->atOutput(row.time, joints_, colours) == ipc::PaceAction::Stop) return false;
  // the newest reply (at a frame time, the reply to this frame) into the ipc outputs, once
  const auto& reply = link_->lastReply();
  if (reply && reply->frameTime != appliedReply_) {
    appliedReply_ = reply->frameTime;
    held_.clear();
    for (const ProbeSource& p : binding_.probes) {
      const double v = p.probe < 0         ? reply->frameTime
                       : p.coordinate == 0 ? reply->probes[p.probe].x
                       : p.coordinate == 1 ? reply->probes[p.probe].y
                                           : reply->probes[p.probe].z;
      system.setExternalInput(p.external, v);
      held_.push_back(v);
    }
  }
  return true;
}

ipc::PacingStats ViewerCoupling::finish() {
  if (!finished_) {
    finished_ = true;
    stats_ = pacer_->finish();
    link_->close();
  }
  return stats_;
}

}  // namespace bondsim::coupling
