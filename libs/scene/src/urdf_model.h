// a URDF parsed by urdfdom and checked for what the scene format needs (private: urdfdom types)
#pragma once

#include <memory>

#include <urdf_model/model.h>

#include "urdf_source.h"

namespace bondsim::scene::detail {

/// parses `source` with urdfdom and checks its joint graph: one parent per link, every link
/// reachable from the root (no loops), supported joint types, finite numbers. Throws SceneError
/// naming the URDF file, the element's line and its name; urdfdom's own messages are kept
std::shared_ptr<urdf::ModelInterface> parseUrdfModel(const UrdfSource& source);

/// the joints below `link` in document order
std::vector<urdf::JointSharedPtr> childJointsInOrder(const urdf::Link& link,
                                                     const UrdfSource& source);

}  // namespace bondsim::scene::detail
