// a camera that keeps a moving point centred at a set distance and elevation, with damped motion
#pragma once

#include <array>

class vtkCamera;

namespace bondsim::render {

/// Where a follow camera stands relative to its target, and how quickly it catches up.
struct FollowSettings {
  double distance = 1.0;    ///< m from the target to the camera (> 0)
  double elevation = 35.0;  ///< degrees above the target's horizontal plane, -89 to 89
  double azimuth = -60.0;   ///< degrees about world z from +x to where the camera stands
  /// fraction of the remaining gap between the aim and the target closed per frame, in (0, 1]
  /// (exponential smoothing; 1 = rigidly attached). Per frame, not per wall-clock second, so a
  /// run looks the same however fast it is drawn.
  double smoothing = 0.2;
};

/// Keeps a target centred: the focal point moves a fixed fraction of the way to the target at
/// every step() (one step per frame), and the camera stands at distance, elevation and azimuth
/// from the focal point with world z up. Deterministic: the same targets give the same cameras.
class FollowCamera {
 public:
  /// a camera that has not yet seen its target
  explicit FollowCamera(const FollowSettings& settings = {});

  /// the settings (distance, elevation, azimuth, smoothing)
  const FollowSettings& settings() const { return settings_; }
  /// new settings; the focal point stays where it is
  void setSettings(const FollowSettings& settings);
  /// jumps to `target` (world, m): the focal point is the target itself
  void reset(const std::array<double, 3>& target);
  /// one frame: the focal point moves `smoothing` of the way to `target` (world, m); the first
  /// step after construction or forget() jumps there, like reset()
  void step(const std::array<double, 3>& target);
  /// forgets the target; the next step() jumps
  void forget() { started_ = false; }
  /// true once a target was seen
  bool started() const { return started_; }
  /// the point the camera looks at (world, m)
  const std::array<double, 3>& focalPoint() const { return focal_; }
  /// where the camera stands (world, m)
  std::array<double, 3> position() const;
  /// sets `camera`'s focal point, position and view up (+z); the view angle is left alone
  void apply(vtkCamera* camera) const;

 private:
  FollowSettings settings_;
  std::array<double, 3> focal_{0.0, 0.0, 0.0};
  bool started_ = false;
};

}  // namespace bondsim::render
