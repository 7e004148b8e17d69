// File > Start Video / End Video in the viewer window, driven by a real bondsim-cli process
#include <unistd.h>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QProcess>
#include <QSpinBox>
#include <QTest>
#include <cmath>
#include <filesystem>

#include "bondsim/render/camera_view.h"
#include "bondsim/render/rgb_image.h"
#include "bondsim/render/scene_recorder.h"
#include "bondsim/ui/surface_format.h"
#include "bondsim/ui/vtk_widget.h"
#include "main_window.h"
#include "pipe_controller.h"
#include "scene_document.h"
#include "scene_view.h"
#include "video_dialog.h"
#include "video_gui_helpers.h"
#include "video_probe.h"
#include "video_recording.h"

using bondsim::render::RgbImage;
using bondsim::viewer::MainWindow;
using bondsim::viewer::RecordingRequest;
namespace vt = bondsim::render::testing;
using bondsim::viewer::testing::pixelsOffBy;
using bondsim::viewer::testing::waitUntil;

namespace {

const QString kScene = BONDSIM_SOURCE_DIR "/tests/render/data/Robots/TraceCart.xml";
const QString kOut = BONDSIM_BINARY_DIR "/test-output/video-gui";
// how long any wait for an event may take: generous, so that only a hang reaches it, ms
constexpr int kPatience = 300000;

QString writeModel(const QString& name) {
  return bondsim::viewer::testing::writeCartModel(kOut, name);
}

// clearly the trace's red
bool isTraceRed(int r, int g, int b) {
  return r > 150 && g < 90 && b < 90;
}

int redPixels(const RgbImage& image) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const auto c = image.pixel(x, y);
      if (isTraceRed(c.r, c.g, c.b)) ++n;
    }
  }
  return n;
}

// the live view's red outside the axes marker (its x axis is red) in the lower-left corner
int redPixelsBesideTheAxes(const QImage& image) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      if (x < image.width() / 5 && y > image.height() * 4 / 5) continue;
      const QColor c = image.pixelColor(x, y);
      if (isTraceRed(c.red(), c.green(), c.blue())) ++n;
    }
  }
  return n;
}

// the headless viewer's screenshot of the cart at angle t on the circle (the model's state at t)
RgbImage headlessScreenshot(double t, int width, int height, const QString& png) {
  QProcess p;
  p.setProcessChannelMode(QProcess::MergedChannels);
  auto set = [](const char* joint, double v) {
    return QString("%1=%2").arg(joint).arg(v, 0, 'g', 17);
  };
  p.start(BONDSIM3D, {"--screenshot", png, "--size", QString("%1x%2").arg(width).arg(height),
                      "--set", set("TraceCart/x", std::cos(t)), "--set",
                      set("TraceCart/y", std::sin(t)), "--set", set("TraceCart/theta", t), kScene});
  if (!p.waitForFinished(kPatience) || p.exitCode() != 0) {
    qWarning("bondsim3d --screenshot failed: %s", p.readAll().constData());
    return {};
  }
  return bondsim::render::readPng(png.toStdString());
}

}  // namespace

class VideoRecordTest : public QObject {
  Q_OBJECT

  // a shown window with the cart scene and an open pipe
  bool setUp(MainWindow& window, const QString& channel) {
    window.show();
    if (!QTest::qWaitForWindowExposed(&window)) return false;
    QString error;
    if (!window.openFile(kScene, &error)) {
      qWarning("%s", qPrintable(error));
      return false;
    }
    return window.pipe()->open(channel, &error);
  }

  // a recording request made from the defaults
  static void ask(MainWindow& window, RecordingRequest wanted) {
    window.setVideoQuestion(
        [wanted](const RecordingRequest&, const QStringList&) -> std::optional<RecordingRequest> {
          return wanted;
        });
  }

  // starts a fast run of the circle model (41 frames, t = 0 ... 2 s) and waits for its end; the
  // deadline is generous, as a loaded machine renders slowly, so that only a hang reaches it
  static bool runFast(QProcess& sim, const QString& model, const QString& channel) {
    sim.setProcessChannelMode(QProcess::MergedChannels);
    // a loaded machine may take more than the default 0.75 s to render and answer a frame
    sim.start(BONDSIM_CLI,
              {"run", model, "--connect", channel, "--pace", "fast", "--viewer-timeout", "60"});
    if (!sim.waitForStarted(kPatience)) return false;
    if (!waitUntil([&] { return sim.state() == QProcess::NotRunning; }, kPatience)) {
      qWarning("the fast run did not end within %d ms", kPatience);
      return false;
    }
    if (sim.exitCode() != 0) qWarning("the fast run failed: %s", sim.readAll().constData());
    return sim.exitCode() == 0;
  }

