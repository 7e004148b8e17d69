#pragma once

#include <string>
#include <vector>

#include "bondsim/ipc/message.h"

namespace bondsim::ipc {

/// What a viewer's scene offers to a simulator: its joint paths and probe names.
struct SceneNames {
  std::vector<std::string> joints;  ///< every joint path of the scene, e.g. "robotino/wheel0"
  std::vector<std::string> probes;  ///< every probe name of the scene
};

/// Checks a hello's names against a scene. Errors (the binding fails): a joint or probe the
/// scene does not have, a joint named twice, a trace colour channel with a bad range (not finite,
/// min > max) or units without a channel. Warnings: a scene joint the hello never drives,
/// a probe asked for twice. ok is true exactly when there are no errors.
BindingReport bindToScene(const Hello& hello, const SceneNames& scene);

/// Shortens a report so that it always encodes: each text cut to kMaxStringBytes (at a UTF-8
/// character boundary), and lists cut, ending with "... and N more errors/warnings", so that the
/// whole message stays well under kMaxMessageBytes. A report that fits is returned unchanged.
BindingReport fitToProtocol(BindingReport report);

}  // namespace bondsim::ipc
