// the recording side of the viewer: a scene rendered offscreen at the video's size, with the
// time stamp and probe trace overlays, fed frame by frame into a VideoWriter
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <optional>

#include "bondsim/render/colour_bar.h"
#include "bondsim/render/probe_trace.h"
#include "bondsim/render/rgb_image.h"
#include "bondsim/render/video_writer.h"

class vtkCamera;
class vtkRenderer;

namespace bondsim::scene {
class Kinematics;
struct SceneInstance;
}  // namespace bondsim::scene

namespace bondsim::render {

/// What a recorded frame shows besides the scene; each overlay can be switched off.
struct RecordingOverlays {
  bool timeStamp = true;  ///< "t = 1.25 s" (simulated time) burnt into the top-left corner
  int traceProbe = -1;    ///< index into SceneInstance::probes whose path is drawn; -1: none
  TraceStyle trace;       ///< how the path looks
  /// colours the path by a scalar, with a colour bar at the right edge; nullopt: one colour
  std::optional<ColourScale> colour;
};

/// Image pixels per font pixel of the time stamp for a frame `height` px high (2 at 480 px and
/// below, 3 at 720 px, 4 at 1080 px).
int timeStampScale(int height);

/// Renders its own actors of a scene offscreen at width x height (so the video can have another
/// size than the live view) and records each posed frame; the camera is copied from the live view.
class SceneRecorder {
 public:
  /// actors of `scene` at the pose of `kinematics`, an offscreen window of width x height px
  SceneRecorder(const scene::SceneInstance& scene, const scene::Kinematics& kinematics, int width,
                int height, const RecordingOverlays& overlays = {});
  ~SceneRecorder();
  /// not copyable
  SceneRecorder(const SceneRecorder&) = delete;
  /// not copyable
  SceneRecorder& operator=(const SceneRecorder&) = delete;

  /// the background colour (r, g, b in 0-1)
  void setBackground(const std::array<double, 3>& rgb);
  /// takes position, focal point, view up, view angle and projection from `camera` (e.g. the
  /// live view's) and refits the clipping range to this renderer's actors
  void copyCamera(vtkCamera* camera);
  /// the offscreen renderer holding the actors and camera
  vtkRenderer* renderer() const;
  /// the traced probe's path (empty and hidden when overlays().traceProbe < 0)
  ProbeTrace& trace() { return trace_; }
  /// colours the path by a scalar with a colour bar (nullopt: one colour, no bar), e.g. when a
  /// simulator's hello names a trace colour channel
  void setColourScale(const std::optional<ColourScale>& scale);
  /// the colour bar (hidden without a colour scale)
  const ColourBar& colourBar() const { return bar_; }
  /// the overlays chosen at construction
  const RecordingOverlays& overlays() const { return overlays_; }
  /// frame width, px
  int width() const;
  /// frame height, px
  int height() const;

  /// moves the actors to `kinematics` and appends the traced probe's world position, with
  /// `colour` as its scalar when the path is coloured
  void pose(const scene::Kinematics& kinematics, std::optional<double> colour = std::nullopt);
  /// renders the current pose with the overlays, `time` being the simulated time (s)
  RgbImage render(double time);

  /// opens the video file (see VideoWriter::open) at the recorder's size
  void open(const std::filesystem::path& file, int fps, const VideoSettings& settings = {});
  /// pose(), render() and VideoWriter::addFrame(): one video frame per simulator frame
  void record(const scene::Kinematics& kinematics, double time,
              std::optional<double> colour = std::nullopt);
  /// records a frame rendered elsewhere (e.g. read back from the live view, which must then show
  /// the traced path itself): poses this recorder's own copy (transforms and trace, no render, so
  /// record() can take over at any frame), burns the time stamp into `frame` and encodes it.
  /// Throws std::invalid_argument when `frame` is not width() x height().
  void recordRendered(const scene::Kinematics& kinematics, RgbImage frame, double time,
                      std::optional<double> colour = std::nullopt);
  /// the video writer (frames written, flush, close)
  VideoWriter& video() { return video_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  RecordingOverlays overlays_;
  ProbeTrace trace_;
  ColourBar bar_;
  VideoWriter video_;
};

}  // namespace bondsim::render
