// the modeller's Run dialog with "Connect to the 3D viewer": a real `bondsim3d --serve` process
// answers every frame, Stop says bye, and no viewer is a clear error
#include <unistd.h>

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFile>
#include <QLineEdit>
#include <QProcess>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStatusBar>
#include <QTest>
#include <QTimer>
#include <cmath>

#include "bondsim/ipc/channel_name.h"
#include "bondsim/ui/plot_widget.h"
#include "document_tab.h"
#include "model_document.h"
#include "modeller_window.h"
#include "plot_panel.h"
#include "run_dialog.h"
#include "run_panel.h"

using namespace bondsim::modeller;

namespace {

const QString kData = BONDSIM_SOURCE_DIR "/tests/apps/data/";

// the circle model with the real scene's probe paths, written next to the build
QString circleModel(const QString& name) {
  QFile in(kData + "connected_circle.bgm");
  if (!in.open(QIODevice::ReadOnly)) return {};
  QByteArray model = in.readAll();
  model.replace("tool.x tool.y time", "base/tool.x base/tool.y time");
  const QString file = QString(BONDSIM_BINARY_DIR) + "/" + name + ".bgm";
  QFile out(file);
  if (!out.open(QIODevice::WriteOnly)) return {};
  out.write(model);
  return file;
}

QString channel(const QString& test) {
  return QString("guiconnect-%1-%2").arg(test).arg(getpid());
}

// a headless viewer serving `name` for one session
void startViewer(QProcess& viewer, const QString& name) {
  viewer.setProcessChannelMode(QProcess::MergedChannels);
  viewer.start(BONDSIM3D, {"--serve", name, "--sessions", "1", "--size", "320x240",
                           kData + "pipe_scene/Robots/base.xml"});
}

// fills the Run dialog once it is open, then presses OK
void fillRunDialog(const QString& pipe, int fps, bool fast, const QString& end = {},
                   bool continueWithoutViewer = false) {
  QTimer::singleShot(0, [=] {
    auto* dialog = qobject_cast<RunDialog*>(QApplication::activeModalWidget());
    if (dialog == nullptr) return;
    if (!end.isEmpty()) dialog->field("end")->setText(end);
    dialog->viewerBox()->setChecked(true);
    dialog->field("channel")->setText(pipe);
    dialog->fpsBox()->setValue(fps);
    dialog->paceBox()->setCurrentIndex(fast ? 1 : 0);
    dialog->lossBox()->setCurrentIndex(continueWithoutViewer ? 1 : 0);
    dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
  });
}

bool anyContains(const QSignalSpy& spy, const QString& text) {
  for (const auto& args : spy)
    if (args.at(0).toString().contains(text)) return true;
  return false;
}

}  // namespace

class ModellerConnectTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase() {
    QCoreApplication::setOrganizationName("BondSimTest");
    QCoreApplication::setApplicationName("bondsim_connect_test");
    QSettings().remove("run");
  }

  // connect checked, 20 FPS, fast: every frame is answered and the reply comes back one frame
  // later as the ipc block's outputs
  void everyFrameIsAnsweredByTheViewer() {
    const QString pipe = channel("fast");
    QProcess viewer;
    startViewer(viewer, pipe);
    QVERIFY(viewer.waitForStarted());
    ModellerWindow window;
    window.show();
    QVERIFY(window.openFile(circleModel(pipe)));
    QSignalSpy status(window.statusBar(), &QStatusBar::messageChanged);
    fillRunDialog(pipe, 20, true);
    window.action("run")->trigger();
    QVERIFY(window.runPanel()->isRunning());
    QTRY_VERIFY_WITH_TIMEOUT(!window.runPanel()->isRunning(), 60000);
    const QString summary = window.runPanel()->summary();
    QVERIFY2(summary.startsWith("Run finished"), qPrintable(summary));
    QVERIFY2(summary.contains("viewer: 41 frames sent, 41 replies, 0 skipped"),
             qPrintable(summary));
    QVERIFY(anyContains(status, "Connecting to the viewer on pipe '" + pipe + "' ..."));
    QVERIFY2(anyContains(status, "Connected to viewer '" + pipe + "' at 20 FPS, fast pacing"),
             qPrintable(window.runPanel()->linkState()));
    QVERIFY2(window.runPanel()->linkState().startsWith("Viewer session on pipe '" + pipe +
                                                       "' closed: 41 frames sent, 41 replies"),
             qPrintable(window.runPanel()->linkState()));

    // the viewer saw 41 frames and a bye
    QTRY_VERIFY_WITH_TIMEOUT(viewer.state() == QProcess::NotRunning, 30000);
    QCOMPARE(viewer.exitCode(), 0);
    const QString log = QString::fromUtf8(viewer.readAll());
    QVERIFY2(log.contains("served 41 frames"), qPrintable(log));
    QVERIFY2(log.contains("closed the session after 41 frames"), qPrintable(log));

    // the probe sits on the moving frame's origin: row k holds what the model sent at row k - 1
    const auto& sent = window.plotPanel()->plot("Pipe")->data().series;
    const auto& back = window.plotPanel()->plot("Back")->data().series;
    QCOMPARE(sent.size(), std::size_t(3));
    QCOMPARE(back.size(), std::size_t(3));
    QCOMPARE(back[0].name, std::string("Back.tx"));
    QCOMPARE(sent[0].name, std::string("Pipe.x"));
    QCOMPARE(back[0].y.size(), std::size_t(41));
    QCOMPARE(sent[0].y.size(), std::size_t(41));
    QCOMPARE(back[0].y[0], 0.0);  // nothing has come back yet
    for (std::size_t k = 1; k < 41; ++k) {
      QVERIFY2(std::abs(back[0].y[k] - sent[0].y[k - 1]) < 1e-12, qPrintable(QString::number(k)));
      QVERIFY2(std::abs(back[1].y[k] - sent[1].y[k - 1]) < 1e-12, qPrintable(QString::number(k)));
      // the time stamp is the frame time of the row before
      QVERIFY2(std::abs(back[2].y[k] - sent[0].x[k - 1]) < 1e-12, qPrintable(QString::number(k)));
    }
    QVERIFY(std::abs(sent[0].y[40] - std::cos(2.0)) < 1e-6);
  }

  // frames finer than the output interval: the solver runs on both grids, the plots and the row
  // count keep the output grid
  void framesFinerThanTheOutputGrid() {
    const QString pipe = channel("fine");
    QProcess viewer;
    startViewer(viewer, pipe);
    QVERIFY(viewer.waitForStarted());
    ModellerWindow window;
    QVERIFY(window.openFile(circleModel(pipe)));
    RunChoice choice;
    choice.run = window.currentTab()->document()->model().run;
    choice.run.outputInterval = 0.1;
    choice.connectToViewer = true;
    choice.channel = pipe.toStdString();
    choice.framesPerSecond = 20;
    choice.pace = bondsim::ipc::PacingMode::Fast;
    QVERIFY(window.run(choice));
    QTRY_VERIFY_WITH_TIMEOUT(!window.runPanel()->isRunning(), 60000);
    const QString summary = window.runPanel()->summary();
    QVERIFY2(summary.startsWith("Run finished: final time 2 s, 21 output rows"),
             qPrintable(summary));
    QVERIFY2(summary.contains("viewer: 41 frames sent, 41 replies"), qPrintable(summary));
    QCOMPARE(window.plotPanel()->plot("Back")->data().series[0].x.size(), std::size_t(21));
    QTRY_VERIFY_WITH_TIMEOUT(viewer.state() == QProcess::NotRunning, 30000);
    QCOMPARE(viewer.exitCode(), 0);
  }

  // Stop in mid-run (realtime pacing) closes the link with a bye: the viewer ends its session
  void stopSaysByeToTheViewer() {
    const QString pipe = channel("stop");
    QProcess viewer;
    startViewer(viewer, pipe);
    QVERIFY(viewer.waitForStarted());
    ModellerWindow window;
    window.show();
    QVERIFY(window.openFile(circleModel(pipe)));
    fillRunDialog(pipe, 20, false, "30");
    window.action("run")->trigger();
    QVERIFY(window.runPanel()->isRunning());
    QTRY_VERIFY_WITH_TIMEOUT(window.runPanel()->linkState().startsWith("Connected to viewer"),
                             30000);
    QVERIFY(window.runPanel()->linkState().contains("realtime pacing"));
    QTest::qWait(600);
    window.action("stop")->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(!window.runPanel()->isRunning(), 30000);
    QVERIFY2(window.runPanel()->summary().contains("(stopped)"),
             qPrintable(window.runPanel()->summary()));
    QVERIFY2(window.runPanel()->linkState().contains("closed"),
             qPrintable(window.runPanel()->linkState()));
    QTRY_VERIFY_WITH_TIMEOUT(viewer.state() == QProcess::NotRunning, 30000);
    QCOMPARE(viewer.exitCode(), 0);
    const QString log = QString::fromUtf8(viewer.readAll());
    QVERIFY2(log.contains("closed the session after"), qPrintable(log));
    QVERIFY2(!log.contains("lost") && !log.contains("died"), qPrintable(log));
  }

  // a viewer killed in mid-run: the run stops (the default) or goes on without it
  void killedViewerStopsOrIsSurvived() {
    for (const bool goOn : {false, true}) {
      const QString pipe = channel(goOn ? "kill-continue" : "kill-stop");
      QProcess viewer;
      startViewer(viewer, pipe);
      QVERIFY(viewer.waitForStarted());
      ModellerWindow window;
      window.show();
      QVERIFY(window.openFile(circleModel(pipe)));
      fillRunDialog(pipe, 20, false, "3", goOn);
      window.action("run")->trigger();
      QTRY_VERIFY_WITH_TIMEOUT(window.runPanel()->linkState().startsWith("Connected to viewer"),
                               30000);
      QTest::qWait(500);
      viewer.kill();
      QTRY_VERIFY_WITH_TIMEOUT(!window.runPanel()->isRunning(), 30000);
      viewer.waitForFinished();
      QVERIFY(bondsim::ipc::removeStaleChannel(
          pipe.toStdString()));  // the killed viewer left its queues
      const QString summary = window.runPanel()->summary();
      QVERIFY2(window.runPanel()->linkState().startsWith("Viewer lost: "),
               qPrintable(window.runPanel()->linkState()));
      if (goOn) {
        QVERIFY2(summary.startsWith("Run finished: final time 3 s"), qPrintable(summary));
      } else {
        QVERIFY2(summary.startsWith("Run failed: the run stopped at t = ") &&
                     summary.contains(" s because the viewer was lost: "),
                 qPrintable(summary));
        QVERIFY(window.runPanel()->progressBar()->value() < 1000);
      }
    }
  }

  // no viewer on the pipe: the run fails after the timeout with a message that says what to do
  void noViewerIsAClearError() {
    const QString pipe = channel("none");
    ModellerWindow window;
    window.show();
    QVERIFY(window.openFile(circleModel(pipe)));
    RunChoice choice;
    choice.run.endTime = 2;
    choice.run.outputInterval = 0.05;
    choice.connectToViewer = true;
    choice.channel = pipe.toStdString();
    choice.framesPerSecond = 20;
    choice.connectTimeout = 0.5;
    QVERIFY(window.run(choice));
    QTRY_VERIFY_WITH_TIMEOUT(!window.runPanel()->isRunning(), 30000);
    const QString expected = "Run failed: no viewer answered on pipe '" + pipe +
                             "' within 0.5 s: start bondsim3d and open the pipe '" + pipe +
                             "' (Scene > Open Pipe), or run bondsim3d --serve " + pipe;
    QCOMPARE(window.runPanel()->summary(), expected);
    QCOMPARE(window.statusBar()->currentMessage(), expected);
    QCOMPARE(window.runPanel()->linkState(), "Not connected: no viewer on pipe '" + pipe + "'");
  }

  // Stop while the run waits for a viewer ends it at once
  void stopWhileConnecting() {
    const QString pipe = channel("waiting");
    ModellerWindow window;
    QVERIFY(window.openFile(circleModel(pipe)));
    RunChoice choice;
    choice.run.endTime = 2;
    choice.run.outputInterval = 0.05;
    choice.connectToViewer = true;
    choice.channel = pipe.toStdString();
    choice.connectTimeout = 30;
    QVERIFY(window.run(choice));
    QTRY_VERIFY_WITH_TIMEOUT(window.runPanel()->linkState().startsWith("Connecting"), 30000);
    window.action("stop")->trigger();
    // well before the 30 s timeout
    QTRY_VERIFY_WITH_TIMEOUT(!window.runPanel()->isRunning(), 5000);
    QCOMPARE(window.runPanel()->summary(),
             "Run failed: stopped while waiting for a viewer on pipe '" + pipe + "'");
    QCOMPARE(window.runPanel()->linkState(), QString("Not connected: stopped"));
  }

  // the Run dialog's viewer options: kept in the settings, disabled unless connecting, and a
  // bad pipe name is refused
  void runDialogViewerOptions() {
    QSettings().remove("run");
    RunDialog dialog(bondsim::bondgraph::RunSettings{});
    QVERIFY(!dialog.field("channel")->isEnabled());
    QVERIFY(!dialog.paceBox()->isEnabled());
    dialog.viewerBox()->setChecked(true);
    QVERIFY(dialog.field("channel")->isEnabled());
    dialog.field("channel")->setText("bad name");
    QVERIFY(!dialog.isValid());
    QVERIFY2(dialog.errorText().startsWith("pipe name: "), qPrintable(dialog.errorText()));
    dialog.field("channel")->setText("lab-1");
    QVERIFY(dialog.isValid());
    dialog.paceBox()->setCurrentIndex(1);
    dialog.lossBox()->setCurrentIndex(1);
    const RunChoice c = dialog.choice();
    QCOMPARE(c.channel, std::string("lab-1"));
    QVERIFY(c.pace == bondsim::ipc::PacingMode::Fast);
    QVERIFY(c.onViewerLost == bondsim::ipc::ViewerLossPolicy::Continue);
    dialog.saveSettings();
    RunDialog again(bondsim::bondgraph::RunSettings{});
    QCOMPARE(again.field("channel")->text(), QString("lab-1"));
    QCOMPARE(again.paceBox()->currentIndex(), 1);
    QCOMPARE(again.lossBox()->currentIndex(), 1);
    QVERIFY(again.viewerBox()->isChecked());
    QSettings().remove("run");
    RunDialog fresh(bondsim::bondgraph::RunSettings{});
    QCOMPARE(fresh.paceBox()->currentIndex(), 0);  // realtime by default
    QCOMPARE(fresh.lossBox()->currentIndex(), 0);  // stop by default
  }
};

QTEST_MAIN(ModellerConnectTest)
#include "bondsim_connect_test.moc"
