// bondsim: the bond-graph modeller
#include <QApplication>
#include <QCheckBox>
#include <QCommandLineParser>
#include <QEventLoop>
#include <QScreen>
#include <QTimer>
#include <iostream>
#include <memory>
#include <vector>

#include "bondsim/ui/plot_widget.h"
#include "src/build_panel.h"
#include "src/document_tab.h"
#include "src/library_folder.h"
#include "src/model_document.h"
#include "src/modeller_window.h"
#include "src/output_pairs.h"
#include "src/parameters_panel.h"
#include "src/plot_panel.h"
#include "src/run_dialog.h"
#include "src/run_panel.h"

namespace {

// waits in the event loop until `done` holds or `ms` pass
template <typename F>
bool waitFor(F done, int ms) {
  QEventLoop loop;
  QTimer tick;
  QObject::connect(&tick, &QTimer::timeout, &loop, [&] {
    if (done()) loop.quit();
  });
  QTimer::singleShot(ms, &loop, &QEventLoop::quit);
  tick.start(20);
  loop.exec();
  return done();
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName("bondsim");
  QApplication::setOrganizationName("BondSim");
  QApplication::setApplicationVersion(BONDSIM_VERSION);
  QCommandLineParser parser;
  parser.setApplicationDescription("BondSim: a bond-graph modeller");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("model", "bond-graph model files (*.bgm) to open");
  const QCommandLineOption library(
      "library", "library folder shown in the palette (default: the installed model library)",
      "dir", bondsim::modeller::defaultLibraryFolder());
  const QCommandLineOption open("open", "open the document of a component, e.g. Osc.A", "path");
  const QCommandLineOption build("build", "build the model after opening it");
  const QCommandLineOption run("run", "run the model with its stored settings");
  const QCommandLineOption screenshot("screenshot", "save a picture of the window and quit",
                                      "file");
  const QCommandLineOption plotXY(
      "plot-xy", "with --run: an x-y plot of named outputs, e.g. Xc:Yc,Xref:Yref", "pairs");
  const QCommandLineOption showPlot("plot", "show plot tab NAME after the run", "name");
  const QCommandLineOption size("size", "window size, e.g. 1600x1000", "WxH");
  const QCommandLineOption dialog(
      "dialog",
      "open the Run dialog, 'run-viewer' with the viewer box checked (--screenshot then "
      "takes the dialog)",
      "run|run-viewer");
  const QCommandLineOption connectTo("connect", "with --run: drive the bondsim3d viewer on PIPE",
                                     "pipe");
  const QCommandLineOption fps("fps", "with --connect: frames per simulated second (20)", "n",
                               "20");
  const QCommandLineOption pace("pace", "with --connect: realtime (default) or fast", "mode",
                                "realtime");
  const QCommandLineOption exportTo(
      "export", "save the diagram shown as .svg, .pdf or .png and quit", "file");
  const QCommandLineOption arrange("arrange", "lay the document shown out (Model > Arrange)");
  const QCommandLineOption powerFlow(
      "power-flow", "with --run: colour the bonds by their mean |power| (Model > Power Flow)");
  const QCommandLineOption live(
      "live", "with --build: pick parameter NAME in the Parameters dock (repeatable)", "name");
  const QCommandLineOption change(
      "change", "with --run: live parameter NAME takes VALUE from TIME [s] (repeatable)",
      "TIME:NAME=VALUE");
  parser.addOptions({library, open, build, run, screenshot, plotXY, showPlot, size, dialog,
                     connectTo, fps, pace, exportTo, arrange, powerFlow, live, change});
  parser.process(app);
  if (parser.value(pace) != "realtime" && parser.value(pace) != "fast") {
    std::cerr << "bondsim: --pace expects realtime or fast\n";
    return 1;
  }
  if (parser.value(fps).toInt() < 1 || parser.value(fps).toInt() > 120) {
    std::cerr << "bondsim: --fps expects a whole number from 1 to 120\n";
    return 1;
  }
  std::vector<bondsim::dae::ParameterChange> changes;
  for (const QString& text : parser.values(change)) {
    std::string error;
    const auto c = bondsim::dae::parseParameterChange(text.toStdString(), error);
    if (!c) {
      std::cerr << "bondsim: --change " << error << "\n";
      return 1;
    }
    changes.push_back(*c);
  }
  std::vector<bondsim::modeller::OutputPair> pairs;
  if (parser.isSet(plotXY)) {
    std::string error;
    const auto parsed =
        bondsim::modeller::parseOutputPairs(parser.value(plotXY).toStdString(), error);
    if (!parsed) {
      std::cerr << "bondsim: --plot-xy: " << error << "\n";
      return 1;
    }
    pairs = *parsed;
  }

  bondsim::modeller::ModellerWindow window(nullptr, parser.value(library));
  for (const QString& file : parser.positionalArguments())
    if (!window.openFile(file) && parser.isSet(screenshot)) return 1;
  if (parser.isSet(size)) {
    const QStringList wh = parser.value(size).split('x');
    if (wh.size() != 2 || wh[0].toInt() < 200 || wh[1].toInt() < 200) {
      std::cerr << "bondsim: --size expects WxH, e.g. 1600x1000\n";
      return 1;
    }
    window.resize(wh[0].toInt(), wh[1].toInt());
  }
  window.show();
  auto* tab = window.currentTab();
  if (tab != nullptr && parser.isSet(open) &&
      !tab->openPath(bondsim::modeller::pathFromText(parser.value(open).toStdString()))) {
    std::cerr << "bondsim: no component document '" << parser.value(open).toStdString() << "'\n";
    return 1;
  }
  if (tab != nullptr && parser.isSet(arrange)) window.action("arrange")->trigger();
  if (tab != nullptr && parser.isSet(build)) {
    window.build();
    waitFor([&] { return !window.buildPanel()->isBuilding(); }, 120000);
    for (const QString& name : parser.values(live)) {
      if (!window.parametersPanel()->pick(name)) {
        std::cerr << "bondsim: --live: the model has no parameter '" << name.toStdString()
                  << "' (or it is picked twice)\n";
        return 1;
      }
    }
  }
  if (tab != nullptr && parser.isSet(run)) {
    bondsim::modeller::RunChoice choice;
    choice.run = tab->document()->model().run;
    choice.outputXY = pairs;
    choice.connectToViewer = parser.isSet(connectTo);
    choice.channel = parser.value(connectTo).toStdString();
    choice.framesPerSecond = parser.value(fps).toInt();
    choice.pace = parser.value(pace) == "fast" ? bondsim::ipc::PacingMode::Fast
                                               : bondsim::ipc::PacingMode::Realtime;
    for (const auto& c : changes) window.runPanel()->scheduleChange(c);
    window.run(choice);
    waitFor([&] { return !window.runPanel()->isRunning(); }, 600000);
    if (!window.runPanel()->summary().startsWith("Run finished"))
      std::cerr << "bondsim: " << window.runPanel()->summary().toStdString() << "\n";
    if (parser.isSet(powerFlow) && !window.showPowerFlow()) {
      std::cerr << "bondsim: --power-flow: no finished run to show\n";
      return 1;
    }
  }
  if (parser.isSet(showPlot)) {
    bondsim::ui::PlotWidget* plot = window.plotPanel()->plot(parser.value(showPlot));
    if (plot == nullptr) {
      std::cerr << "bondsim: no plot '" << parser.value(showPlot).toStdString() << "'\n";
      return 1;
    }
    // the plot's page is the tab holding it
    for (int i = 0; i < window.plotPanel()->count(); ++i)
      if (window.plotPanel()->widget(i)->isAncestorOf(plot)) window.plotPanel()->setCurrentIndex(i);
  }
  std::unique_ptr<bondsim::modeller::RunDialog> runDialog;
  if (parser.isSet(dialog)) {
    const QString which = parser.value(dialog);
    if (tab == nullptr || (which != "run" && which != "run-viewer")) {
      std::cerr << "bondsim: --dialog needs an open model and 'run' or 'run-viewer'\n";
      return 1;
    }
    runDialog = std::make_unique<bondsim::modeller::RunDialog>(
        tab->document()->model().run, &window,
        QString::fromStdString(tab->document()->model().name));
    if (which == "run-viewer") runDialog->viewerBox()->setChecked(true);
    runDialog->show();
  }
  if (parser.isSet(exportTo)) {
    const QString problem = window.exportDiagram(parser.value(exportTo));
    if (!problem.isEmpty()) {
      std::cerr << "bondsim: " << problem.toStdString() << "\n";
      return 1;
    }
    if (!parser.isSet(screenshot)) return 0;
  }
  if (parser.isSet(screenshot)) {
    waitFor([] { return false; }, 300);
    QWidget* shown = runDialog ? static_cast<QWidget*>(runDialog.get()) : &window;
    if (!shown->grab().save(parser.value(screenshot))) {
      std::cerr << "bondsim: cannot write '" << parser.value(screenshot).toStdString() << "'\n";
      return 1;
    }
    return 0;
  }
  return QApplication::exec();
}
