// a URDF pose (origin xyz, rpy) as the scene format's translate and rotate elements
#pragma once

#include <urdf_model/pose.h>

#include "bondsim/scene/element.h"

namespace bondsim::scene::detail {

/// appends to `list` the moving-frame product of `pose`: translate xyz, then rotate about z by
/// yaw, about y by pitch and about x by roll (degrees), leaving out zero parts; returns false
/// when the pose is the identity and nothing was appended
bool appendPose(Element& list, const urdf::Pose& pose);

}  // namespace bondsim::scene::detail
