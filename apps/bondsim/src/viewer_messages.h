#pragma once

#include <QString>
#include <string>

#include "bondsim/coupling/viewer_coupling.h"
#include "bondsim/ipc/link_error.h"

namespace bondsim::modeller {

/// "Connected to viewer 'NAME' at 20 FPS, fast pacing" for the Run panel and the status bar.
QString connectedMessage(const coupling::ViewerCoupling& coupling,
                         const coupling::CouplingOptions& options);

/// Why connecting to the viewer on `channel` failed, in words a user can act on: a timeout
/// (no viewer within `timeout` s) says how to start one; other link errors are quoted.
std::string connectFailure(const ipc::LinkError& error, const std::string& channel, double timeout);

/// The shortest text of `v` that reads back the same, in every locale.
std::string shortNumber(double v);

}  // namespace bondsim::modeller