 private slots:
  void initTestCase() {
    QDir(kOut).removeRecursively();
    QVERIFY(QDir().mkpath(kOut));
  }

  // a whole run recorded through the menu: h264, every frame, frames/fps seconds, the size,
  // and the last frame is the headless viewer's screenshot of the same state
  void aRunIsRecordedFrameForFrame() {
    MainWindow window;
    const QString channel = QString("guivideo-%1").arg(getpid());
    QVERIFY(setUp(window, channel));
    QVERIFY(window.startVideoAction()->isEnabled());
    QVERIFY(!window.endVideoAction()->isEnabled());
    QVERIFY(!window.recordingLabel()->isVisible());

    // the defaults: the view's size, 20 fps with no simulator, the view's probe
    const RecordingRequest defaults = window.defaultVideoRequest();
    const QSize view = window.activeView()->pixelSize();
    QCOMPARE(defaults.width, view.width());
    QCOMPARE(defaults.height, view.height());
    QCOMPARE(defaults.fps, 20);
    QCOMPARE(defaults.traceProbe, 0);

    RecordingRequest wanted = defaults;
    wanted.file = kOut + "/run.mp4";
    wanted.width = 320;
    wanted.height = 240;
    wanted.crf = 18;
    wanted.timeStamp = false;
    wanted.traceProbe = -1;
    ask(window, wanted);
    window.startVideoAction()->trigger();
    QVERIFY(window.videoRecording()->isRecording());
    QVERIFY(!window.startVideoAction()->isEnabled());
    QVERIFY(window.endVideoAction()->isEnabled());
    QVERIFY(window.recordingLabel()->isVisible());
    QVERIFY2(window.recordingLabel()->text().contains("\u25cf REC"),
             qPrintable(window.recordingLabel()->text()));
    QVERIFY(window.recordingLabel()->text().contains("(paused) 0 frames"));

    QProcess sim;
    QVERIFY(runFast(sim, writeModel("run"), channel));
    QVERIFY(sim.readAll().contains("41 frames sent, 41 replies"));
    QCOMPARE(window.videoRecording()->frames(), 41L);
    // the simulator left: paused, and the open file already plays every frame
    QVERIFY(waitUntil([&] { return window.videoRecording()->isPaused(); }, kPatience));
    QVERIFY2(window.recordingLabel()->text().contains("(paused) 41 frames"),
             qPrintable(window.recordingLabel()->text()));
    QCOMPARE(vt::probeVideo(wanted.file.toStdString()).frames, 41L);

    window.endVideoAction()->trigger();
    QVERIFY(!window.videoRecording()->isRecording());
    QVERIFY(!window.recordingLabel()->isVisible());
    QVERIFY(window.startVideoAction()->isEnabled());
    QVERIFY(!window.endVideoAction()->isEnabled());

    const auto probe = vt::probeVideo(wanted.file.toStdString());
    QVERIFY2(probe.readable, probe.output.c_str());
    QCOMPARE(QString::fromStdString(probe.codec), QString("h264"));
    QCOMPARE(probe.frames, 41L);
    QCOMPARE(QString::fromStdString(probe.frameRate), QString("20/1"));
    QVERIFY2(std::abs(probe.duration - 41.0 / 20.0) < 1.0 / 20.0,
             qPrintable(QString::number(probe.duration)));
    QCOMPARE(probe.width, 320);
    QCOMPARE(probe.height, 240);

    // the last frame (t = 2 s) against a screenshot of that state
    const RgbImage shot = headlessScreenshot(2.0, 320, 240, kOut + "/run_t2.png");
    QCOMPARE(shot.width(), 320);
    const RgbImage last = vt::decodeFrame(wanted.file.toStdString(), 40);
    const auto diff = vt::compareImages(last, shot);
    qInfo("last frame vs screenshot: mean |difference| r %.2f g %.2f b %.2f", diff.red, diff.green,
          diff.blue);
    QVERIFY2(diff.worst() < 6.0, qPrintable(QString::number(diff.worst())));
    // pixels far off: hardly any in the last frame, the moved cart (two places) in the first
    const RgbImage first = vt::decodeFrame(wanted.file.toStdString(), 0);
    const int offLast = pixelsOffBy(last, shot, 40);
    const int offFirst = pixelsOffBy(first, shot, 40);
    qInfo("pixels off by more than 40: last frame %d, first frame %d", offLast, offFirst);
    QVERIFY(offLast <= 20);
    QVERIFY(offFirst >= 60);
  }

