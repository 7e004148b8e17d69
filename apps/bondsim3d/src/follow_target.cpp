#include "follow_target.h"

#include <stdexcept>

#include "bondsim/scene/geometry_types.h"
#include "live_scene.h"

namespace bondsim::viewer {

std::vector<std::string> followTargetNames(const LiveScene& scene) {
  std::vector<std::string> names;
  for (const auto& p : scene.instance().probes) names.push_back(p.path);
  for (const auto& f : scene.instance().frames) names.push_back(f.path);
  return names;
}

FollowTarget findFollowTarget(const LiveScene& scene, const std::string& path) {
  FollowTarget target;
  target.path = path;
  target.probe = scene.instance().findProbe(path);
  if (target.probe < 0) target.frame = scene.instance().findFrame(path);
  if (target.probe >= 0 || target.frame >= 0) return target;
  const std::vector<std::string> names = followTargetNames(scene);
  std::string some;
  constexpr std::size_t kShown = 6;
  for (std::size_t i = 0; i < names.size() && i < kShown; ++i) {
    some += (i == 0 ? "'" : ", '") + names[i] + "'";
  }
  if (names.size() > kShown) some += ", ...";
  throw std::runtime_error(scene.instance().sourceFile + " has no probe or element '" + path +
                           "' (try " + (some.empty() ? std::string("none") : some) + ")");
}

std::array<double, 3> followPoint(const LiveScene& scene, const FollowTarget& target) {
  scene::Vec3 p;
  if (target.probe >= 0) {
    p = scene.kinematics().probeWorld(static_cast<std::size_t>(target.probe));
  } else {
    p = scene::translationOf(scene.kinematics().frameWorld(static_cast<std::size_t>(target.frame)));
  }
  return {p.x, p.y, p.z};
}

}  // namespace bondsim::viewer
