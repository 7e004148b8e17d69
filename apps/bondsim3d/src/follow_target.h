// what a follow camera follows: a probe or a frame (model instance or joint) of a scene, by path
#pragma once

#include <array>
#include <string>
#include <vector>

namespace bondsim::viewer {

class LiveScene;

/// A followed element: a probe (its world position) or a frame (its world origin).
struct FollowTarget {
  std::string path;  ///< as the scene tree names it, e.g. "Robotino/center" or "Robotino/Axle1"
  int probe = -1;    ///< index into SceneInstance::probes, or -1
  int frame = -1;    ///< index into SceneInstance::frames when it is no probe, or -1
};

/// Every path a follow camera can follow: the probes, then the frames, in scene order.
std::vector<std::string> followTargetNames(const LiveScene& scene);

/// Resolves `path`, a probe path first, then a frame path. Throws std::runtime_error when the
/// scene has neither, naming the path and up to six valid ones, e.g. "<file> has no probe or
/// element 'Robotino/centre' (try 'Robotino/center', 'Ground', 'Robotino', ...)".
FollowTarget findFollowTarget(const LiveScene& scene, const std::string& path);

/// The target's world position at the scene's current pose (m).
std::array<double, 3> followPoint(const LiveScene& scene, const FollowTarget& target);

}  // namespace bondsim::viewer
