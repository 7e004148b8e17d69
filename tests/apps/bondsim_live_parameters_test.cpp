// the modeller's Parameters dock: a parameter picked there is live in the next run; a change
// during a realtime 20 FPS run against a real `bondsim3d --serve` applies at the next output
// time, is marked in the plots and logged in the run report, and the viewer shows it in the next
// frame; a value set before a run applies from its start (the first-order lag's closed form)
#include <unistd.h>

#include <QLineEdit>
#include <QProcess>
#include <QSettings>
#include <QSlider>
#include <QTest>
#include <cmath>

#include "bondsim/ui/plot_widget.h"
#include "document_tab.h"
#include "model_document.h"
#include "modeller_window.h"
#include "parameters_panel.h"
#include "plot_panel.h"
#include "run_dialog.h"
#include "run_panel.h"

using namespace bondsim::modeller;

namespace {

const QString kData = BONDSIM_SOURCE_DIR "/tests/apps/data/";

const bondsim::ui::PlotSeries* seriesNamed(const bondsim::ui::PlotWidget* plot,
                                           const std::string& prefix) {
  if (plot == nullptr) return nullptr;
  for (const auto& s : plot->data().series) {
    if (s.name.rfind(prefix, 0) == 0) return &s;
  }
  return nullptr;
}

bool buildAndPick(ModellerWindow& window, const QString& name) {
  window.action("build")->trigger();
  ParametersPanel* panel = window.parametersPanel();
  for (int i = 0; i < 600 && !panel->pick(name); ++i) QTest::qWait(100);
  return panel->slider(name) != nullptr;
}

}  // namespace

class LiveParametersTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase() {
    QCoreApplication::setOrganizationName("BondSimTest");
    QCoreApplication::setApplicationName("bondsim_live_parameters_test");
    QSettings().remove("run");
  }

  void aRadiusChangedDuringARealtimeRunIsMarkedLoggedAndShownInTheNextFrame() {
    const QString pipe = QString("liveparam-%1").arg(getpid());
    const QString model = kData + "connected_circle_radius.bgm";
    QProcess viewer;
    viewer.setProcessChannelMode(QProcess::MergedChannels);
    viewer.start(BONDSIM3D, {"--serve", pipe, "--sessions", "1", "--size", "320x240",
                             kData + "pipe_scene/Robots/base.xml"});
    QVERIFY(viewer.waitForStarted());
    ModellerWindow window;
    window.show();
    QVERIFY(window.openFile(model));
    ParametersPanel* panel = window.parametersPanel();
    QCOMPARE(panel->status(), QString("Build the model (Ctrl+B) to list its parameters."));
    QVERIFY(buildAndPick(window, "r"));
    QVERIFY(!panel->pick("r"));        // once
    QVERIFY(!panel->pick("no_such"));  // only the model's
    QCOMPARE(panel->liveNames(), std::vector<std::string>{"r"});
    QCOMPARE(panel->valueField("r")->text(), QString("1"));
    QCOMPARE(panel->rangeFields("r").first->text(), QString("0"));
    QCOMPARE(panel->rangeFields("r").second->text(), QString("2"));
    QCOMPARE(panel->slider("r")->value(), 500);
    QVERIFY(panel->status().startsWith("The next run makes these live"));

    RunChoice choice;
    choice.run = window.currentTab()->document()->model().run;
    choice.connectToViewer = true;
    choice.channel = pipe.toStdString();
    choice.framesPerSecond = 20;
    choice.pace = bondsim::ipc::PacingMode::Realtime;
    choice.connectTimeout = 60;
    QVERIFY(window.run(choice));
    QCOMPARE(panel->status(), QString("Running: a change applies at the next output time."));
    // half a second into the run (by the rows shown, not by the clock), r steps to 2
    QTRY_VERIFY_WITH_TIMEOUT(
        seriesNamed(window.plotPanel()->plot("Back"), "Back.tx") != nullptr &&
            seriesNamed(window.plotPanel()->plot("Back"), "Back.tx")->x.size() >= 10,
        120000);
    QVERIFY(window.runPanel()->isRunning());
    QVERIFY(!panel->setValue("r", 2.5));  // out of its range
    QVERIFY(panel->setValue("r", 2));
    QCOMPARE(panel->valueField("r")->text(), QString("2"));
    QCOMPARE(panel->slider("r")->value(), 1000);
    QTRY_VERIFY_WITH_TIMEOUT(!window.runPanel()->isRunning(), 300000);
    QTRY_VERIFY_WITH_TIMEOUT(viewer.state() == QProcess::NotRunning, 60000);
    QCOMPARE(viewer.exitCode(), 0);
    QVERIFY(panel->status().startsWith("The next run makes these live"));

    // the change's time: the output row after the request; in the report with the old value
    const auto* live = seriesNamed(window.plotPanel()->plot("outputs"), "live.r");
    QVERIFY(live != nullptr);
    QCOMPARE(live->x.size(), std::size_t(41));
    std::size_t change = live->x.size();
    for (std::size_t k = 0; k < live->x.size(); ++k) {
      if (change == live->x.size() && live->y[k] != 1.0) change = k - 1;
      QCOMPARE(live->y[k], change < k ? 2.0 : 1.0);  // the row at the change holds the old one
    }
    QVERIFY2(change >= 9 && change < 40, qPrintable(QString::number(change)));
    const double tc = live->x[change];
    QCOMPARE(std::lround(tc * 20), static_cast<long>(change));
    const QString summary = window.runPanel()->summary();
    QVERIFY2(summary.startsWith("Run finished"), qPrintable(summary));
    QVERIFY2(summary.contains(QString("live change at t = %1 s: r = 2 (was 1)").arg(tc)),
             qPrintable(summary));
    // every plot over time marks it
    for (const QString& name : {QString("Back"), QString("outputs")}) {
      const auto& marks = window.plotPanel()->plot(name)->markers();
      QCOMPARE(marks.size(), std::size_t(1));
      QCOMPARE(marks[0].x, tc);
      QCOMPARE(marks[0].label, QString("r = 2"));
    }
    // the viewer's tool probe, by the frame its reply answers: radius 1 up to the change's
    // frame, 2 from the next one on
    const auto* tx = seriesNamed(window.plotPanel()->plot("Back"), "Back.tx");
    const auto* ty = seriesNamed(window.plotPanel()->plot("Back"), "Back.ty");
    const auto* tt = seriesNamed(window.plotPanel()->plot("Back"), "Back.tt");
    QVERIFY(tx != nullptr && ty != nullptr && tt != nullptr);
    QCOMPARE(tt->y.size(), std::size_t(41));
    std::size_t firstShown = tt->y.size();
    for (std::size_t k = 1; k < tt->y.size(); ++k) {
      const auto frame = static_cast<std::size_t>(std::lround(tt->y[k] * 20));
      const double shown = std::hypot(tx->y[k], ty->y[k]);
      QVERIFY2(std::abs(shown - (frame <= change ? 1.0 : 2.0)) < 1e-9,
               qPrintable(QString("row %1, frame %2: %3").arg(k).arg(frame).arg(shown)));
      if (firstShown == tt->y.size() && frame > change) firstShown = frame;
    }
    QCOMPARE(firstShown, change + 1);  // the picture responds in the next frame
  }

  // unconnected: a value set before the run applies from its first output time (t = 0), and a
  // keyboard page step of the slider is one change of a hundredth of the range
  void aValueSetBeforeTheRunAppliesFromItsStart() {
    ModellerWindow window;
    window.show();
    QVERIFY(window.openFile(kData + "live_lag.bgm"));
    ParametersPanel* panel = window.parametersPanel();
    QVERIFY(buildAndPick(window, "U"));
    QCOMPARE(panel->rangeFields("U").second->text(), QString("4"));
    QSlider* slider = panel->slider("U");
    slider->setFocus();
    QTest::keyClick(slider, Qt::Key_PageUp);
    QTRY_COMPARE(panel->valueField("U")->text(), QString("2.04"));
    QCOMPARE(panel->changedValues().size(), std::size_t(1));
    QVERIFY(panel->setValue("U", 3));
    QCOMPARE(panel->changedValues().front().second, 3.0);
    // and one scheduled at t = 1 s (as `bondsim --change 1:U=1.5`), which the dock then shows
    window.runPanel()->scheduleChange({1.0, "U", 1.5});
    RunChoice choice;
    choice.run = window.currentTab()->document()->model().run;
    QVERIFY(window.run(choice));
    QTRY_VERIFY_WITH_TIMEOUT(!window.runPanel()->isRunning(), 120000);
    const QString summary = window.runPanel()->summary();
    QVERIFY2(summary.contains("live change at t = 0 s: U = 3 (was 2)\n"
                              "live change at t = 1 s: U = 1.5 (was 3)"),
             qPrintable(summary));
    QCOMPARE(panel->valueField("U")->text(), QString("1.5"));
    QCOMPARE(panel->slider("U")->value(), 375);
    const auto* q = seriesNamed(window.plotPanel()->plot("outputs"), "q");
    const auto* u = seriesNamed(window.plotPanel()->plot("outputs"), "live.U");
    QVERIFY(q != nullptr && u != nullptr);
    QCOMPARE(q->x.size(), std::size_t(41));
    const double R = 0.5, C = 0.4;
    const double q1 = C * 3.0 * (1 - std::exp(-1.0 / (R * C)));
    for (std::size_t k = 0; k < q->x.size(); ++k) {
      const double t = q->x[k];
      QCOMPARE(u->y[k], k == 0 ? 2.0 : (k <= 20 ? 3.0 : 1.5));
      // q(0) = 0 either way: from t = 0 the source is 3 V, from t = 1 s 1.5 V
      const double exact = t <= 1.0 ? C * 3.0 * (1 - std::exp(-t / (R * C)))
                                    : C * 1.5 + (q1 - C * 1.5) * std::exp(-(t - 1.0) / (R * C));
      QVERIFY2(std::abs(q->y[k] - exact) < 1e-6 * C * 3.0,
               qPrintable(QString("q at t = %1: %2, not %3").arg(t).arg(q->y[k]).arg(exact)));
    }
    // the document was not edited
    QVERIFY(!window.currentTab()->document()->isModified());
  }
};

QTEST_MAIN(LiveParametersTest)
#include "bondsim_live_parameters_test.moc"
