// the modeller's energy accounting: the Run report ends with the energy balance, and Model >
// Power Flow colours every bond by its mean |power| over the last run, with a legend in W, until
// an edit; without a run of the model it refuses
#include <QImage>
#include <QPainter>
#include <QStatusBar>
#include <QTest>
#include <cmath>

#include "bondsim_gui_helpers.h"
#include "connection_item.h"
#include "diagram_colours.h"
#include "power_flow.h"
#include "power_legend.h"
#include "run_panel.h"

using namespace bondsim::modeller;

namespace {

std::vector<ConnectionItem*> bonds(DocumentTab* tab) {
  std::vector<ConnectionItem*> out;
  for (QGraphicsItem* item : tab->scene()->items()) {
    auto* c = dynamic_cast<ConnectionItem*>(item);
    if (c != nullptr && !c->ref().signal) out.push_back(c);
  }
  return out;
}

PowerLegend* legendOf(DocumentTab* tab) {
  for (QGraphicsItem* item : tab->scene()->items()) {
    if (auto* l = dynamic_cast<PowerLegend*>(item)) return l;
  }
  return nullptr;
}

// the number after `key` in `text` ("relative 3.9e-16)" gives 3.9e-16), NaN when absent
double numberAfter(const QString& text, const QString& key) {
  const int at = text.indexOf(key);
  if (at < 0) return std::nan("");
  const QString rest = text.mid(at + key.size());
  int end = 0;
  while (end < rest.size() && (rest[end].isDigit() || QString(".e+-").contains(rest[end]))) ++end;
  bool ok = false;
  const double value = rest.left(end).toDouble(&ok);
  return ok ? value : std::nan("");
}

}  // namespace

class PowerFlowTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void theRunReportAndPowerFlowOfTheRlc() {
    ModellerWindow window;
    window.resize(1400, 900);
    window.show();
    QVERIFY(window.openFile(BONDSIM_SOURCE_DIR "/models/examples/rlc.bgm"));
    DocumentTab* tab = window.currentTab();
    // no run yet: Power Flow says so and colours nothing
    QVERIFY(!window.showPowerFlow());
    QCOMPARE(window.statusBar()->currentMessage(),
             QString("Power Flow shows the last run of this model: run it first"));
    for (ConnectionItem* c : bonds(tab)) QVERIFY(!c->powerColour().isValid());

    RunChoice choice;
    choice.run = tab->document()->model().run;
    QVERIFY(window.run(choice));
    QTRY_VERIFY_WITH_TIMEOUT(!window.runPanel()->isRunning(), 120000);
    const QString report = window.runPanel()->summary();
    QVERIFY2(report.startsWith("Run finished"), qPrintable(report));
    // the balance: a residual within 1e-6 of the 3.1e-4 J that flowed, 1e-4 J supplied
    QVERIFY2(report.contains("\nenergy: residual "), qPrintable(report));
    QVERIFY2(numberAfter(report, "(relative ") <= 1e-6, qPrintable(report));
    QVERIFY2(std::abs(numberAfter(report, "supplied ") - 1e-4) < 1e-7, qPrintable(report));
    QVERIFY2(numberAfter(report, "J of ") > 3e-4, qPrintable(report));
    QVERIFY2(!report.contains("does not conserve power"), qPrintable(report));

    QVERIFY(window.showPowerFlow());
    const PowerFlow& flow = window.runPanel()->powerFlow();
    QCOMPARE(flow.duration, 0.03);
    const double top = largestBondPower(flow);
    // the source's bond carries at least its supplied energy over the run: 1e-4 J in 0.03 s
    const auto power = documentBondPower(flow, tab->document()->model().root, {});
    QCOMPARE(power.size(), std::size_t(5));
    QVERIFY2(power[0] >= 1e-4 / 0.03, qPrintable(QString::number(power[0])));
    const DiagramColours colours = diagramColours(tab->scene()->palette());
    const auto items = bonds(tab);
    QCOMPARE(items.size(), std::size_t(5));
    for (ConnectionItem* c : items) {
      const auto i = static_cast<std::size_t>(c->ref().index);
      QVERIFY(c->powerColour().isValid());
      QCOMPARE(c->powerColour(), powerColour(colours, power[i], top));
    }
    PowerLegend* legend = legendOf(tab);
    QVERIFY(legend != nullptr);
    QCOMPARE(legend->maximum(), top);
    QCOMPARE(legend->label(0), QString("0 W"));
    QCOMPARE(legend->label(2), QString::number(top, 'g', 3) + " W");
    QCOMPARE(legend->title(), QString("mean |power| over the last run (0.03 s) [W]"));
    QVERIFY(window.statusBar()->currentMessage().startsWith("Power Flow: "));
    // a picture to look at
    window.grab().save(QString(BONDSIM_BINARY_DIR) + "/test-scratch/rlc_power_flow.png");

    // an edit takes the colours and the legend away: they belong to the model that ran
    const auto& u = tab->document()->model().root.components.front();
    const std::vector<std::pair<std::string, bondsim::bondgraph::Point>> moves{
        {u.name, {u.placement.position.x + 10, u.placement.position.y}}};
    QVERIFY(!moveComponents(*tab->document(), {}, moves));
    QTRY_VERIFY(legendOf(tab) == nullptr);
    for (ConnectionItem* c : bonds(tab)) QVERIFY(!c->powerColour().isValid());
    QVERIFY(!window.showPowerFlow());
  }

  // a vector bond shows the sum of its elements; inside a word model each bond its own element
  void aVectorBondSumsItsElements() {
    ModellerWindow window;
    window.show();
    QVERIFY(window.openFile(BONDSIM_SOURCE_DIR "/models/examples/hierarchical_vector.bgm"));
    DocumentTab* tab = window.currentTab();
    RunChoice choice;
    choice.run = tab->document()->model().run;
    QVERIFY(window.run(choice));
    QTRY_VERIFY_WITH_TIMEOUT(!window.runPanel()->isRunning(), 120000);
    QVERIFY(window.showPowerFlow());
    const PowerFlow& flow = window.runPanel()->powerFlow();
    const auto& model = tab->document()->model();
    const auto top = documentBondPower(flow, model.root, {});  // Forces.out -> Osc.drive
    QCOMPARE(top.size(), std::size_t(1));
    const auto& forces = model.root.components.front();
    QCOMPARE(forces.name, std::string("Forces"));
    const auto inside = documentBondPower(flow, *forces.document, {"Forces"});  // F1, F2
    QCOMPARE(inside.size(), std::size_t(2));
    QVERIFY(inside[0] > 0.0 && inside[1] > 0.0);
    // the same scalar bonds seen from both sides of the word model's port
    QVERIFY2(std::abs(top[0] - (inside[0] + inside[1])) <= 1e-12 * top[0],
             qPrintable(QString("%1 vs %2 + %3").arg(top[0]).arg(inside[0]).arg(inside[1])));
    QVERIFY(largestBondPower(flow) >= std::max(inside[0], inside[1]));
    const auto items = bonds(tab);
    QCOMPARE(items.size(), std::size_t(1));
    QVERIFY(items.front()->powerColour().isValid());
    QVERIFY(legendOf(tab) != nullptr);
  }
};

QTEST_MAIN(PowerFlowTest)
#include "bondsim_power_flow_test.moc"
