// the visuals of a URDF link as bodies, assemblies and renders of its frame
#pragma once

#include <urdf_model/model.h>

#include "bondsim/scene/element.h"
#include "urdf_meshes.h"
#include "urdf_source.h"

namespace bondsim::scene::detail {

/// appends one body per visual of `link` to `frame` (box -> cuboid, cylinder -> cylinder,
/// sphere -> sphere, mesh -> part), an assembly holding the visual's origin when it is not the
/// identity, and a render with the material's colour; ids are taken from `nextId` on. Throws
/// SceneError naming the URDF and the link for non-finite or non-positive sizes and colours
void appendVisuals(Element& frame, const urdf::Link& link, const urdf::ModelInterface& model,
                   const UrdfSource& source, UrdfMeshes& meshes, long long& nextId);

}  // namespace bondsim::scene::detail
