#include "serve_session.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <chrono>
#include <csignal>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

#include "bondsim/ipc/binding.h"
#include "bondsim/ipc/channel_name.h"
#include "bondsim/ipc/viewer_link.h"
#include "bondsim/render/camera_view.h"
#include "bondsim/render/scene_recorder.h"
#include "camera_rig.h"
#include "live_scene.h"
#include "scene_view.h"

namespace bondsim::viewer {

namespace {

// set by SIGINT/SIGTERM: finish the video and leave
volatile std::sig_atomic_t stopRequested = 0;
void requestStop(int) {
  stopRequested = 1;
}

// the scene's names for binding: every joint path and probe path
ipc::SceneNames sceneNames(const LiveScene& live) {
  ipc::SceneNames names;
  names.joints = live.instance().jointPaths();
  for (const auto& p : live.instance().probes) names.probes.push_back(p.path);
  return names;
}

}  // namespace

int runServe(const CommandLine& options) {
  try {
    if (options.files.size() != 1) {
      std::cerr << "bondsim3d: --serve needs exactly one project or model file\n";
      return 2;
    }
    std::unique_ptr<LiveScene> live = LiveScene::fromFile(options.files.front());
    live->applyJointValues(options.jointValues);
    // the overlays of File > Start Video, chosen on the command line
    render::RecordingOverlays overlays;
    overlays.timeStamp = options.timeStamp;
    if (!options.trace.empty()) {
      overlays.traceProbe = live->instance().findProbe(options.trace);
      if (overlays.traceProbe < 0) {
        std::cerr << "bondsim3d: --trace: " << options.files.front() << " has no probe '"
                  << options.trace << "'\n";
        return 1;
      }
    }
    render::SceneRecorder recorder(live->instance(), live->kinematics(), options.width,
                                   options.height, overlays);
    recorder.setBackground({kBackground[0], kBackground[1], kBackground[2]});
    CameraRig rig(options, *live);
    rig.start(recorder.renderer(), *live);
    // the first render builds every pipeline and shader: do it before a simulator waits on it
    (void)recorder.render(0.0);

    render::VideoWriter& video = recorder.video();
    if (!options.record.empty()) recorder.open(options.record, static_cast<int>(options.fps));
    const ipc::SceneNames names = sceneNames(*live);
    std::vector<std::string> joints;  // the current session's joint order
    std::vector<int> probes;          // the current session's probe indices
    int ended = 0;
    long frames = 0;

    ipc::ViewerHandlers handlers;
    handlers.bind = [&](const ipc::Hello& hello) {
      const ipc::BindingReport report = ipc::bindToScene(hello, names);
      joints = hello.jointNames;
      probes.clear();
      for (const auto& p : hello.probeNames) probes.push_back(live->instance().findProbe(p));
      if (report.ok) {
        recorder.trace().clear();  // a new run draws a new path, coloured as its hello says
        std::optional<render::ColourScale> scale;
        if (!hello.colourName.empty()) {
          scale = render::ColourScale{render::colourTitle(hello.colourName, hello.colourUnits),
                                      hello.colourMin, hello.colourMax};
        }
        recorder.setColourScale(scale);
      }
      return report;
    };
    handlers.onFrame = [&](const ipc::Frame& frame) {
      std::map<std::string, double> values;
      for (size_t i = 0; i < joints.size() && i < frame.jointValues.size(); ++i) {
        values[joints[i]] = frame.jointValues[i];
      }
      live->applyJointValues(values);
      const std::optional<double> colour =
          frame.colour.empty() ? std::nullopt : std::optional<double>(frame.colour.front());
      recorder.pose(live->kinematics(), colour);
      rig.frame(recorder.renderer(), *live, recorder.trace().points());
      render::RgbImage image = recorder.render(frame.time);  // every frame is rendered
      if (video.isOpen()) video.addFrame(std::move(image));
      ++frames;
      const std::vector<ProbeReading> all = live->probes();
      std::vector<ipc::ProbePoint> reply;
      for (int p : probes) reply.push_back({all[p].world.x, all[p].world.y, all[p].world.z});
      return reply;
    };
    handlers.onStateChange = [&](const ipc::ViewerStatus& status) {
      std::cerr << "bondsim3d: " << ipc::statusLine(status) << "\n";
      if (status.state != ipc::ViewerState::Connected) ++ended;
    };

    const std::string channel =
        options.channel.empty() ? ipc::defaultChannelName() : options.channel;
    ipc::ViewerLink link(channel, handlers);
    std::signal(SIGINT, requestStop);
    std::signal(SIGTERM, requestStop);
    std::cerr << "bondsim3d: serving " << options.files.front() << " on pipe '" << channel << "'\n";
    while (!stopRequested && (options.sessions == 0 || ended < options.sessions)) {
      link.poll(std::chrono::milliseconds(100));
    }
    if (video.isOpen()) {
      video.close();
      std::cerr << "bondsim3d: wrote " << options.record << " (" << video.framesWritten()
                << " frames)\n";
    }
    std::cerr << "bondsim3d: served " << frames << " frames\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "bondsim3d: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace bondsim::viewer
