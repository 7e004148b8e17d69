// Pause, Step, the speed factor, the time read-out and the driven-document mark, with a real
// bondsim-cli process on the other end of the pipe
#include <unistd.h>

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QMdiSubWindow>
#include <QProcess>
#include <QTest>
#include <memory>

#include "bondsim/ui/surface_format.h"
#include "driven_marker.h"
#include "main_window.h"
#include "pipe_controller.h"
#include "playback_menu.h"

using namespace bondsim::viewer;

namespace {

// generous: a loaded machine may be slow to start a process or to render
constexpr int kDeadline = 120000;  // ms

// the circle model (41 frames over 2 s at 20 fps) with the scene's probe paths
QString writeModel() {
  QFile in(DATA "/connected_circle.bgm");
  if (!in.open(QIODevice::ReadOnly)) return {};
  QByteArray model = in.readAll();
  model.replace("tool.x tool.y time", "base/tool.x base/tool.y time");
  const QString file = QString(BONDSIM_BINARY_DIR) + "/playback_pipe.bgm";
  QFile out(file);
  if (!out.open(QIODevice::WriteOnly)) return {};
  out.write(model);
  return file;
}

// bondsim-cli run --connect `channel`, lock-step, with a viewer timeout long enough for a pause
std::unique_ptr<QProcess> startSimulator(const QString& model, const QString& channel) {
  auto sim = std::make_unique<QProcess>();
  sim->setProcessChannelMode(QProcess::MergedChannels);
  sim->start(BONDSIM_CLI,
             {"run", model, "--connect", channel, "--pace", "fast", "--viewer-timeout", "600"});
  return sim;
}

}  // namespace

class PlaybackPipeTest : public QObject {
  Q_OBJECT

 private slots:
  void pauseHoldsTheSimulatorAndStepReleasesOneFrame() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QString error;
    QVERIFY2(window.openFile(DATA "/pipe_scene/Robots/base.xml", &error), qPrintable(error));
    QMdiSubWindow* docWindow = window.drivenMarker()->markedWindow();
    QVERIFY(docWindow == nullptr);
    const QString channel = QString("playback-%1").arg(getpid());
    QVERIFY2(window.pipe()->open(channel, &error), qPrintable(error));
    window.playback()->pauseAction()->trigger();
    QVERIFY(window.pipe()->isPaused());

    const QString model = writeModel();
    QVERIFY(!model.isEmpty());
    auto sim = startSimulator(model, channel);
    QVERIFY(sim->waitForStarted());
    // the hello is answered while paused; the frames are not
    QTRY_VERIFY_WITH_TIMEOUT(window.pipe()->isConnected(), kDeadline);
    QTRY_VERIFY_WITH_TIMEOUT(window.drivenMarker()->markedWindow() != nullptr, kDeadline);
    docWindow = window.drivenMarker()->markedWindow();
    QCOMPARE(docWindow->windowTitle(), QString("base.xml[*] - driven by connected_circle"));
    QVERIFY(!docWindow->windowIcon().isNull());
    QTest::qWait(500);
    QCOMPARE(window.pipe()->framesServed(), 0L);
    QCOMPARE(sim->state(), QProcess::Running);  // it waits for its first reply
    QCOMPARE(window.timeLabel()->text(), QString());

    // Step: exactly one frame each
    window.playback()->stepAction()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(window.pipe()->framesServed(), 1L, kDeadline);
    QCOMPARE(window.timeLabel()->text(), QString("t = 0.000 s  paused"));
    window.playback()->stepAction()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(window.pipe()->framesServed(), 2L, kDeadline);
    QCOMPARE(window.timeLabel()->text(), QString("t = 0.050 s  paused"));
    QTest::qWait(500);
    QCOMPARE(window.pipe()->framesServed(), 2L);
    QVERIFY(window.pipe()->isPaused());

