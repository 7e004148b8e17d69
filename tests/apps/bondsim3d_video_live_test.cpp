// File > Start Video at the live view's size: the video is the live view's own frames (no second
// render), driven by a real bondsim-cli process; a view that stops matching falls back offscreen
#include <unistd.h>

#include <vtkRenderer.h>
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QTest>

#include "bondsim/render/rgb_image.h"
#include "bondsim/ui/surface_format.h"
#include "bondsim/ui/vtk_widget.h"
#include "main_window.h"
#include "pipe_controller.h"
#include "scene_document.h"
#include "scene_view.h"
#include "video_gui_helpers.h"
#include "video_probe.h"
#include "video_recording.h"

using bondsim::render::RgbImage;
using bondsim::viewer::MainWindow;
using bondsim::viewer::RecordingRequest;
using bondsim::viewer::RecordingSource;
using bondsim::viewer::VideoRecording;
namespace vt = bondsim::render::testing;
using bondsim::viewer::testing::pixelsOffBy;
using bondsim::viewer::testing::waitUntil;

namespace {

const QString kScene = BONDSIM_SOURCE_DIR "/tests/render/data/Robots/TraceCart.xml";
const QString kOut = BONDSIM_BINARY_DIR "/test-output/video-live";

QString writeModel(const QString& name) {
  return bondsim::viewer::testing::writeCartModel(kOut, name);
}

// a grab of the widget as an RgbImage (rows top to bottom)
RgbImage toRgb(const QImage& grabbed) {
  const QImage rgb = grabbed.convertToFormat(QImage::Format_RGB888);
  RgbImage image(rgb.width(), rgb.height());
  for (int y = 0; y < rgb.height(); ++y) {
    const uchar* row = rgb.constScanLine(y);
    std::copy(row, row + 3 * rgb.width(), image.bytes().begin() + 3L * y * rgb.width());
  }
  return image;
}

}  // namespace

class VideoLiveTest : public QObject {
  Q_OBJECT

