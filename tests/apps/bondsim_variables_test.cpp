// the variables browser: the run's variables component by component, check boxes that add
// and remove curves of the "outputs" plot, one y axis per known unit or quantity
#include <QChart>
#include <QDockWidget>
#include <QLineSeries>
#include <QListWidget>
#include <QTest>
#include <QTreeWidget>

#include "bondsim/bondgraph/model_io.h"
#include "bondsim/ui/plot_style.h"
#include "bondsim/ui/plot_widget.h"
#include "document_tab.h"
#include "model_document.h"
#include "modeller_window.h"
#include "plot_panel.h"
#include "run_panel.h"
#include "run_variables.h"
#include "variables_browser.h"

using namespace bondsim::modeller;

namespace {

// the texts of an item and its parents, innermost first
QStringList chain(QTreeWidgetItem* item) {
  QStringList out;
  for (; item != nullptr; item = item->parent()) out << item->text(0);
  return out;
}

QStringList seriesNames(const bondsim::ui::PlotWidget* plot) {
  QStringList out;
  for (const auto& s : plot->data().series) out << QString::fromStdString(s.name);
  return out;
}

}  // namespace

class VariablesBrowserTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase() {
    QCoreApplication::setOrganizationName("BondSimTest");
    QCoreApplication::setApplicationName("bondsim_variables_test");
  }

  // a run fills the tree; a check box in it adds or removes a curve, with all its points
  void checkBoxesChooseTheCurves() {
    ModellerWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openFile(BONDSIM_SOURCE_DIR "/models/examples/hierarchical_vector.bgm"));
    RunChoice choice;
    choice.run = window.currentTab()->document()->model().run;
    choice.run.endTime = 2.0;
    QVERIFY(window.run(choice));
    QTRY_VERIFY_WITH_TIMEOUT(!window.runPanel()->isRunning(), 120000);
    QVERIFY2(window.runPanel()->summary().startsWith("Run finished"),
             qPrintable(window.runPanel()->summary()));
    VariablesBrowser* browser = window.plotPanel()->variablesBrowser();
    auto* dock = window.findChild<QDockWidget*>("Variables");
    QVERIFY(dock != nullptr && dock->widget() == browser && browser->isVisible());

    // outputs under the components they measure, then the display's channels
    QTreeWidgetItem* x1 = browser->itemNamed("x1");
    QVERIFY(x1 != nullptr);
    QCOMPARE(chain(x1), QStringList({"x1", "Spring", "A", "Osc"}));
    QCOMPARE(x1->text(1), QString("m"));  // the file's <output units="m">
    QCOMPARE(x1->toolTip(0), QString("named output x1 = Osc.A.Spring.q"));
    QCOMPARE(chain(browser->itemNamed("v2")), QStringList({"v2", "Mass", "B", "Osc"}));
    QCOMPARE(browser->itemNamed("v2")->text(1), QString("m/s"));
    QTreeWidgetItem* channel = browser->itemNamed("Plot.v1");
    QVERIFY(channel != nullptr);
    QCOMPARE(chain(channel), QStringList({"v1", "Plot"}));
    QCOMPARE(x1->checkState(0), Qt::Checked);
    QCOMPARE(channel->checkState(0), Qt::Unchecked);

    // every named output at first, metres and metres a second on axes of their own
    bondsim::ui::PlotWidget* plot = window.plotPanel()->plot("outputs");
    QVERIFY(plot != nullptr);
    QCOMPARE(seriesNames(plot), QStringList({"x1", "x2", "v1", "v2"}));
    QCOMPARE(plot->yAxes().size(), std::size_t(2));
    QCOMPARE(plot->axisOfSeries(0), plot->axisOfSeries(1));
    QVERIFY(plot->axisOfSeries(0) != plot->axisOfSeries(2));
    const std::size_t rows = plot->data().series[0].x.size();
    QVERIFY(rows > 10);

    // the space bar on a variable (as a click on its box) takes it out of the plot
    browser->setCurrentItem(browser->itemNamed("v1"));
    browser->setFocus();
    QTest::keyClick(browser, Qt::Key_Space);
    QCOMPARE(browser->itemNamed("v1")->checkState(0), Qt::Unchecked);
    QCOMPARE(seriesNames(plot), QStringList({"x1", "x2", "v2"}));
    QCOMPARE(plot->legend()->count(), 3);
    // a channel checked after the run comes with every point of the run
    browser->setCurrentItem(channel);
    QTest::keyClick(browser, Qt::Key_Space);
    QCOMPARE(seriesNames(plot), QStringList({"x1", "x2", "v2", "Plot.v1"}));
    QCOMPARE(plot->data().series[3].x.size(), rows);
    QCOMPARE(plot->data().series[3].y.size(), rows);
    QCOMPARE(plot->yAxes().size(), std::size_t(3));  // a channel's unit is not known
    // a variable keeps its colour whenever it is shown
    const int v1 = 2;
    QCOMPARE(window.plotPanel()->variables()[v1].name, std::string("v1"));
    browser->setChecked(v1, true);
    QCOMPARE(seriesNames(plot), QStringList({"x1", "x2", "v1", "v2", "Plot.v1"}));
    auto* line = static_cast<QLineSeries*>(plot->chart()->series().at(2));
    QCOMPARE(line->pen().color(), bondsim::ui::seriesColour(v1));
    QCOMPARE(plot->data().series[2].x.size(), rows);
    // a second run of the model keeps the choice
    browser->setChecked(v1, false);
    QVERIFY(window.run(choice));
    QTRY_VERIFY_WITH_TIMEOUT(!window.runPanel()->isRunning(), 120000);
    plot = window.plotPanel()->plot("outputs");
    QCOMPARE(seriesNames(plot), QStringList({"x1", "x2", "v2", "Plot.v1"}));
    QCOMPARE(browser->itemNamed("v1")->checkState(0), Qt::Unchecked);
    QCOMPARE(browser->itemNamed("Plot.v1")->checkState(0), Qt::Checked);
    QVERIFY(plot->data().series[3].x.size() > 10);
    // unchecking everything leaves an empty plot, not a broken one
    for (std::size_t i = 0; i < window.plotPanel()->variables().size(); ++i)
      browser->setChecked(static_cast<int>(i), false);
    QVERIFY(plot->data().series.empty());
  }

  // an output with units keeps them, one naming a parameter takes its units; expressions sit at
  // the top level
  void outputsArePlaced() {
    static const char* kModel = R"(<bondgraph version="1" name="m">
  <parameter name="L" value="2" units="m"/>
  <document>
    <component name="Se" kind="SE" x="0" y="0"><property name="e" value="1"/></component>
    <component name="R" kind="R" x="100" y="0"><property name="e" value="L*f"/></component>
    <bond from="Se.p" to="R.p"/>
  </document>
  <output name="len" expression="L"/>
  <output name="twice" expression="2*R.e" units="V"/>
  <output name="i" expression="R.f"/>
  <output name="u" expression="R.e" units="V"/>
</bondgraph>)";
    ModelDocument doc(bondsim::bondgraph::readModelString(kModel, "placed.bgm"));
    const auto places = placeOutputs(doc);
    QCOMPARE(places.size(), std::size_t(4));
    QCOMPARE(places[0].unit, std::string("m"));
    QVERIFY(places[0].component.empty());
    QVERIFY(places[1].component.empty() && places[1].variable.empty());
    QCOMPARE(places[1].unit, std::string("V"));
    QCOMPARE(places[3].unit, std::string("V"));  // the output's units before the quantity
    QVERIFY(places[3].quantity.empty());
    QVERIFY(places[2].unit.empty());
    QCOMPARE(places[2].component, std::vector<std::string>{"R"});
    QCOMPARE(places[2].variable, std::string("f"));
    QCOMPARE(places[2].quantity, std::string("flow"));
    const auto vars = runVariables({}, places, {"XY.x"}, {"len", "twice", "i"});
    QCOMPARE(vars.size(), std::size_t(4));
    QCOMPARE(vars[0].leaf, std::string("len"));
    QCOMPARE(vars[0].measures, std::string("L"));
    QCOMPARE(vars[2].measures, std::string("R.f"));
    QCOMPARE(vars[3].component, std::vector<std::string>{"XY"});
    QCOMPARE(vars[3].leaf, std::string("x"));
    QVERIFY(!vars[3].fromOutputs);
  }
};

QTEST_MAIN(VariablesBrowserTest)
#include "bondsim_variables_test.moc"