  // End Video while the simulator still runs: a playable file with the frames received so far,
  // recorded at the simulator's frame rate
  void endVideoInMidRunLeavesAPlayableFile() {
    MainWindow window;
    const QString channel = QString("guivideo-mid-%1").arg(getpid());
    QVERIFY(setUp(window, channel));
    QProcess sim;
    sim.setProcessChannelMode(QProcess::MergedChannels);
    // a realtime run far longer than the test (killed at its end): it is surely still running
    sim.start(BONDSIM_CLI, {"run", writeModel("midrun"), "--connect", channel, "--pace", "realtime",
                            "--fps", "25", "--t-end", "3600", "--viewer-timeout", "60"});
    QVERIFY(sim.waitForStarted(kPatience));
    QVERIFY(waitUntil([&] { return window.pipe()->frameRate() == 25; }, kPatience));
    QCOMPARE(window.defaultVideoRequest().fps, 25);

    RecordingRequest wanted = window.defaultVideoRequest();
    wanted.file = kOut + "/midrun.mp4";
    wanted.width = 256;
    wanted.height = 192;
    ask(window, wanted);
    window.startVideoAction()->trigger();
    QVERIFY(window.videoRecording()->isRecording());
    QVERIFY(!window.videoRecording()->isPaused());
    QVERIFY(waitUntil([&] { return window.videoRecording()->frames() >= 12; }, kPatience));
    QVERIFY2(window.recordingLabel()->text().contains(
                 QString("REC</span> %1 frames").arg(window.videoRecording()->frames())),
             qPrintable(window.recordingLabel()->text()));
    const long served = window.pipe()->framesServed();
    window.endVideoAction()->trigger();
    const long recorded = window.videoRecording()->frames();
    QVERIFY(sim.state() != QProcess::NotRunning);  // mid-run
    QVERIFY(recorded >= 12 && recorded <= served);

    const auto probe = vt::probeVideo(wanted.file.toStdString());
    QVERIFY2(probe.readable, probe.output.c_str());
    QCOMPARE(QString::fromStdString(probe.codec), QString("h264"));
    QCOMPARE(probe.frames, recorded);
    QCOMPARE(QString::fromStdString(probe.frameRate), QString("25/1"));
    QVERIFY(std::abs(probe.duration - recorded / 25.0) < 1.0 / 25.0);
    QCOMPARE(probe.width, 256);
    QCOMPARE(probe.height, 192);
    // later frames are not recorded
    const long servedThen = window.pipe()->framesServed();
    QVERIFY(waitUntil([&] { return window.pipe()->framesServed() > servedThen + 5; }, kPatience));
    QCOMPARE(window.videoRecording()->frames(), recorded);
    sim.kill();
    sim.waitForFinished();
  }

  // a simulator killed mid-run pauses the recording; the open file plays every frame received,
  // and End Video later finishes it with the same frames
  void aKilledSimulatorLeavesAPlayableFile() {
    MainWindow window;
    const QString channel = QString("guivideo-kill-%1").arg(getpid());
    QVERIFY(setUp(window, channel));
    RecordingRequest wanted = window.defaultVideoRequest();
    wanted.file = kOut + "/killed.mp4";
    wanted.width = 200;
    wanted.height = 150;
    ask(window, wanted);
    window.startVideoAction()->trigger();
    QProcess sim;
    sim.start(BONDSIM_CLI, {"run", writeModel("killed"), "--connect", channel, "--pace", "realtime",
                            "--t-end", "3600", "--viewer-timeout", "60"});
    QVERIFY(sim.waitForStarted(kPatience));
    QVERIFY(waitUntil([&] { return window.videoRecording()->frames() >= 15; }, kPatience));
    QVERIFY(!window.videoRecording()->isPaused());
    sim.kill();  // SIGKILL: no bye
    sim.waitForFinished();
    QVERIFY(waitUntil([&] { return window.videoRecording()->isPaused(); }, kPatience));
    const long recorded = window.videoRecording()->frames();
    QCOMPARE(recorded, window.pipe()->framesServed());
    QVERIFY(window.recordingLabel()->text().contains(QString("(paused) %1 frames").arg(recorded)));
    const auto paused = vt::probeVideo(wanted.file.toStdString());
    QVERIFY2(paused.readable, paused.output.c_str());
    QCOMPARE(paused.frames, recorded);
    window.endVideoAction()->trigger();
    const auto done = vt::probeVideo(wanted.file.toStdString());
    QCOMPARE(done.frames, recorded);
    QVERIFY(std::abs(done.duration - recorded / 20.0) < 1.0 / 20.0);
  }

