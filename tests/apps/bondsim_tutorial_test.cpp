// docs/tutorial.md, step by step: a DC motor with a PI speed loop drawn in the modeller from an
// empty document through its menus, dialogs and undo commands, built, run and plotted; then its
// angle drives a one-joint scene in the viewer, recorded headless to MP4 with bondsim-cli. Each
// step's screenshot is taken here (into $BONDSIM_DOC_IMAGES, e.g. docs/images) and checked.
#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QFile>
#include <QInputDialog>
#include <QLineEdit>
#include <QListWidget>
#include <QPointer>
#include <QProcess>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <cmath>
#include <functional>

#include "bondsim/ui/plot_widget.h"
#include "bondsim_gui_helpers.h"
#include "build_panel.h"
#include "palette_widget.h"
#include "parameter_dialog.h"
#include "plot_panel.h"
#include "run_dialog.h"
#include "run_panel.h"
#include "tutorial_images.h"
#include "video_probe.h"

using namespace bondsim::modeller;
using bondsim::bondgraph::EndPoint;

namespace {

const QString kTutorial = BONDSIM_SOURCE_DIR "/docs/tutorial.md";
const QString kModel = BONDSIM_SOURCE_DIR "/models/examples/tutorial/dc_motor_speed.bgm";
const QString kProject = BONDSIM_SOURCE_DIR "/models/examples/tutorial/Projects/MotorBench.xml";
const double kSetpoint = 6.283185307179586;  // w_ref, rad/s

// Calls `fill` on the next modal dialog of type D once it is shown (the caller then opens it
// with a menu action, whose exec() this runs inside).
template <class D>
void whenModal(std::function<void(D*)> fill) {
  auto* timer = new QTimer;
  timer->setInterval(20);
  QObject::connect(timer, &QTimer::timeout, [timer, fill] {
    if (auto* d = qobject_cast<D*>(QApplication::activeModalWidget())) {
      timer->stop();
      timer->deleteLater();
      fill(d);
    }
  });
  timer->start();
}

// Component > Add Port on the selected component: kind, name and side answered in turn, each
// to a new dialog (the one answered last may still be the active modal widget for a moment).
void answerAddPort(const QStringList& answers) {
  auto left = std::make_shared<QStringList>(answers);
  auto last = std::make_shared<QPointer<QInputDialog>>();
  auto* timer = new QTimer;
  timer->setInterval(20);
  QObject::connect(timer, &QTimer::timeout, [timer, left, last] {
    auto* d = qobject_cast<QInputDialog*>(QApplication::activeModalWidget());
    if (d == nullptr || d == last->data() || !d->isVisible()) return;
    *last = d;
    d->setTextValue(left->takeFirst());
    d->accept();
    if (left->isEmpty()) {
      timer->stop();
      timer->deleteLater();
    }
  });
  timer->start();
}

}  // namespace

class TutorialTest : public QObject {
  Q_OBJECT

 private:
  ModellerWindow* window_ = nullptr;
  QTemporaryDir scratch_;
  QString images_;
  QStringList taken_;

  // grabs `widget` as docs/images/NAME and checks that it shows something
  bool shot(QWidget* widget, const QString& name) {
    QCoreApplication::processEvents();
    QTest::qWait(200);  // let the widgets paint (not a timing assumption: grab() paints again)
    const QImage image = widget->grab().toImage();
    const QString problem = testing::trivialImageProblem(image);
    if (!problem.isEmpty()) {
      qWarning("%s: %s", qPrintable(name), qPrintable(problem));
      return false;
    }
    taken_ << name;
    return image.save(images_ + "/" + name);
  }

  DocumentTab* tab() const { return window_->currentTab(); }
  ModelDocument& doc() const { return *tab()->document(); }

  bool select(const std::string& name) {
    QCoreApplication::processEvents();  // the canvas shows the last edit
    tab()->scene()->clearSelection();
    if (name.empty() || tab()->scene()->selectComponent(name)) return true;
    qWarning("no component '%s' on the canvas", name.c_str());
    return false;
  }

  // Component > Add Port on `component`
  bool addPort(const std::string& component, const QString& kind, const QString& name,
               const QString& side) {
    if (!select(component)) return false;
    const auto before = doc().model().root.component(component)->ports.size();
    answerAddPort({kind, name, side});
    window_->action("addPort")->trigger();
    const bool added = doc().model().root.component(component)->ports.size() == before + 1;
    if (!added) qWarning("%s", qPrintable(window_->statusBar()->currentMessage()));
    return added;
  }

