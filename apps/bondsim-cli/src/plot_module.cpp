// the plot module of bondsim-cli (libbondsim_cli_plot.so): Qt Gui, QPainter and the plot image
// code, behind one C entry point that plot_loader.cpp finds with dlsym
#include "plot_module.h"

#include <sys/stat.h>
#include <unistd.h>

#include <QGuiApplication>
#include <exception>
#include <memory>
#include <string>

#include "bondsim/ui/plot_image.h"

namespace {

// a QGuiApplication on the offscreen platform when none exists yet (text drawing needs one; no
// display is used), else nullptr; kept alive while drawing
std::unique_ptr<QGuiApplication> guiForText() {
  std::unique_ptr<QGuiApplication> app;
  if (QGuiApplication::instance() == nullptr) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    // qt wants a private runtime folder and complains on stderr without one
    if (qgetenv("XDG_RUNTIME_DIR").isEmpty()) {
      const std::string dir = "/tmp/bondsim-runtime-" + std::to_string(getuid());
      mkdir(dir.c_str(), 0700);
      qputenv("XDG_RUNTIME_DIR", QByteArray::fromStdString(dir));
    }
    static int argc = 1;
    static char name[] = "bondsim-cli";
    static char* argv[] = {name, nullptr};
    app = std::make_unique<QGuiApplication>(argc, argv);
  }
  return app;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) const char* bondsim_cli_save_plot_png(
    const void* plot, int width, int height, const char* file) {
  static std::string error;
  error.clear();
  try {
    const auto app = guiForText();
    bondsim::ui::savePlotPng(*static_cast<const bondsim::ui::PlotData*>(plot), width, height,
                             QString::fromUtf8(file));
  } catch (const std::exception& e) {
    error = e.what();
  }
  return error.c_str();
}
