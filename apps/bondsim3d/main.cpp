// bondsim3d: the BondSim 3D viewer and scene-tree editor
#include <QApplication>
#include <QMessageBox>
#include <QTabWidget>
#include <iostream>

#include "bondsim/ui/surface_format.h"
#include "src/command_line.h"
#include "src/headless.h"
#include "src/main_window.h"
#include "src/pipe_controller.h"
#include "src/serve_session.h"
#include "src/urdf_import_command.h"

int main(int argc, char** argv) {
  using namespace bondsim::viewer;
  CommandLine options;
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (auto error = parseCommandLine(args, options)) {
    std::cerr << "bondsim3d: " << *error << "\n";
    return 2;
  }
  if (options.help) {
    std::cout << usageText();
    return 0;
  }
  if (options.version) {
    std::cout << "bondsim3d " << BONDSIM_VERSION << "\n";
    return 0;
  }

  // offscreen rendering, probe output and the headless pipe need no QApplication
  if (!options.importUrdf.empty()) return runImportUrdf(options);
  if (options.serve) return runServe(options);
  if (isHeadless(options)) return runHeadless(options);

  bondsim::ui::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setApplicationName("bondsim3d");
  QApplication::setOrganizationName("BondSim");
  if (!options.windowScreenshot.empty()) return runWindowScreenshot(options);

  MainWindow window;
  if (options.sample) window.openSample();
  for (const std::string& f : options.files) {
    QString error;
    if (!window.openFile(QString::fromStdString(f), &error)) {
      std::cerr << "bondsim3d: " << error.toStdString() << "\n";
      return 1;
    }
  }
  if (SceneDocument* doc = window.activeDocument()) {
    try {
      doc->applyJointValues(options.jointValues);
    } catch (const std::exception& e) {
      std::cerr << "bondsim3d: " << e.what() << "\n";
      return 1;
    }
  }
  if (options.showXml) window.leftTabs()->setCurrentIndex(1);
  if (options.openPipe) {
    QString error;
    if (!window.pipe()->open(QString::fromStdString(options.channel), &error)) {
      std::cerr << "bondsim3d: " << error.toStdString() << "\n";
      return 1;
    }
  }
  window.show();
  return QApplication::exec();
}
