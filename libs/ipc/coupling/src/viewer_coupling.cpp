#include "bondsim/coupling/viewer_coupling.h"

#include "bondsim/coupling/frame_grid.h"
#include "bondsim/dae/model_dae.h"
#include "bondsim/ipc/channel_name.h"

namespace bondsim::coupling {

ViewerCoupling::ViewerCoupling(const bondgraph::Model& model, const dae::CompiledModel& compiled,
                               const CouplingOptions& options)
    : binding_(bindToViewer(model, compiled)),
      channel_(options.channel.empty() ? ipc::defaultChannelName() : options.channel),
      pacing_(options.pacing) {
  ipc::validateFps(pacing_.fps);
  link_ = std::make_unique<ipc::SimulatorLink>(
      ipc::SimulatorLink::connect(channel_, binding_.hello, options.connectTimeout));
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
  // frame out
  joints_.clear();
  for (std::size_t c : binding_.channels) joints_.push_back(row.channels[c]);
  if (pacer_->atOutput(row.time, joints_) == ipc::PaceAction::Stop) return false;
  // the newest reply into the ipc outputs, once per reply
  const auto& reply = link_->lastReply();
  if (reply && reply->frameTime != appliedReply_) {
    appliedReply_ = reply->frameTime;
    for (const ProbeSource& p : binding_.probes) {
      const double v = p.probe < 0         ? reply->frameTime
                       : p.coordinate == 0 ? reply->probes[p.probe].x
                       : p.coordinate == 1 ? reply->probes[p.probe].y
                                           : reply->probes[p.probe].z;
      system.setExternalInput(p.external, v);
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
