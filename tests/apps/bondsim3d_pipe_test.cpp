// the viewer window's Open Pipe, driven by a real bondsim-cli process
#include <unistd.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QTest>
#include <cmath>

#include "bondsim/ui/surface_format.h"
#include "main_window.h"
#include "pipe_controller.h"
#include "scene_document.h"

using bondsim::viewer::MainWindow;

class PipeTest : public QObject {
  Q_OBJECT

 private slots:
  void aSimulatorMovesTheActiveScene() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QString error;
    QVERIFY2(window.openFile(DATA "/pipe_scene/Robots/base.xml", &error), qPrintable(error));
    const QString channel = QString("guipipe-%1").arg(getpid());
    QVERIFY2(window.pipe()->open(channel, &error), qPrintable(error));
    QVERIFY(window.pipe()->statusText().contains("waiting for a simulator"));

    // the circle model with the scene's probe paths
    QFile in(DATA "/connected_circle.bgm");
    QVERIFY(in.open(QIODevice::ReadOnly));
    QByteArray model = in.readAll();
    model.replace("tool.x tool.y time", "base/tool.x base/tool.y time");
    const QString file = QString(BONDSIM_BINARY_DIR) + "/guipipe.bgm";
    QFile out(file);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(model);
    out.close();

    QProcess sim;
    sim.setProcessChannelMode(QProcess::MergedChannels);
    sim.start(BONDSIM_CLI,
              {"run", file, "--connect", channel, "--pace", "fast", "--viewer-timeout", "60"});
    QVERIFY(sim.waitForStarted());
    // the event loop serves the pipe while the simulator runs
    QElapsedTimer clock;
    clock.start();
    while (sim.state() != QProcess::NotRunning && clock.elapsed() < 30000) QTest::qWait(20);
    QCOMPARE(sim.exitCode(), 0);
    QVERIFY2(sim.readAll().contains("41 frames sent, 41 replies"), "not every frame was answered");
    QCOMPARE(window.pipe()->framesServed(), 41L);
    QVERIFY2(window.pipe()->statusText().contains("closed the session after 41 frames"),
             qPrintable(window.pipe()->statusText()));

    // the last frame (t = 2 s) left the cart at (cos 2, sin 2)
    const auto probes = window.activeDocument()->probes();
    QVERIFY(!probes.empty());
    QCOMPARE(QString::fromStdString(probes[0].path), QString("base/tool"));
    QVERIFY(std::abs(probes[0].world.x - std::cos(2.0)) < 1e-6);
    QVERIFY(std::abs(probes[0].world.y - std::sin(2.0)) < 1e-6);

    window.pipe()->close();
    QCOMPARE(window.pipe()->statusText(), QString("Pipe closed"));
  }
};

int main(int argc, char** argv) {
  bondsim::ui::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  PipeTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "bondsim3d_pipe_test.moc"