  // Component > Parameters on `component` ("" = the model's own), the fields set by `fill`
  bool editParameters(const std::string& component, std::function<void(ParameterDialog*)> fill,
                      const QString& image = {}) {
    if (!select(component)) return false;
    bool accepted = false;
    whenModal<ParameterDialog>([&](ParameterDialog* d) {
      fill(d);
      if (!image.isEmpty() && !shot(d, image)) return d->reject();
      accepted = d->isValid();
      accepted ? d->accept() : d->reject();
    });
    window_->action("parameters")->trigger();
    return accepted;
  }

  bool setProperty(const std::string& component, const QString& property, const QString& value) {
    return editParameters(component, [&](ParameterDialog* d) {
      if (QLineEdit* e = d->propertyEdit(property)) e->setText(value);
    });
  }

  // a bond or signal line dragged from port to port
  bool drag(const std::string& a, const std::string& pa, const std::string& b,
            const std::string& pb) {
    const auto refusal = tab()->scene()->dragConnection({a, pa, -1}, {b, pb, -1});
    if (refusal)
      qWarning("%s.%s -> %s.%s: %s", a.c_str(), pa.c_str(), b.c_str(), pb.c_str(),
               refusal->c_str());
    return !refusal;
  }

  void fit() {
    select("");
    window_->action("fit")->trigger();
    QCoreApplication::processEvents();
  }

