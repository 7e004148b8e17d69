// the URDF link tree as nested scene joints, with a probe per link (private: urdfdom types)
#pragma once

#include <urdf_model/model.h>

#include "bondsim/scene/element.h"
#include "urdf_meshes.h"
#include "urdf_source.h"

namespace bondsim::scene::detail {

/// how many of each kind the tree holds
struct UrdfTreeCounts {
  int movingJoints = 0;  ///< revolute, continuous, prismatic
  int fixedJoints = 0;   ///< fixed
  int links = 0;         ///< links, one probe each
};

/// the robot root `<robot id name>` of a checked `model` (parseUrdfModel): the root link's
/// content at the top, each joint nested in its parent link's frame with its origin as `pre` and
/// its axis as `drive`, limits and dynamics as attributes; throws SceneError naming the URDF
/// element for names the scene format cannot hold or a tree too deep for it
std::unique_ptr<Element> buildRobotTree(const urdf::ModelInterface& model, const UrdfSource& source,
                                        UrdfMeshes& meshes, const std::string& name, long long id,
                                        UrdfTreeCounts& counts);

}  // namespace bondsim::scene::detail