  // the time stamp and the probe's path: in the file when switched on, in the live view with
  // View > Show Probe Trace
  void overlaysShowTimeAndPath() {
    MainWindow window;
    const QString channel = QString("guivideo-overlay-%1").arg(getpid());
    QVERIFY(setUp(window, channel));
    window.showTraceAction()->setChecked(true);
    RecordingRequest wanted = window.defaultVideoRequest();
    wanted.file = kOut + "/overlays.mp4";
    wanted.width = 320;
    wanted.height = 240;
    wanted.timeStamp = true;
    wanted.traceProbe = 0;  // TraceCart/center
    ask(window, wanted);
    window.startVideoAction()->trigger();
    QVERIFY(window.videoRecording()->isRecording());
    QProcess sim;
    QVERIFY(runFast(sim, writeModel("overlays"), channel));
    QCOMPARE(window.videoRecording()->recorder()->trace().size(), 41u);
    QCOMPARE(window.activeView()->trace().size(), 41u);
    window.endVideoAction()->trigger();

    const RgbImage last = vt::decodeFrame(wanted.file.toStdString(), 40);
    const RgbImage plain = headlessScreenshot(2.0, 320, 240, kOut + "/overlays_t2.png");
    QCOMPARE(plain.width(), 320);
    // the path: red in the video, none in the plain screenshot
    QVERIFY2(redPixels(last) > 150, qPrintable(QString::number(redPixels(last))));
    QCOMPARE(redPixels(plain), 0);
    // "t = 2.00 s" on a black box in the top-left corner (scale 2 at 240 px)
    QVERIFY(last.pixel(5, 5).r < 30 && last.pixel(5, 5).g < 30);
    QVERIFY(plain.pixel(5, 5).r > 150);
    int white = 0;
    for (int y = 4; y < 20; ++y) {
      for (int x = 4; x < 120; ++x) white += last.pixel(x, y).g > 200 ? 1 : 0;
    }
    QVERIFY2(white > 40, qPrintable(QString::number(white)));

    // the live view draws the same path while Show Probe Trace is on
    bondsim::ui::VtkWidget* vtk = window.activeView()->vtkWidget();
    const QImage shown = vtk->grabFramebuffer();
    QVERIFY2(redPixelsBesideTheAxes(shown) > 150,
             qPrintable(QString::number(redPixelsBesideTheAxes(shown))));
    window.showTraceAction()->setChecked(false);
    QCOMPARE(redPixelsBesideTheAxes(vtk->grabFramebuffer()), 0);
  }

  // the pictures of docs/viewer.md and docs/video.md, taken by the app of itself while it records
  // the Robotino run; only with BONDSIM_DOC_IMAGES=<folder> (it takes a few minutes)
  void docImagesOfARobotinoRecording() {
    const QString folder = qEnvironmentVariable("BONDSIM_DOC_IMAGES");
    if (folder.isEmpty()) QSKIP("set BONDSIM_DOC_IMAGES=<folder> to make the doc images");
    MainWindow window;
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QString error;
    QVERIFY2(window.openFile(BONDSIM_SOURCE_DIR "/models/robotino/Projects/Robotino.xml", &error),
             qPrintable(error));
    const QString channel = QString("guivideo-doc-%1").arg(getpid());
    QVERIFY(window.pipe()->open(channel, &error));
    window.activeView()->setCameraView(bondsim::render::CameraView::Iso, 1.8);
    window.showTraceAction()->setChecked(true);
    RecordingRequest r = window.defaultVideoRequest();
    r.file = kOut + "/robotino.mp4";
    r.width = 1280;
    r.height = 720;
    r.traceProbe = window.activeView()->traceProbe();
    ask(window, r);
    window.startVideoAction()->trigger();
    QVERIFY(window.videoRecording()->isRecording());
    QProcess sim;
    sim.setProcessChannelMode(QProcess::MergedChannels);
    sim.start(BONDSIM_CLI, {"run", BONDSIM_SOURCE_DIR "/models/robotino/robotino.bgm",
                            "--suppress-alg", "--connect", channel, "--pace", "fast", "--fps", "20",
                            "--t-end", "50", "--viewer-timeout", "60"});
    QVERIFY(sim.waitForStarted());
    QVERIFY(waitUntil([&] { return sim.state() == QProcess::NotRunning; }, 900000));
    QCOMPARE(sim.exitCode(), 0);
    QTest::qWait(300);
    QVERIFY(window.grab().toImage().save(folder + "/viewer_recording.png"));
    const long frames = window.videoRecording()->frames();
    window.endVideoAction()->trigger();
    QTest::qWait(300);
    QVERIFY(window.grab().toImage().save(folder + "/viewer_recording_ended.png"));
    const RgbImage last = vt::decodeFrame(r.file.toStdString(), static_cast<int>(frames) - 1);
    bondsim::render::writePng(last, (folder + "/video_robotino_frame.png").toStdString());
  }

