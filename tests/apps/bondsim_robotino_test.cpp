// the flagship in the modeller: the full 50 s Robotino run from the GUI worker, with the path
// plot of paper Fig. 23a (Yc over Xc with Yref over Xref) and the statistics at the end
#include <QLineEdit>
#include <QProgressBar>
#include <QTest>
#include <cmath>

#include "bondsim/ui/plot_widget.h"
#include "build_panel.h"
#include "document_tab.h"
#include "model_document.h"
#include "modeller_window.h"
#include "plot_panel.h"
#include "run_dialog.h"
#include "run_panel.h"

using namespace bondsim::modeller;

class ModellerRobotinoTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase() {
    QCoreApplication::setOrganizationName("BondSimTest");
    QCoreApplication::setApplicationName("bondsim_robotino_test");
  }

  void fullRunFollowsTheRose() {
    ModellerWindow window;
    window.show();
    QVERIFY(window.openFile(BONDSIM_SOURCE_DIR "/models/robotino/robotino.bgm"));
    // the Run dialog shows the file's settings and keeps the ones it has no field for
    RunDialog dialog(window.currentTab()->document()->model().run, nullptr, "robotino");
    dialog.field("outputs-xy")->setText("Xc:Yc, Xref:Yref");
    QVERIFY2(dialog.isValid(), qPrintable(dialog.errorText()));
    RunChoice choice = dialog.choice();
    QCOMPARE(choice.run.endTime, 50.0);
    QCOMPARE(choice.run.outputInterval, 0.02);
    QVERIFY(choice.run.suppressAlgebraicErrorTest);  // index 2: suppress-alg="true" in the file
    QCOMPARE(choice.outputXY.size(), std::size_t(2));
    QVERIFY(window.run(choice));
    QVERIFY(!window.currentTab()->document()->isModified());  // the settings are unchanged
    QTRY_VERIFY_WITH_TIMEOUT(!window.runPanel()->isRunning(), 600000);

    // the statistics at the end
    const QString summary = window.runPanel()->summary();
    qInfo("%s", qPrintable(summary));
    QVERIFY2(summary.startsWith("Run finished: final time 50 s, 2501 output rows"),
             qPrintable(summary));
    QVERIFY2(!summary.contains("(stopped)") && summary.contains(" steps, "), qPrintable(summary));
    QCOMPARE(window.runPanel()->progressBar()->value(), 1000);

    // the model's own x-y display (Path) is the tab shown first
    QVERIFY(window.plotPanel()->plot("Path") != nullptr);
    QVERIFY(window.plotPanel()->currentWidget()->isAncestorOf(window.plotPanel()->plot("Path")));

    // the path: Yc over Xc with Yref over Xref, at equal scales
    bondsim::ui::PlotWidget* path = window.plotPanel()->plot("outputs x-y");
    QVERIFY(path != nullptr);
    const auto& data = path->data();
    QVERIFY(data.equalAspect);
    QCOMPARE(data.series.size(), std::size_t(2));
    QCOMPARE(data.series[0].name, std::string("Yc over Xc"));
    QCOMPARE(data.series[1].name, std::string("Yref over Xref"));
    const auto& c = data.series[0];
    const auto& r = data.series[1];
    QCOMPARE(c.x.size(), std::size_t(2501));
    QCOMPARE(r.x.size(), std::size_t(2501));
    const auto& time = window.plotPanel()->plot("outputs")->data().series[0].x;
    QCOMPARE(time.size(), std::size_t(2501));
    double dx = 0, dy = 0, reach = 0;
    for (std::size_t k = 0; k < c.x.size(); ++k) {
      reach = std::max(reach, std::hypot(r.x[k], r.y[k]));
      if (time[k] < 1.0) continue;
      dx = std::max(dx, std::abs(c.x[k] - r.x[k]));
      dy = std::max(dy, std::abs(c.y[k] - r.y[k]));
    }
    qInfo("robotino in the GUI: max |Xc - Xref| %.3g m, max |Yc - Yref| %.3g m", dx, dy);
    QVERIFY2(dx <= 2e-5, qPrintable(QString::number(dx)));
    QVERIFY2(dy <= 2e-5, qPrintable(QString::number(dy)));
    // the rose reaches out to its amplitude of 2 m
    QVERIFY2(std::abs(reach - 2.0) < 0.01, qPrintable(QString::number(reach)));
  }
};

QTEST_MAIN(ModellerRobotinoTest)
#include "bondsim_robotino_test.moc"