 private Q_SLOTS:
  void initTestCase() {
    QCoreApplication::setOrganizationName("BondSimTest");
    QCoreApplication::setApplicationName("bondsim_tutorial_test");
    QVERIFY(scratch_.isValid());
    images_ = testing::tutorialImageFolder(scratch_.path());
    QVERIFY(QDir().mkpath(images_));
    window_ = new ModellerWindow(nullptr, BONDSIM_SOURCE_DIR "/models/library");
    window_->resize(1600, 1000);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_));
  }

  void cleanupTestCase() {
    if (window_ != nullptr) {
      window_->setSaveQuestion([](const QString&) { return QMessageBox::Discard; });
      window_->close();
      delete window_;
    }
  }

  // step 1: an empty model and the model's parameters
  void emptyModelAndItsParameters() {
    QVERIFY(window_->newModel("dc_motor_speed") != nullptr);
    QVERIFY(doc().model().root.components.empty());
    QVERIFY(window_->palette()->itemKeys().contains("kind:SE"));
    QVERIFY(shot(window_, "tutorial_new_model.png"));

    const std::vector<bondsim::bondgraph::Parameter> parameters{
        {"R_a", "1", "Ohm", 0},      {"L_a", "0.01", "H", 0},
        {"K", "0.1", "N m/A", 0},    {"J", "0.002", "kg m^2", 0},
        {"b", "0.0001", "N m s", 0}, {"w_ref", "6.283185307179586", "rad/s", 0},
        {"Kp", "0.5", "V s/rad", 0}, {"Ki", "5", "V/rad", 0}};
    QVERIFY(editParameters(
        "",
        [&](ParameterDialog* d) {
          for (const auto& p : parameters) d->addParameterRow(p);
          d->resize(560, d->sizeHint().height());
        },
        "tutorial_parameters.png"));
    QCOMPARE(doc().model().root.parameters.size(), parameters.size());
    QCOMPARE(doc().model().root.parameters[5].name, std::string("w_ref"));
  }

  // step 2: the motor's power side, placed from the palette and bonded
  void powerSide() {
    const std::vector<std::pair<QString, QPointF>> parts{
        {"kind:SE", {640, 320}}, {"kind:1", {760, 320}},  {"kind:R", {760, 440}},
        {"kind:I", {760, 200}},  {"kind:GY", {880, 320}}, {"kind:1", {1000, 320}},
        {"kind:I", {1120, 320}}, {"kind:R", {1000, 440}}};
    std::vector<std::string> names;
    for (const auto& [key, at] : parts) {
      QVERIFY(window_->palette()->itemKeys().contains(key));
      names.push_back(window_->placeItem(key, at));
      QVERIFY(!names.back().empty());
    }
    // the palette's names, as the tutorial shows them
    QCOMPARE(names, (std::vector<std::string>{"SE", "J1_1", "R", "I", "GY", "J1_2", "I1", "R1"}));
    QVERIFY(addPort("J1_1", "power out", "d", "top"));
    QVERIFY(addPort("J1_2", "signal out", "w", "top"));
    QVERIFY(addPort("SE", "signal in", "u", "top"));
    // a fixed port cannot be added to an element, and the status bar says why
    QVERIFY(select("GY"));
    answerAddPort({"power out", "x", "top"});
    window_->action("addPort")->trigger();
    QCOMPARE(window_->statusBar()->currentMessage(),
             QString("'GY' is a GY: its ports are fixed; it may take signal inputs only"));

    // Component > Rotate (90 degrees clockwise) turns the one-ports' bond ends to the junctions
    for (const auto& [name, turns] : {std::pair{"R", 1}, {"I", 3}, {"R1", 1}}) {
      QVERIFY(select(name));
      for (int k = 0; k < turns; ++k) window_->action("rotate")->trigger();
    }
    QCOMPARE(doc().model().root.component("I")->placement.rotation, 270);
    QVERIFY(drag("SE", "p", "J1_1", "a"));
    QVERIFY(drag("J1_1", "c", "R", "p"));
    QVERIFY(drag("J1_1", "d", "I", "p"));
    QVERIFY(drag("J1_1", "b", "GY", "1"));
    QVERIFY(drag("GY", "2", "J1_2", "a"));
    QVERIFY(drag("J1_2", "b", "I1", "p"));
    QVERIFY(drag("J1_2", "c", "R1", "p"));
    QCOMPARE(doc().model().root.bonds.size(), std::size_t(7));
    // a bond to a signal port is refused with the reason
    QVERIFY(tab()->scene()->dragConnection({"SE", "p", -1}, {"SE", "u", -1}).has_value());

    QVERIFY(setProperty("SE", "e", "u"));
    QVERIFY(setProperty("R", "e", "R_a*f"));
    QVERIFY(setProperty("I", "f", "p/L_a"));
    QVERIFY(setProperty("GY", "r", "K"));
    QVERIFY(setProperty("I1", "f", "p/J"));
    QVERIFY(setProperty("R1", "e", "b*f"));
    QCOMPARE(*doc().model().root.component("GY")->property("r"), std::string("K"));
    fit();
    QVERIFY(shot(window_, "tutorial_power_side.png"));
  }

  // step 3: the speed loop: setpoint, error, PI, sensor, angle, plot and the viewer's pipe
  void speedLoop() {
    const std::vector<std::pair<QString, QPointF>> blocks{
        {"kind:input", {60, 100}},       {"kind:node", {160, 100}},
        {"kind:summator", {260, 100}},   {"kind:node", {360, 100}},
        {"kind:integrator", {450, 170}}, {"kind:function", {540, 100}},
        {"kind:node", {1000, 200}},      {"kind:integrator", {1120, 200}},
        {"kind:ipc", {1240, 200}},       {"kind:xt-plot", {1240, 80}}};
    std::vector<std::string> names;
    for (const auto& [key, at] : blocks) names.push_back(window_->placeItem(key, at));
    QCOMPARE(names, (std::vector<std::string>{"In", "Node", "Sum", "Node1", "Int", "Fun", "Node2",
                                              "Int1", "Ipc", "XT"}));
    // the PI block: a function of the error e and its integral z
    QVERIFY(addPort("Fun", "signal in", "z", "left"));
    QVERIFY(addPort("Node2", "signal out", "y3", "top"));
    QVERIFY(drag("In", "y", "Node", "u"));
    QVERIFY(drag("Node", "y1", "Sum", "u1"));
    QVERIFY(drag("Node", "y2", "XT", "x2"));
    QVERIFY(drag("J1_2", "w", "Node2", "u"));
    QVERIFY(drag("Node2", "y1", "Sum", "u2"));
    QVERIFY(drag("Node2", "y2", "Int1", "u"));
    QVERIFY(drag("Node2", "y3", "XT", "x1"));
    QVERIFY(drag("Sum", "y", "Node1", "u"));
    QVERIFY(drag("Node1", "y1", "Fun", "u"));
    QVERIFY(drag("Node1", "y2", "Int", "u"));
    QVERIFY(drag("Int", "y", "Fun", "z"));
    QVERIFY(drag("Fun", "y", "SE", "u"));
    QVERIFY(drag("Int1", "y", "Ipc", "u"));
    QCOMPARE(doc().model().root.signals.size(), std::size_t(13));
    // the long lines get corners (what dragging a segment's handles does)
    QVERIFY(!setRoute(doc(), {}, {true, 2}, {{200, 30}, {1180, 30}}));
    QVERIFY(!setRoute(doc(), {}, {true, 4}, {{1040, 195}, {1040, 250}, {230, 250}, {230, 110}}));
    QVERIFY(!setRoute(doc(), {}, {true, 6}, {{1000, 74}}));
    QVERIFY(!setRoute(doc(), {}, {true, 11}, {{640, 100}}));

    QVERIFY(setProperty("In", "y", "t < 0.2 ? 0 : w_ref"));
    QVERIFY(setProperty("Sum", "signs", "+-"));
    QVERIFY(setProperty("Ipc", "joints", "Motor/Shaft"));
    QVERIFY(setProperty("XT", "title", "Speed [rad/s]"));
    QVERIFY(editParameters(
        "Fun", [](ParameterDialog* d) { d->propertyEdit("y")->setText("Kp*u + Ki*z"); },
        "tutorial_pi_block.png"));
    QCOMPARE(*doc().model().root.component("Fun")->property("y"), std::string("Kp*u + Ki*z"));
    fit();
    window_->statusBar()->clearMessage();  // the refusal above is not this picture's subject
    QVERIFY(shot(window_, "tutorial_speed_loop.png"));
  }

  // step 4: Build, the run and its plot; the speed settles on the setpoint
  void buildRunAndPlot() {
    window_->action("build")->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(!window_->buildPanel()->isBuilding(), 120000);
    QVERIFY(window_->buildPanel()->result().compiled != nullptr);
    QCOMPARE(window_->buildPanel()->item(0)->text(),
             QString("Build succeeded: 4 differential + 0 algebraic equations"));
    QVERIFY(shot(window_, "tutorial_build.png"));

    // Model > Run...: the times and tolerances in the Run dialog
    bool started = false;
    whenModal<RunDialog>([&](RunDialog* d) {
      d->field("end")->setText("2");
      d->field("interval")->setText("0.01");
      d->field("max-step")->setText("0.01");
      d->field("rtol")->setText("1e-8");
      d->field("atol")->setText("1e-10");
      d->viewerBox()->setChecked(false);
      started = d->isValid();
      started ? d->accept() : d->reject();
    });
    window_->action("run")->trigger();
    QVERIFY(started);
    QCOMPARE(doc().model().run.endTime, 2.0);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->runPanel()->isRunning(), 120000);
    QVERIFY2(window_->runPanel()->summary().startsWith("Run finished"),
             qPrintable(window_->runPanel()->summary()));
    bondsim::ui::PlotWidget* plot = window_->plotPanel()->plot("XT");
    QVERIFY(plot != nullptr);
    const auto& data = plot->data();
    QCOMPARE(data.series.size(), std::size_t(2));
    QCOMPARE(data.series[0].x.size(), std::size_t(201));
    const auto& w = data.series[0].y;
    const auto& ref = data.series[1].y;
    QCOMPARE(ref.front(), 0.0);
    QCOMPARE(ref.back(), kSetpoint);
    // at rest until the step, then it overshoots by about 10 % and, with the integral action,
    // ends on the setpoint: the closed-loop poles are all faster than 10/s, so after 1.8 s the
    // error is below 1e-6 of it
    QCOMPARE(w[20], 0.0);
    const double peak = *std::max_element(w.begin(), w.end());
    QVERIFY2(peak > 1.08 * kSetpoint && peak < 1.11 * kSetpoint, qPrintable(QString::number(peak)));
    QVERIFY2(std::abs(w.back() - kSetpoint) < 1e-6 * kSetpoint,
             qPrintable(QString::number(w.back(), 'g', 17)));
    for (int i = 0; i < window_->plotPanel()->count(); ++i)
      if (window_->plotPanel()->widget(i)->isAncestorOf(plot))
        window_->plotPanel()->setCurrentIndex(i);
    fit();
    QVERIFY(shot(window_, "tutorial_run.png"));

    // the model the steps made is the tutorial's file, byte for byte
    const QString drawn = scratch_.filePath("dc_motor_speed.bgm");
    QVERIFY(window_->saveCurrent(drawn));
    if (testing::fileBytes(drawn) != testing::fileBytes(kModel)) {
      const QString kept = BONDSIM_BINARY_DIR "/tests/apps/tutorial_drawn.bgm";
      QFile::remove(kept);
      QFile::copy(drawn, kept);
      QFAIL(qPrintable("the drawn model " + kept + " differs from " + kModel));
    }
  }

  // step 5: the viewer shows the one-joint scene; the model's angle drives it, recorded to MP4
  void viewerAndVideo() {
    QProcess viewer;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("QT_QPA_PLATFORM", "xcb");
    viewer.setProcessEnvironment(env);
    viewer.start(BONDSIM3D, {"--window-screenshot", images_ + "/tutorial_viewer.png", "--size",
                             "1200x760", "--project", kProject, "--set", "Motor/Shaft=0.8",
                             "--camera", "iso", "--zoom", "1.1"});
    QVERIFY(viewer.waitForFinished(180000));
    QVERIFY2(viewer.exitCode() == 0, viewer.readAllStandardError().constData());
    const QImage viewerShot(images_ + "/tutorial_viewer.png");
    QCOMPARE(testing::trivialImageProblem(viewerShot), QString());
    taken_ << "tutorial_viewer.png";

    const QString channel = QString("tutorial-%1").arg(QCoreApplication::applicationPid());
    const QString video = scratch_.filePath("motor.mp4");
    QProcess serve;
    serve.setProcessEnvironment(env);
    serve.setProcessChannelMode(QProcess::MergedChannels);
    serve.start(BONDSIM3D, {"--serve", channel, "--sessions", "1", "--record", video, "--fps", "25",
                            "--size", "640x480", "--camera", "iso", "--zoom", "1.6", "--time-stamp",
                            "--trace", "Motor/tip", kProject});
    QVERIFY(serve.waitForStarted(30000));
    QProcess cli;
    cli.setProcessChannelMode(QProcess::MergedChannels);
    cli.start(BONDSIM_CLI, {"run", kModel, "--connect", channel, "--fps", "25", "--pace", "fast",
                            "--connect-timeout", "120", "--viewer-timeout", "60", "--out",
                            scratch_.filePath("motor.csv")});
    QVERIFY(cli.waitForFinished(300000));
    const QByteArray cliLog = cli.readAll();
    if (cli.exitCode() != 0) {
      serve.kill();
      serve.waitForFinished(30000);
    }
    QVERIFY2(cli.exitCode() == 0, cliLog.constData());
    QVERIFY(serve.waitForFinished(120000));
    QVERIFY2(serve.exitCode() == 0, serve.readAll().constData());
    // 2 s at 25 frames per second, the frames at t = 0 and t = 2 included
    const auto probe = bondsim::render::testing::probeVideo(video.toStdString());
    QVERIFY2(probe.readable, probe.output.c_str());
    QCOMPARE(probe.frames, 51L);
    QCOMPARE(probe.frameRate, std::string("25/1"));
    const auto last = bondsim::render::testing::decodeFrame(video.toStdString(), 50);
    const QString frameFile = images_ + "/tutorial_video_frame.png";
    bondsim::render::writePng(last, frameFile.toStdString());
    QCOMPARE(testing::trivialImageProblem(QImage(frameFile), 600, 400), QString());
    taken_ << "tutorial_video_frame.png";
  }

  // the tutorial shows exactly the images taken here, and docs/images holds each of them
  void tutorialShowsTheseImages() {
    QFile file(kTutorial);
    QVERIFY2(file.open(QIODevice::ReadOnly), qPrintable(kTutorial));
    const QStringList referenced =
        testing::referencedTutorialImages(QString::fromUtf8(file.readAll()));
    for (const QString& name : referenced)
      QVERIFY2(taken_.contains(name),
               qPrintable(name + " is in docs/tutorial.md, the test did not take it"));
    for (const QString& name : taken_) {
      QVERIFY2(referenced.contains(name),
               qPrintable(name + " is taken but not in docs/tutorial.md"));
      const QString committed = BONDSIM_SOURCE_DIR "/docs/images/" + name;
      QVERIFY2(QFile::exists(committed),
               qPrintable(committed + " is missing: run the tutorial-images target"));
      QCOMPARE(testing::trivialImageProblem(QImage(committed)), QString());
    }
  }
};

QTEST_MAIN(TutorialTest)
#include "bondsim_tutorial_test.moc"
