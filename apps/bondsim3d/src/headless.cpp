#include "headless.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <QImage>
#include <QTabWidget>
#include <QTest>
#include <iostream>

#include "bondsim/render/offscreen_renderer.h"
#include "bondsim/render/scene_actors.h"
#include "camera_rig.h"
#include "live_scene.h"
#include "main_window.h"
#include "sample_scene.h"
#include "scene_view.h"

namespace bondsim::viewer {

namespace {

// the first file of the command line, or the built-in sample
std::unique_ptr<LiveScene> loadFirst(const CommandLine& options) {
  if (!options.files.empty()) return LiveScene::fromFile(options.files.front());
  const scene::Document sample = loadSampleScene();
  return LiveScene::fromTree(*sample.root, "sample_scene.xml");
}

}  // namespace

bool isHeadless(const CommandLine& options) {
  return !options.screenshot.empty() || options.printProbes;
}

int runHeadless(const CommandLine& options) {
  try {
    const std::unique_ptr<LiveScene> live = loadFirst(options);
    live->applyJointValues(options.jointValues);
    if (!options.screenshot.empty()) {
      render::SceneActors actors(live->instance(), live->kinematics());
      render::OffscreenRenderer off(options.width, options.height);
      off.renderer()->SetBackground(kBackground[0], kBackground[1], kBackground[2]);
      actors.addTo(off.renderer());
      CameraRig(options, *live).start(off.renderer(), *live);
      render::writePng(off.render(), options.screenshot);
      // the JSON owns stdout when both are asked for
      (options.printProbes ? std::cerr : std::cout)
          << "wrote " << options.screenshot << " (" << options.width << "x" << options.height
          << ", " << actors.actors().size() << " objects)\n";
    }
    if (options.printProbes) std::cout << probesJson(live->probes()) << std::flush;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "bondsim3d: " << e.what() << "\n";
    return 1;
  }
}

int runWindowScreenshot(const CommandLine& options) {
  MainWindow window;
  window.resize(options.width, options.height);
  if (options.files.empty()) window.openSample();
  for (const std::string& f : options.files) {
    QString error;
    if (!window.openFile(QString::fromStdString(f), &error)) {
      std::cerr << "bondsim3d: " << error.toStdString() << "\n";
      return 1;
    }
  }
  try {
    if (SceneDocument* doc = window.activeDocument()) doc->applyJointValues(options.jointValues);
  } catch (const std::exception& e) {
    std::cerr << "bondsim3d: " << e.what() << "\n";
    return 1;
  }
  if (options.showXml) window.leftTabs()->setCurrentIndex(1);
  if (window.documentCount() > 1) window.tileDocuments();
  window.show();
  if (!QTest::qWaitForWindowExposed(&window)) {
    std::cerr << "bondsim3d: the window was never shown (is there an X display?)\n";
    return 1;
  }
  // fit every view to its final size
  const std::string follow = "follow:";
  for (int i = 0; i < window.documentCount(); ++i) {
    window.activateDocument(i);
    if (options.camera == "fit") {
      window.activeView()->fitToTrace();
    } else if (options.camera.rfind(follow, 0) == 0) {
      render::FollowSettings settings;
      settings.distance = options.followDistance;
      settings.elevation = options.followElevation;
      window.activeView()->setFollowSettings(settings);
      QString error;
      if (!window.followPath(QString::fromStdString(options.camera.substr(follow.size())),
                             &error)) {
        std::cerr << "bondsim3d: --camera " << options.camera << ": " << error.toStdString()
                  << "\n";
        return 1;
      }
    } else {
      window.activeView()->setCameraView(*render::parseCameraView(options.camera), options.zoom);
    }
  }
  QTest::qWait(300);
  const QImage image = window.grab().toImage();
  if (!image.save(QString::fromStdString(options.windowScreenshot), "PNG")) {
    std::cerr << "bondsim3d: " << options.windowScreenshot << ": could not write PNG\n";
    return 1;
  }
  std::cout << "wrote " << options.windowScreenshot << "\n";
  return 0;
}

}  // namespace bondsim::viewer
