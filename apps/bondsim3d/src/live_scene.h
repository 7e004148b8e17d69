#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bondsim/render/colour_scale.h"
#include "bondsim/scene/geometry_types.h"
#include "bondsim/scene/kinematics.h"
#include "bondsim/scene/scene_instance.h"

namespace bondsim::scene {
class Element;
}

namespace bondsim::viewer {

/// the world position of one probe
struct ProbeReading {
  std::string path;   ///< probe path, e.g. "Robotino/center"
  scene::Vec3 world;  ///< world coordinates, m
};

/// a resolved scene (libs/scene) with its kinematics: what the 3D view and the headless modes
/// draw and query; no Qt, no VTK
class LiveScene {
 public:
  /// loads a project or model file through scene::loadScene; throws scene::SceneError
  static std::unique_ptr<LiveScene> fromFile(const std::filesystem::path& file);
  /// loads an edited tree as if it were saved at `nominalFile` (references resolve from its model
  /// root; an empty name means the system temp folder); errors name `nominalFile`
  static std::unique_ptr<LiveScene> fromTree(const scene::Element& root,
                                             const std::filesystem::path& nominalFile);

  /// the resolved instance tree
  const scene::SceneInstance& instance() const { return *instance_; }
  /// the forward kinematics at the current joint values
  const scene::Kinematics& kinematics() const { return *kinematics_; }
  /// sets joints by path (rad or m) and updates the transforms; throws scene::SceneError at an
  /// unknown path, before anything is set
  void applyJointValues(const std::map<std::string, double>& values);
  /// sets joint `index` (rad or m) and updates the transforms
  void setJointValue(std::size_t index, double value);
  /// the drive type of joint `index`
  scene::DriveType jointDrive(std::size_t index) const;
  /// every probe's world position, in SceneInstance::probes order
  std::vector<ProbeReading> probes() const;

  /// what colours the probe trace: the scale of the simulator session driving this scene (its
  /// hello's colour channel), nullopt for one flat colour
  void setTraceColour(const std::optional<render::ColourScale>& scale) { traceColour_ = scale; }
  /// the trace colour scale, nullopt for none
  const std::optional<render::ColourScale>& traceColour() const { return traceColour_; }
  /// the scalar of the current pose (the last frame's colour value), nullopt for none
  void setTraceValue(std::optional<double> value) { traceValue_ = value; }
  /// the scalar of the current pose, in the scale's units
  std::optional<double> traceValue() const { return traceValue_; }

 private:
  LiveScene() = default;
  std::unique_ptr<scene::SceneInstance> instance_;
  std::unique_ptr<scene::Kinematics> kinematics_;
  std::vector<int> jointFrames_;  // joint index -> frame index
  std::optional<render::ColourScale> traceColour_;
  std::optional<double> traceValue_;
  void finish();
};

/// the probe readings as JSON: {"probes": [{"path": "...", "world": [x, y, z]}, ...]} with
/// 17 significant digits, independent of the locale
std::string probesJson(const std::vector<ProbeReading>& probes);

}  // namespace bondsim::viewer
