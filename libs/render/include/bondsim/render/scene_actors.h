// the VTK actors of a resolved scene: one per render element, moved by transforms only
#pragma once

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkActor;
class vtkMatrix4x4;
class vtkRenderer;

namespace bondsim::scene {
class Kinematics;
struct SceneInstance;
}  // namespace bondsim::scene

namespace bondsim::render {

/// one visible object, made from one `render` element (scene::VisualNode)
struct SceneActor {
  std::string label;                ///< the visual's label, e.g. "Robotino/Phi/chassis"
  int frame = -1;                   ///< index of the frame it moves with
  vtkSmartPointer<vtkActor> actor;  ///< the VTK actor, shared with the renderer
  vtkSmartPointer<vtkMatrix4x4>
      placement;            ///< the actor's user matrix: the frame's world transform
  std::string geometryKey;  ///< what its geometry is made of (bodies, sizes, offsets); equal
                            ///< keys make equal geometry
};

/// the actors of a scene: geometry is built once from scene::bodyMesh (assembly offsets baked
/// in, since they are fixed in the frame); joint motion only rewrites each actor's user matrix
class SceneActors {
 public:
  /// one actor per visual of `scene`, placed at the frames' initial transforms from `kinematics`
  SceneActors(const scene::SceneInstance& scene, const scene::Kinematics& kinematics);
  /// the actors of an edited `scene`, taking the geometry of `previous` (the actors of the scene
  /// before the edit) for every visual whose geometry key is unchanged: only changed geometry is
  /// built again (colour and opacity are always taken from `scene`). An STL file changed on disk
  /// under an unchanged name is not read again: build without `previous` for that
  SceneActors(const scene::SceneInstance& scene, const scene::Kinematics& kinematics,
              const SceneActors& previous);
  ~SceneActors();
  /// not copyable (actors are shared with renderers)
  SceneActors(const SceneActors&) = delete;
  /// not copyable
  SceneActors& operator=(const SceneActors&) = delete;

  /// the actors, in the order of SceneInstance::visuals
  const std::vector<SceneActor>& actors() const { return actors_; }
  /// adds every actor to `renderer`
  void addTo(vtkRenderer* renderer) const;
  /// copies the current frame world transforms of `kinematics` into the actors' user matrices;
  /// no geometry is rebuilt
  void updateTransforms(const scene::Kinematics& kinematics);
  /// how many times geometry was built (one per visual at construction, less those taken from
  /// a previous set; never again)
  int geometryBuilds() const { return geometryBuilds_; }

 private:
  void build(const scene::SceneInstance& scene, const scene::Kinematics& kinematics,
             const SceneActors* previous);
  std::vector<SceneActor> actors_;
  int geometryBuilds_ = 0;
};

}  // namespace bondsim::render
