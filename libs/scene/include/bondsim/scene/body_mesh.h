// triangles of any body in its own coordinates (m), so renderers need no shape conventions
#pragma once

#include "bondsim/scene/scene_instance.h"
#include "bondsim/scene/stl_mesh.h"

namespace bondsim::scene {

/// the triangles of `body` in body coordinates, in metres: a part's STL scaled by `scale`
/// (empty when its mesh was not loaded), or the tessellated primitive with the axis and centre
/// conventions of docs/formats/scene.md; `resolution` facets around every circle
Mesh bodyMesh(const BodyNode& body);

/// The most triangles one primitive (cuboid, cylinder, cone, sphere, revolution) may tessellate
/// into; docs/formats/scene.md (Limits) gives the count of each kind [triangles].
inline constexpr long long kMaxPrimitiveTriangles = 1000000;

/// The most triangles one scene's renders may draw in all, parts' STL triangles included
/// [triangles].
inline constexpr long long kMaxSceneTriangles = 4000000;

/// The triangles bodyMesh(body) makes, counted without making them (degenerate ones on the
/// axis included, so at least as many as it returns); a part's loaded STL, else 0.
long long bodyTriangleCount(const BodyNode& body);

}  // namespace bondsim::scene
