#include "urdf_pose.h"

#include <numbers>

#include "bondsim/scene/values.h"

namespace bondsim::scene::detail {

bool appendPose(Element& list, const urdf::Pose& pose) {
  const std::size_t before = list.children.size();
  const urdf::Vector3& p = pose.position;
  if (p.x != 0 || p.y != 0 || p.z != 0) {
    list.appendChild("translate").setAttribute("xyz", formatVec3({p.x, p.y, p.z}));
  }
  // URDF's rpy is the fixed-axis rotation x (roll), y (pitch), z (yaw): as a moving-frame
  // product, Rz(yaw) · Ry(pitch) · Rx(roll)
  double roll = 0, pitch = 0, yaw = 0;
  pose.rotation.getRPY(roll, pitch, yaw);
  const struct {
    const char* axis;
    double angle;
  } rotations[] = {{"0 0 1", yaw}, {"0 1 0", pitch}, {"1 0 0", roll}};
  for (const auto& r : rotations) {
    if (r.angle == 0) continue;
    Element& rotate = list.appendChild("rotate");
    rotate.setAttribute("axis", r.axis);
    rotate.setAttribute("angle", formatNumber(r.angle * (180.0 / std::numbers::pi)));
  }
  return list.children.size() != before;
}

}  // namespace bondsim::scene::detail