  // the dialog: defaults filled in, sizes parsed, bad input explained
  void theDialogOffersTheViewSizeAndTheProbes() {
    RecordingRequest defaults;
    defaults.file = "/tmp/x.mp4";
    defaults.width = 860;
    defaults.height = 700;
    defaults.fps = 25;
    defaults.traceProbe = 1;
    bondsim::viewer::StartVideoDialog dialog(defaults, QSize(860, 700), {"A/one", "A/two"});
    QCOMPARE(dialog.sizeBox()->currentText(), QString("860x700 (view)"));
    QCOMPARE(dialog.fpsBox()->value(), 25);
    QCOMPARE(dialog.presetBox()->currentText(), QString("ultrafast"));
    QVERIFY(dialog.timeStampBox()->isChecked());
    QVERIFY(dialog.traceBox()->isChecked());
    QCOMPARE(dialog.probeBox()->currentText(), QString("A/two"));
    auto r = dialog.request();
    QVERIFY(r.has_value());
    QCOMPARE(r->width, 860);
    QCOMPARE(r->traceProbe, 1);
    dialog.sizeBox()->setCurrentText("1280x720");
    dialog.traceBox()->setChecked(false);
    QVERIFY(!dialog.probeBox()->isEnabled());
    r = dialog.request();
    QCOMPARE(r->width, 1280);
    QCOMPARE(r->height, 720);
    QCOMPARE(r->traceProbe, -1);
    dialog.sizeBox()->setCurrentText("big");
    QString error;
    QVERIFY(!dialog.request(&error).has_value());
    QVERIFY2(error.contains("'big' is not WxH"), qPrintable(error));
    dialog.sizeBox()->setCurrentText("640x480");
    dialog.fileEdit()->clear();
    QVERIFY(!dialog.request(&error).has_value());
    QCOMPARE(error, QString("Choose an output file."));
    QVERIFY(!bondsim::viewer::parseVideoSize("8x8").has_value());
    QCOMPARE(*bondsim::viewer::parseVideoSize(" 320 x 240"), QSize(320, 240));
  }

  // a file that cannot be written is refused with its name, and nothing records
  void anUnwritableFileIsRefused() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QString error;
    QVERIFY(window.openFile(kScene, &error));
    RecordingRequest r = window.defaultVideoRequest();
    r.file = "/nonexistent-folder/x.mp4";
    QVERIFY(
        !window.videoRecording()->start(window.activeDocument(), window.activeView(), r, &error));
    QVERIFY2(error.contains("/nonexistent-folder/x.mp4"), qPrintable(error));
    QVERIFY(!window.videoRecording()->isRecording());
    r.file = kOut + "/probe.mp4";
    r.traceProbe = 5;
    QVERIFY(
        !window.videoRecording()->start(window.activeDocument(), window.activeView(), r, &error));
    QVERIFY2(error.contains("probe 5 cannot be traced"), qPrintable(error));
    // with no document at all
    MainWindow empty;
    QVERIFY(!empty.videoRecording()->start(nullptr, nullptr, r, &error));
    QVERIFY2(error.contains("no 3D scene to record"), qPrintable(error));
  }

  // closing the window in the middle of a recording finishes the file
  void closingTheWindowFinishesTheFile() {
    const QString file = kOut + "/closed.mp4";
    {
      MainWindow window;
      const QString channel = QString("guivideo-close-%1").arg(getpid());
      QVERIFY(setUp(window, channel));
      RecordingRequest r = window.defaultVideoRequest();
      r.file = file;
      r.width = 160;
      r.height = 120;
      ask(window, r);
      window.startVideoAction()->trigger();
      QProcess sim;
      QVERIFY(runFast(sim, writeModel("closed"), channel));
      QVERIFY(window.close());
      QVERIFY(!window.videoRecording()->isRecording());
    }
    const auto probe = vt::probeVideo(file.toStdString());
    QVERIFY2(probe.readable, probe.output.c_str());
    QCOMPARE(probe.frames, 41L);
  }
};

int main(int argc, char** argv) {
  bondsim::ui::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  VideoRecordTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "bondsim3d_video_record_test.moc"