  // a shown window with the cart scene, an open pipe and a view of even size in device pixels
  bool setUp(MainWindow& window, const QString& channel) {
    window.resize(640, 520);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window)) return false;
    QString error;
    if (!window.openFile(kScene, &error)) {
      qWarning("%s", qPrintable(error));
      return false;
    }
    QTest::qWait(50);
    const QSize view = window.activeView()->pixelSize();
    if (view.width() % 2 != 0 || view.height() % 2 != 0) {
      window.resize(window.width() + view.width() % 2, window.height() + view.height() % 2);
      QTest::qWait(50);
    }
    return window.pipe()->open(channel, &error);
  }

  // a request for the view's size with neither time stamp nor trace
  static RecordingRequest viewSized(MainWindow& window, const QString& file) {
    RecordingRequest r = window.defaultVideoRequest();
    r.file = file;
    r.width = window.activeView()->pixelSize().width();
    r.height = window.activeView()->pixelSize().height();
    r.crf = 18;
    r.timeStamp = false;
    r.traceProbe = -1;
    return r;
  }

  static bool start(MainWindow& window, const RecordingRequest& r) {
    QString error;
    const bool ok =
        window.videoRecording()->start(window.activeDocument(), window.activeView(), r, &error);
    if (!ok) qWarning("%s", qPrintable(error));
    return ok;
  }

  static bool run(QProcess& sim, const QString& model, const QString& channel, const char* pace) {
    sim.setProcessChannelMode(QProcess::MergedChannels);
    sim.start(BONDSIM_CLI,
              {"run", model, "--connect", channel, "--pace", pace, "--viewer-timeout", "60"});
    if (!sim.waitForStarted()) return false;
    return waitUntil([&] { return sim.state() == QProcess::NotRunning; }, 60000) &&
           sim.exitCode() == 0;
  }

 private slots:
  void initTestCase() {
    QDir(kOut).removeRecursively();
    QVERIFY(QDir().mkpath(kOut));
  }

  // a fast run at the view's size: one frame per simulator frame, the view's size, and the last
  // frame is what the live view shows of that state
  void aViewSizedVideoHoldsTheLiveViewsFrames() {
    MainWindow window;
    const QString channel = QString("guivideo-live-%1").arg(getpid());
    QVERIFY(setUp(window, channel));
    const QSize view = window.activeView()->pixelSize();
    const RecordingRequest r = viewSized(window, kOut + "/live.mp4");
    QVERIFY(VideoRecording::matchesLiveView(r, *window.activeView()));
    QVERIFY(start(window, r));
    QCOMPARE(window.videoRecording()->source(), RecordingSource::LiveView);

    QProcess sim;
    QVERIFY(run(sim, writeModel("live"), channel, "fast"));
    QVERIFY(sim.readAll().contains("41 frames sent, 41 replies"));
    QCOMPARE(window.videoRecording()->frames(), 41L);
    QCOMPARE(window.videoRecording()->liveFrames(), 41L);  // every one painted and read back
    QCOMPARE(window.videoRecording()->source(), RecordingSource::LiveView);
    window.endVideoAction()->trigger();
    QVERIFY(!window.videoRecording()->isRecording());

    const auto probe = vt::probeVideo(r.file.toStdString());
    QVERIFY2(probe.readable, probe.output.c_str());
    QCOMPARE(probe.frames, 41L);
    QCOMPARE(probe.width, view.width());
    QCOMPARE(probe.height, view.height());

    // the last frame (t = 2 s) against the live view's own picture of the same state
    // (a fresh render: the modified renderer keeps paintGL from showing the recorded frame)
    bondsim::ui::VtkWidget* vtk = window.activeView()->vtkWidget();
    vtk->renderer()->Modified();
    const RgbImage shown = toRgb(vtk->grabFramebuffer());
    QCOMPARE(shown.width(), view.width());
    QCOMPARE(shown.height(), view.height());
    const RgbImage last = vt::decodeFrame(r.file.toStdString(), 40);
    const auto diff = vt::compareImages(last, shown);
    qInfo("last frame vs live view: mean |difference| r %.2f g %.2f b %.2f", diff.red, diff.green,
          diff.blue);
    QVERIFY2(diff.worst() < 3.0, qPrintable(QString::number(diff.worst())));
    const int offLast = pixelsOffBy(last, shown, 40);
    // the first frame shows the cart elsewhere
    const int offFirst = pixelsOffBy(vt::decodeFrame(r.file.toStdString(), 0), shown, 40);
    qInfo("pixels off by more than 40: last frame %d, first frame %d", offLast, offFirst);
    // (H.264 smears a few pixels of the thin, saturated axes marker lines)
    QVERIFY(offLast <= shown.width() * shown.height() / 1000);
    QVERIFY(offFirst >= 60);
  }

  // a view resized mid-recording: the rest is rendered offscreen at the video's size, and still
  // every simulator frame is in the file
  void aResizedViewFallsBackOffscreen() {
    MainWindow window;
    const QString channel = QString("guivideo-live-resize-%1").arg(getpid());
    QVERIFY(setUp(window, channel));
    const QSize view = window.activeView()->pixelSize();
    const RecordingRequest r = viewSized(window, kOut + "/resized.mp4");
    QVERIFY(start(window, r));
    QCOMPARE(window.videoRecording()->source(), RecordingSource::LiveView);
    QProcess sim;
    sim.setProcessChannelMode(QProcess::MergedChannels);
    sim.start(BONDSIM_CLI, {"run", writeModel("resized"), "--connect", channel, "--pace",
                            "realtime", "--viewer-timeout", "60"});
    QVERIFY(sim.waitForStarted());
    QVERIFY(waitUntil([&] { return window.videoRecording()->frames() >= 8; }, 20000));
    QCOMPARE(window.videoRecording()->source(), RecordingSource::LiveView);
    window.resize(window.width() + 60, window.height() + 40);
    QVERIFY(waitUntil([&] { return sim.state() == QProcess::NotRunning; }, 60000));
    QVERIFY2(sim.exitCode() == 0, sim.readAll().constData());
    QVERIFY(window.activeView()->pixelSize() != view);
    QCOMPARE(window.videoRecording()->source(), RecordingSource::Offscreen);
    QCOMPARE(window.videoRecording()->frames(), 41L);
    const long live = window.videoRecording()->liveFrames();
    QVERIFY2(live >= 8 && live < 41, qPrintable(QString::number(live)));
    window.endVideoAction()->trigger();
    const auto probe = vt::probeVideo(r.file.toStdString());
    QVERIFY2(probe.readable, probe.output.c_str());
    QCOMPARE(probe.frames, 41L);
    QCOMPARE(probe.width, view.width());
    QCOMPARE(probe.height, view.height());
  }

  // the rule: the view's size, and the trace overlay showing what the view shows
  void theLiveViewIsUsedOnlyWhenItMatches() {
    MainWindow window;
    const QString channel = QString("guivideo-live-rule-%1").arg(getpid());
    QVERIFY(setUp(window, channel));
    const bondsim::viewer::SceneView& view = *window.activeView();
    RecordingRequest r = viewSized(window, kOut + "/rule.mp4");
    QVERIFY(VideoRecording::matchesLiveView(r, view));
    r.width += 2;  // another size
    QVERIFY(!VideoRecording::matchesLiveView(r, view));
    r = viewSized(window, kOut + "/rule.mp4");
    r.traceProbe = 0;  // a trace the view does not show
    QVERIFY(!VideoRecording::matchesLiveView(r, view));
    window.showTraceAction()->setChecked(true);
    QCOMPARE(view.traceProbe(), 0);
    QVERIFY(VideoRecording::matchesLiveView(r, view));  // both trace probe 0
    r.traceProbe = -1;  // the view shows a trace the video should not have
    QVERIFY(!VideoRecording::matchesLiveView(r, view));
    // Start Video picks the path by the rule
    QVERIFY(start(window, r));
    QCOMPARE(window.videoRecording()->source(), RecordingSource::Offscreen);
    QVERIFY(window.videoRecording()->stop());
    r.traceProbe = 0;
    QVERIFY(start(window, r));
    QCOMPARE(window.videoRecording()->source(), RecordingSource::LiveView);
    QVERIFY(window.videoRecording()->stop());
  }
};

int main(int argc, char** argv) {
  bondsim::ui::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  VideoLiveTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "bondsim3d_video_live_test.moc"
