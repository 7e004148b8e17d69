// the modeller's "Probe feedback" tab: the Robotino run in realtime at 20 FPS against a real
// `bondsim3d --serve`; the viewer's centre probe x and the model's own Xc on one time axis, and
// the replies' delay in frames read from their time stamps (one frame, never two)
#include <unistd.h>

#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QProcess>
#include <QSettings>
#include <QTest>
#include <cmath>

#include "bondsim/ui/plot_widget.h"
#include "document_tab.h"
#include "model_document.h"
#include "modeller_window.h"
#include "plot_panel.h"
#include "probe_feedback.h"
#include "run_dialog.h"
#include "run_panel.h"

using namespace bondsim::modeller;

namespace {

const QString kRobotino = BONDSIM_SOURCE_DIR "/models/robotino/";

bool queuesLeft(const QString& pipe) {
  return !QDir("/dev/shm").entryList({"*" + pipe + "*"}, QDir::Files).isEmpty();
}

}  // namespace

class ProbeFeedbackTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase() {
    QCoreApplication::setOrganizationName("BondSimTest");
    QCoreApplication::setApplicationName("bondsim_probe_feedback_test");
    QSettings().remove("run");
  }

  void theCentreProbeAgainstTheModelsPositionOneFrameLate() {
    const QString pipe = QString("feedback-%1").arg(getpid());
    QProcess viewer;
    viewer.setProcessChannelMode(QProcess::MergedChannels);
    viewer.start(BONDSIM3D, {"--serve", pipe, "--sessions", "1", "--size", "320x240",
                             kRobotino + "Projects/Robotino.xml"});
    QVERIFY(viewer.waitForStarted());
    ModellerWindow window;
    window.show();
    QVERIFY(window.openFile(kRobotino + "robotino.bgm"));
    RunChoice choice;
    choice.run = window.currentTab()->document()->model().run;
    choice.run.endTime = 2;
    choice.run.outputInterval = 0.05;
    choice.connectToViewer = true;
    choice.channel = pipe.toStdString();
    choice.framesPerSecond = 20;
    choice.pace = bondsim::ipc::PacingMode::Realtime;
    choice.connectTimeout = 60;
    QVERIFY(window.run(choice));
    QTRY_VERIFY_WITH_TIMEOUT(!window.runPanel()->isRunning(), 300000);
    const QString summary = window.runPanel()->summary();
    QVERIFY2(summary.startsWith("Run finished"), qPrintable(summary));
    QVERIFY2(summary.contains("41 frames sent, 41 replies"), qPrintable(summary));
    QTRY_VERIFY_WITH_TIMEOUT(viewer.state() == QProcess::NotRunning, 60000);
    QCOMPARE(viewer.exitCode(), 0);
    QVERIFY(!queuesLeft(pipe));

    ProbeFeedback* feedback = window.plotPanel()->probeFeedback();
    QVERIFY(feedback != nullptr);
    QCOMPARE(window.plotPanel()->plot("Probe feedback"), feedback->plot());
    QVERIFY(window.plotPanel()->indexOf(feedback) >= 0);
    QCOMPARE(window.plotPanel()->tabText(window.plotPanel()->indexOf(feedback)),
             QString("Probe feedback"));
    // the pair chosen at first: the centre probe's x against the model's Xc
    const auto& series = feedback->plot()->data().series;
    QCOMPARE(series.size(), std::size_t(2));
    QCOMPARE(series[0].name, std::string("Pipe.cx (viewer)"));
    QCOMPARE(series[1].name, std::string("Xc (model)"));
    QCOMPARE(series[0].unit, std::string("m"));
    QCOMPARE(feedback->plot()->data().title,
             std::string("Pipe.cx from the viewer against Xc of the model"));
    // one time axis; nothing came back at t = 0, then row k holds the probe of frame k - 1
    QCOMPARE(series[1].x.size(), std::size_t(41));
    QCOMPARE(series[0].x.size(), std::size_t(40));
    for (std::size_t k = 1; k < 41; ++k) {
      QCOMPARE(series[0].x[k - 1], series[1].x[k]);
      QVERIFY2(std::abs(series[0].y[k - 1] - series[1].y[k - 1]) < 1e-9,
               qPrintable(QString::number(k)));
    }
    QVERIFY(std::abs(series[1].y[40] - series[1].y[0]) > 1e-3);  // the robot moved
    // the delay, from the replies' time stamps
    QCOMPARE(feedback->delays().rows(), std::uint64_t(40));
    QCOMPARE(feedback->delays().maxFrames(), 1.0);
    QCOMPARE(feedback->delayText(), QString("Reply delay: mean 1 frame, max 1 frame (40 rows)"));
    QVERIFY(feedback->findChild<QLabel*>() != nullptr);
    bool shown = false;
    for (auto* label : feedback->findChildren<QLabel*>())
      shown = shown || label->text() == feedback->delayText();
    QVERIFY(shown);

    // another pair: the y probe against Yc; an unknown name changes nothing
    QVERIFY(feedback->setPair("Pipe.cy", "Yc"));
    QCOMPARE(feedback->plot()->data().series[1].name, std::string("Yc (model)"));
    QCOMPARE(feedback->plot()->data().series[0].y.size(), std::size_t(40));
    QVERIFY(std::abs(feedback->plot()->data().series[0].y[10] -
                     feedback->plot()->data().series[1].y[10]) < 1e-9);
    QVERIFY(!feedback->setPair("Pipe.nothing", "Yc"));
    QVERIFY(!feedback->setPair("Pipe.cx", "no_such_output"));
    QCOMPARE(feedback->plot()->data().series[1].name, std::string("Yc (model)"));
    // the choice boxes list every ipc output and every run variable
    const auto boxes = feedback->findChildren<QComboBox*>();
    QCOMPARE(boxes.size(), qsizetype(2));
    QCOMPARE(boxes[0]->count(), 3);
    QCOMPARE(boxes[0]->itemText(2), QString("Pipe.ct (time)"));
  }

  // a run without a viewer has no feedback tab
  void noViewerNoFeedbackTab() {
    ModellerWindow window;
    QVERIFY(window.openFile(BONDSIM_SOURCE_DIR "/models/examples/rlc.bgm"));
    RunChoice choice;
    choice.run = window.currentTab()->document()->model().run;
    QVERIFY(window.run(choice));
    QTRY_VERIFY_WITH_TIMEOUT(!window.runPanel()->isRunning(), 120000);
    QVERIFY(window.plotPanel()->probeFeedback() == nullptr);
    QVERIFY(window.plotPanel()->plot("Probe feedback") == nullptr);
  }
};

QTEST_MAIN(ProbeFeedbackTest)
#include "bondsim_probe_feedback_test.moc"