    // resume: the rest of the run
    window.playback()->pauseAction()->trigger();
    QVERIFY(!window.pipe()->isPaused());
    // the event loop serves the pipe meanwhile
    QTRY_VERIFY_WITH_TIMEOUT(sim->state() == QProcess::NotRunning, kDeadline);
    const QByteArray said = sim->readAll();
    QVERIFY2(sim->exitCode() == 0, said.constData());
    QVERIFY2(said.contains("41 frames sent, 41 replies"), said.constData());
    QCOMPARE(window.pipe()->framesServed(), 41L);
    QVERIFY2(window.timeLabel()->text().startsWith("t = 2.000 s  "),
             qPrintable(window.timeLabel()->text()));
    QVERIFY2(window.timeLabel()->text().endsWith("\u00d7 real time"),
             qPrintable(window.timeLabel()->text()));
    // the session is over: the mark goes
    QTRY_VERIFY_WITH_TIMEOUT(window.drivenMarker()->markedWindow() == nullptr, kDeadline);
    QCOMPARE(docWindow->windowTitle(), QString("base.xml[*]"));
    window.pipe()->close();
  }

  void closingTheDrivenDocumentEndsTheSession() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QString error;
    QVERIFY2(window.openFile(DATA "/pipe_scene/Robots/base.xml", &error), qPrintable(error));
    const QString channel = QString("playclose-%1").arg(getpid());
    QVERIFY2(window.pipe()->open(channel, &error), qPrintable(error));
    window.playback()->pauseAction()->trigger();
    auto sim = startSimulator(writeModel(), channel);
    QVERIFY(sim->waitForStarted());
    QTRY_VERIFY_WITH_TIMEOUT(window.pipe()->isConnected(), kDeadline);
    QVERIFY(window.closeActive());
    // at once, not at the next frame (none comes while paused)
    QTRY_VERIFY_WITH_TIMEOUT(!window.pipe()->isConnected(), kDeadline);
    QVERIFY2(window.pipe()->statusText().contains("the document the simulator drove was closed"),
             qPrintable(window.pipe()->statusText()));
    QTRY_VERIFY_WITH_TIMEOUT(sim->state() == QProcess::NotRunning, kDeadline);
    const QByteArray said = sim->readAll();
    QVERIFY2(said.contains("viewer"), said.constData());
    QCOMPARE(window.pipe()->framesServed(), 0L);
    window.pipe()->close();
  }

  void aSpeedFactorPacesTheRun() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QString error;
    QVERIFY2(window.openFile(DATA "/pipe_scene/Robots/base.xml", &error), qPrintable(error));
    const QString channel = QString("playspeed-%1").arg(getpid());
    QVERIFY2(window.pipe()->open(channel, &error), qPrintable(error));
    // Speed > 0.5x
    QAction* half = nullptr;
    for (QAction* a : window.playback()->speedActions()) {
      if (a->data().toDouble() == 0.5) half = a;
    }
    QVERIFY(half != nullptr);
    QCOMPARE(half->text(), QString("0.5\u00d7"));
    half->trigger();
    QCOMPARE(window.pipe()->speed(), 0.5);

    auto sim = startSimulator(writeModel(), channel);
    QVERIFY(sim->waitForStarted());
    QElapsedTimer clock;
    clock.start();
    QTRY_VERIFY_WITH_TIMEOUT(sim->state() == QProcess::NotRunning, kDeadline);
    const QByteArray said = sim->readAll();
    QVERIFY2(sim->exitCode() == 0, said.constData());
    QCOMPARE(window.pipe()->framesServed(), 41L);
    // 2 s of simulated time at half speed take at least 4 s of wall time (less the first
    // frame's spacing, which the viewer learns from the second frame); a loaded machine only
    // adds to it
    QVERIFY2(clock.elapsed() >= 3800, qPrintable(QString::number(clock.elapsed())));
    // the read-out gives the factor over the last second of frames; it reads about 0.5, but no
    // bound on it holds under load (a frame shown late at the window's start makes the window
    // short: 0.52 beside stress-ng), so only its form is checked here and its arithmetic in
    // bondsim3d_playback_test's TimeReadout cases
    const QString text = window.timeLabel()->text();
    qInfo("half speed: 2 s simulated in %lld ms of wall time, read-out '%s'", clock.elapsed(),
          qPrintable(text));
    QVERIFY2(text.startsWith("t = 2.000 s  "), qPrintable(text));
    const double factor = text.section("  ", 1, 1).section("×", 0, 0).toDouble();
    QVERIFY2(factor > 0.0 && text.endsWith("\u00d7 real time"), qPrintable(text));
    window.pipe()->close();
  }
};

int main(int argc, char** argv) {
  bondsim::ui::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  PlaybackPipeTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "bondsim3d_playback_pipe_test.moc"
