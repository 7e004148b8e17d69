#include "transform_math.h"

#include <numbers>

#include "bondsim/scene/values.h"

namespace bondsim::scene::detail {

Eigen::Isometry3d toIsometry(const Transform& t) {
  Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) iso.matrix()(r, c) = t[static_cast<std::size_t>(4 * r + c)];
  }
  return iso;
}

Transform fromIsometry(const Eigen::Isometry3d& iso) {
  Transform t = identityTransform();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) t[static_cast<std::size_t>(4 * r + c)] = iso.matrix()(r, c);
  }
  return t;
}

Eigen::Isometry3d rotationAbout(const Vec3& axis, double angleRad) {
  Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
  const Vec3 u = unitAxis(axis).value_or(Vec3{0, 0, 1});  // the validator refused the rest
  iso.linear() = Eigen::AngleAxisd(angleRad, Eigen::Vector3d(u.x, u.y, u.z)).toRotationMatrix();
  return iso;
}

Transform transformListOf(const Element& list) {
  Eigen::Isometry3d acc = Eigen::Isometry3d::Identity();
  for (const auto& c : list.children) {
    // values were checked by the schema validator before we get here
    if (c->name == "translate") {
      const Vec3 v = parseVec3(c->attributeOr("xyz", "0 0 0")).value_or(Vec3{});
      acc = acc * Eigen::Translation3d(v.x, v.y, v.z);
    } else if (c->name == "rotate") {
      const Vec3 axis = parseVec3(c->attributeOr("axis", "0 0 1")).value_or(Vec3{0, 0, 1});
      const double deg = parseNumber(c->attributeOr("angle", "0")).value_or(0.0);
      acc = acc * rotationAbout(axis, deg * std::numbers::pi / 180.0);
    }
  }
  return fromIsometry(acc);
}

}  // namespace bondsim::scene::detail
