// the modeller end to end: draw, build, run, plot, compare with the closed form
#include <QCheckBox>
#include <QDir>
#include <QImage>
#include <QLineEdit>
#include <QListWidget>
#include <QProcess>
#include <QProgressBar>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

#include "bondsim/ui/plot_widget.h"
#include "bondsim_gui_helpers.h"
#include "build_panel.h"
#include "component_factory.h"
#include "component_item.h"
#include "plot_panel.h"
#include "run_dialog.h"
#include "run_panel.h"

using namespace bondsim::modeller;

class ModellerRunTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase() {
    QCoreApplication::setOrganizationName("BondSimTest");
    QCoreApplication::setApplicationName("bondsim_run_test");
  }

  // an RLC circuit drawn with the editor's commands builds, runs and plots the closed form
  void rlcDrawnBuiltRunAndPlotted() {
    ModellerWindow window;
    window.show();
    bool ok = false;
    DocumentTab* tab = testing::drawRlc(window, ok);
    QVERIFY(ok);
    QVERIFY(window.build());
    QTRY_VERIFY_WITH_TIMEOUT(!window.buildPanel()->isBuilding(), 60000);
    QVERIFY(window.buildPanel()->result().compiled != nullptr);
    QCOMPARE(window.buildPanel()->item(0)->text(),
             QString("Build succeeded: 2 differential + 0 algebraic equations"));
    QVERIFY(
        window.statusBar()->currentMessage().contains("2 differential + 0 algebraic equations"));

    RunChoice choice;
    choice.run.endTime = 0.02;
    choice.run.outputInterval = 1e-4;
    choice.run.maxStep = 1e-4;
    choice.run.relTol = 1e-8;
    choice.run.absTol = 1e-10;
    QVERIFY(window.run(choice));
    QCOMPARE(tab->document()->model().run, choice.run);  // stored with the model
    QTRY_VERIFY_WITH_TIMEOUT(!window.runPanel()->isRunning(), 60000);
    QVERIFY2(window.runPanel()->summary().startsWith("Run finished"),
             qPrintable(window.runPanel()->summary()));
    QVERIFY(window.runPanel()->summary().contains("steps"));
    QCOMPARE(window.runPanel()->progressBar()->value(), 1000);

    bondsim::ui::PlotWidget* plot = window.plotPanel()->plot("XT");
    QVERIFY(plot != nullptr);
    const auto& data = plot->data();
    QCOMPARE(data.title, std::string("RLC"));
    QCOMPARE(data.series.size(), std::size_t(2));
    QCOMPARE(data.series[0].name, std::string("XT.x1"));
    QCOMPARE(data.series[0].x.size(), std::size_t(201));
    // underdamped series RLC after a step U0 at t = 0
    const double U0 = 1, R = 10, L = 0.01, C = 1e-4;
    const double a = R / (2 * L), w0 = 1 / std::sqrt(L * C), wd = std::sqrt(w0 * w0 - a * a);
    double worstI = 0, worstU = 0;
    for (std::size_t k = 0; k < data.series[0].x.size(); ++k) {
      const double t = data.series[0].x[k];
      const double i = U0 / (L * wd) * std::exp(-a * t) * std::sin(wd * t);
      const double u = U0 * (1 - std::exp(-a * t) * (std::cos(wd * t) + a / wd * std::sin(wd * t)));
      worstI = std::max(worstI, std::abs(data.series[0].y[k] - i));
      worstU = std::max(worstU, std::abs(data.series[1].y[k] - u));
    }
    QVERIFY2(worstI < 1e-5, qPrintable(QString::number(worstI)));
    QVERIFY2(worstU < 1e-5, qPrintable(QString::number(worstU)));
    // the peak current is where the closed form puts it
    QVERIFY(*std::max_element(data.series[0].y.begin(), data.series[0].y.end()) > 0.05);
  }

  // a NaN in an output stops the run there, naming the output and the time, and the rows
  // before it stay plotted
  void aNanOutputStopsTheRun() {
    ModellerWindow window;
    QVERIFY(window.openFile(BONDSIM_SOURCE_DIR "/tests/apps/data/malformed_nan_output.bgm"));
    RunChoice choice;
    choice.run.endTime = 1;
    choice.run.outputInterval = 0.01;
    choice.run.maxStep = 0.01;
    QVERIFY(window.run(choice));
    QTRY_VERIFY_WITH_TIMEOUT(!window.runPanel()->isRunning(), 60000);
    QCOMPARE(window.runPanel()->summary(),
             QString("Run failed: the run stopped: output 'root' is nan at t = 0.26 s"));
  }

  // Stop ends a long run early and the statistics say so
  void stopEndsTheRun() {
    ModellerWindow window;
    bool ok = false;
    testing::drawRlc(window, ok);
    QVERIFY(ok);
    RunChoice choice;
    choice.run.endTime = 1000;
    choice.run.outputInterval = 1e-3;
    choice.run.maxStep = 1e-3;
    QVERIFY(window.run(choice));
    QTRY_VERIFY_WITH_TIMEOUT(window.plotPanel()->plot("XT") != nullptr &&
                                 !window.plotPanel()->plot("XT")->data().series[0].x.empty(),
                             30000);
    window.action("stop")->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(!window.runPanel()->isRunning(), 30000);
    QVERIFY2(window.runPanel()->summary().contains("(stopped)"),
             qPrintable(window.runPanel()->summary()));
    QVERIFY(window.runPanel()->progressBar()->value() < 1000);
  }

  // a model with storage in derivative causality: the Build report names the element
  void buildReportNamesDerivativeCausality() {
    ModellerWindow window;
    window.show();
    QVERIFY(
        window.openFile(BONDSIM_SOURCE_DIR "/models/examples/derivative_causality/rigid_gear.bgm"));
    QVERIFY(window.build());
    QTRY_VERIFY_WITH_TIMEOUT(!window.buildPanel()->isBuilding(), 60000);
    QVERIFY(window.buildPanel()->result().compiled != nullptr);
    QCOMPARE(window.buildPanel()->count(), 2);
    QCOMPARE(window.buildPanel()->item(1)->text(),
             QString("Index 2, reduced to 1: in derivative causality: Motor"));
    QCOMPARE(window.buildPanel()->item(1)->toolTip(), QString("Differentiated: Load: flow of p"));
  }

  // a model whose resistors no source or storage orders: the Build report lists the loop
  void buildReportListsAlgebraicLoops() {
    ModellerWindow window;
    window.show();
    QVERIFY(
        window.openFile(BONDSIM_SOURCE_DIR "/models/examples/algebraic_loop/rl_parallel_load.bgm"));
    QVERIFY(window.build());
    QTRY_VERIFY_WITH_TIMEOUT(!window.buildPanel()->isBuilding(), 60000);
    QVERIFY(window.buildPanel()->result().compiled != nullptr);
    QCOMPARE(window.buildPanel()->count(), 2);
    QCOMPARE(window.buildPanel()->item(1)->text(),
             QString("Algebraic loop of 5 unknowns, solved together: J0, LoadA, LoadB"));
    QVERIFY2(window.buildPanel()->item(1)->toolTip().startsWith("Unknowns: "),
             qPrintable(window.buildPanel()->item(1)->toolTip()));
    QVERIFY(window.buildPanel()->item(1)->toolTip().contains("LoadA."));
  }

  // clicking a Build error opens the document and selects the component and its port
  void clickingBuildErrorSelectsComponent() {
    ModellerWindow window;
    window.show();
    QVERIFY(window.openFile(BONDSIM_SOURCE_DIR "/models/examples/hierarchical_vector.bgm"));
    DocumentTab* tab = window.currentTab();
    // cut the bond from F2 inside Forces
    QVERIFY(!removeItems(*tab->document(), {"Forces"}, Selection{{}, {ConnectionRef{false, 1}}}));
    QVERIFY(window.build());
    QTRY_VERIFY_WITH_TIMEOUT(!window.buildPanel()->isBuilding(), 60000);
    QCOMPARE(window.buildPanel()->count(), 1);
    QString text = window.buildPanel()->item(0)->text();
    QVERIFY2(text.endsWith("hierarchical_vector.bgm:10: port out[1] of Forces is not connected "
                           "inside"),
             qPrintable(text));
    QVERIFY(window.statusBar()->currentMessage().startsWith("Build failed: "));
    QVERIFY(tab->openPath({"Osc"}));
    QListWidget* list = window.buildPanel();
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {},
                      list->visualItemRect(list->item(0)).center());
    QVERIFY(tab->path().empty());
    QCOMPARE(tab->scene()->selectedComponents(), std::vector<std::string>{"Forces"});
    QCOMPARE(tab->scene()->componentItem("Forces")->highlightedPort(), std::string("out"));

    // an unconnected element deep inside: the error opens Forces and selects it there
    window.action("undo")->trigger();
    QVERIFY(!addComponent(*tab->document(), {"Forces"},
                          makeComponent(bondsim::bondgraph::ElementKind::C, "Spare", {300, 300})));
    QVERIFY(window.build());
    QTRY_VERIFY_WITH_TIMEOUT(!window.buildPanel()->isBuilding(), 60000);
    text = window.buildPanel()->item(0)->text();
    // the new component has no line in the file yet
    QVERIFY2(text.endsWith("hierarchical_vector.bgm: port p of Forces.Spare is not connected"),
             qPrintable(text));
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {},
                      list->visualItemRect(list->item(0)).center());
    QCOMPARE(tab->path(), DocumentPath{"Forces"});
    QCOMPARE(tab->scene()->selectedComponents(), std::vector<std::string>{"Spare"});
    QCOMPARE(tab->scene()->componentItem("Spare")->highlightedPort(), std::string("p"));
    QCOMPARE(tab->breadcrumb(), (QStringList{"hierarchical_vector", "Forces"}));
  }

  // an unsaved model's error: no ":0:", no "element 0", and a click stays in its own tab
  void buildErrorOfAnUnsavedModelStaysInItsTab() {
    ModellerWindow window;
    window.show();
    QVERIFY(window.openFile(BONDSIM_SOURCE_DIR "/models/examples/rlc.bgm"));
    DocumentTab* saved = window.currentTab();
    DocumentTab* fresh = window.newModel("sketch");
    const std::string se = window.placeItem("kind:SE", {100, 100});
    const std::string j = window.placeItem("kind:0", {250, 100});
    QCOMPARE(se, std::string("SE"));
    QVERIFY(!j.empty());
    QVERIFY(!setComponentValues(*fresh->document(), {}, se, {{"e", "1"}}, {}));
    QVERIFY(window.build());
    QTRY_VERIFY_WITH_TIMEOUT(!window.buildPanel()->isBuilding(), 60000);
    QListWidget* list = window.buildPanel();
    QCOMPARE(list->count(), 1);
    const QString text = list->item(0)->text();
    QVERIFY2(text == "port p of SE is not connected", qPrintable(text));
    // the saved model has a component "U" and a top document too: the click must not go there
    window.documents()->setCurrentWidget(saved);
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {},
                      list->visualItemRect(list->item(0)).center());
    QCOMPARE(window.currentTab(), fresh);
    QCOMPARE(fresh->scene()->selectedComponents(), std::vector<std::string>{"SE"});
    QCOMPARE(fresh->scene()->componentItem("SE")->highlightedPort(), std::string("p"));
    QCOMPARE(window.statusBar()->currentMessage(), text);
    QVERIFY(saved->scene()->selectedComponents().empty());
    // once its model is closed, the error says so instead of jumping elsewhere
    delete fresh;
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {},
                      list->visualItemRect(list->item(0)).center());
    QCOMPARE(window.currentTab(), saved);
    QCOMPARE(window.statusBar()->currentMessage(),
             QString("The model of this error is no longer open"));
  }

  // every example model opens, builds and runs from the GUI, and its plots get points
  void examplesBuildAndRun() {
    const QStringList files = QDir(BONDSIM_SOURCE_DIR "/models/examples").entryList({"*.bgm"});
    QVERIFY(files.contains("hierarchical_vector.bgm"));
    QStringList models;
    for (const QString& f : files) models << BONDSIM_SOURCE_DIR "/models/examples/" + f;
    for (const QString& f : QDir(BONDSIM_SOURCE_DIR "/models/robotino").entryList({"*.bgm"}))
      models << BONDSIM_SOURCE_DIR "/models/robotino/" + f;
    for (const QString& file : models) {
      ModellerWindow window;
      QVERIFY2(window.openFile(file), qPrintable(file));
      QVERIFY(window.build());
      QTRY_VERIFY_WITH_TIMEOUT(!window.buildPanel()->isBuilding(), 120000);
      QVERIFY2(window.buildPanel()->result().compiled != nullptr,
               qPrintable(window.buildPanel()->item(0)->text()));
      QVERIFY(window.buildPanel()->item(0)->text().contains(" differential + "));
      RunChoice choice;
      choice.run = window.currentTab()->document()->model().run;
      // the Robotino model runs its first seconds only, to keep the Debug test short
      if (file.contains("/robotino/")) choice.run.endTime = std::min(choice.run.endTime, 5.0);
      QVERIFY(window.run(choice));
      QTRY_VERIFY_WITH_TIMEOUT(!window.runPanel()->isRunning(), 300000);
      QVERIFY2(window.runPanel()->summary().startsWith("Run finished"),
               qPrintable(file + ": " + window.runPanel()->summary()));
      QVERIFY(!window.plotPanel()->plots().empty());
      for (auto* p : window.plotPanel()->plots())
        for (const auto& s : p->data().series)
          QVERIFY2(s.x.size() > 10, qPrintable(file + " " + QString::fromStdString(s.name)));
    }
  }

  // the app takes its own screenshot after opening, building and running a model
  void screenshotOption() {
    QTemporaryDir dir;
    const QString png = dir.filePath("shot.png");
    QProcess app;
    app.start(BONDSIM_APP, {BONDSIM_SOURCE_DIR "/models/examples/hierarchical_vector.bgm", "--open",
                            "Forces", "--build", "--run", "--screenshot", png});
    QVERIFY(app.waitForFinished(120000));
    QCOMPARE(app.exitCode(), 0);
    const QImage image(png);
    QVERIFY(image.width() > 600 && image.height() > 400);
    QProcess bad;
    bad.start(BONDSIM_APP, {BONDSIM_SOURCE_DIR "/models/examples/rlc.bgm", "--open", "Nothing",
                            "--screenshot", png});
    QVERIFY(bad.waitForFinished(60000));
    QCOMPARE(bad.exitCode(), 1);
    QVERIFY(
        QString::fromUtf8(bad.readAllStandardError()).contains("no component document 'Nothing'"));
  }

  // the app's run options: an outputs x-y plot shown after the run, and clear errors
  void plotOptions() {
    QTemporaryDir dir;
    const QString png = dir.filePath("xy.png");
    QProcess app;
    app.start(BONDSIM_APP,
              {BONDSIM_SOURCE_DIR "/models/examples/rlc.bgm", "--build", "--run", "--plot-xy",
               "Nope:Nada", "--plot", "outputs", "--size", "900x700", "--screenshot", png});
    QVERIFY(app.waitForFinished(120000));
    QCOMPARE(app.exitCode(), 0);
    QCOMPARE(QImage(png).size(), QSize(900, 700));
    QProcess bad;
    bad.start(BONDSIM_APP, {BONDSIM_SOURCE_DIR "/models/examples/rlc.bgm", "--plot-xy", "Xc-Yc",
                            "--screenshot", png});
    QVERIFY(bad.waitForFinished(60000));
    QCOMPARE(bad.exitCode(), 1);
    QVERIFY(QString::fromUtf8(bad.readAllStandardError())
                .contains("--plot-xy: 'Xc-Yc' is not X:Y with two output names"));
    QProcess noPlot;
    noPlot.start(BONDSIM_APP, {BONDSIM_SOURCE_DIR "/models/examples/rlc.bgm", "--build", "--run",
                               "--plot", "outputs x-y", "--screenshot", png});
    QVERIFY(noPlot.waitForFinished(120000));
    QCOMPARE(noPlot.exitCode(), 1);
    QVERIFY(QString::fromUtf8(noPlot.readAllStandardError()).contains("no plot 'outputs x-y'"));
    QProcess badPace;
    badPace.start(BONDSIM_APP, {BONDSIM_SOURCE_DIR "/models/examples/rlc.bgm", "--run", "--connect",
                                "lab", "--pace", "slow"});
    QVERIFY(badPace.waitForFinished(60000));
    QCOMPARE(badPace.exitCode(), 1);
    QVERIFY(QString::fromUtf8(badPace.readAllStandardError())
                .contains("--pace expects realtime or fast"));
  }

  // an outputs x-y pair naming an unknown output is left out, and the run panel says why
  void unknownOutputPairIsReported() {
    ModellerWindow window;
    QVERIFY(window.openFile(BONDSIM_SOURCE_DIR "/models/examples/rlc.bgm"));
    RunChoice choice;
    choice.run = window.currentTab()->document()->model().run;
    choice.outputXY = {{"Nope", "Nada"}};
    QVERIFY(window.run(choice));
    QTRY_VERIFY_WITH_TIMEOUT(!window.runPanel()->isRunning(), 60000);
    QVERIFY(window.plotPanel()->plot("outputs x-y") == nullptr);
    QVERIFY(window.plotPanel()->plot("outputs") != nullptr);
    QVERIFY2(window.runPanel()->summary().startsWith("Run finished") &&
                 window.runPanel()->summary().endsWith(
                     "\nx-y plot of outputs: the model has no named output 'Nope'"),
             qPrintable(window.runPanel()->summary()));
  }

  // the Run dialog shows the model's settings, refuses bad numbers and keeps FPS and the viewer
  // choice
  void runDialogSettings() {
    QSettings().remove("run");
    bondsim::bondgraph::RunSettings run;
    run.endTime = 5;
    run.outputInterval = 0.005;
    RunDialog dialog(run);
    QCOMPARE(dialog.field("end")->text(), QString("5"));
    QCOMPARE(dialog.field("interval")->text(), QString("0.005"));
    QCOMPARE(dialog.fpsBox()->value(), 20);  // as bondsim-cli --fps
    QVERIFY(dialog.isValid());
    dialog.field("end")->setText("1,5");
    QVERIFY(!dialog.isValid());
    dialog.field("end")->setText("-1");
    QVERIFY(!dialog.isValid());
    dialog.field("end")->setText("12.5");
    dialog.field("max-step")->setText("0");
    dialog.field("rtol")->setText("1e-5");
    dialog.fpsBox()->setValue(40);
    dialog.viewerBox()->setChecked(true);
    QVERIFY(dialog.isValid());
    const RunChoice c = dialog.choice();
    QCOMPARE(c.run.endTime, 12.5);
    QCOMPARE(c.run.relTol, 1e-5);
    QCOMPARE(c.framesPerSecond, 40);
    QVERIFY(c.connectToViewer);
    dialog.saveSettings();
    RunDialog again(run);
    QCOMPARE(again.fpsBox()->value(), 40);
    QVERIFY(again.viewerBox()->isChecked());
    QSettings().remove("run");
  }
};

QTEST_MAIN(ModellerRunTest)
#include "bondsim_run_test.moc"
