// the live plot widget of libs/ui: points, zoom, PNG, SVG, PDF and CSV export, legend,
// colours, ticks, one y axis per unit, the hover read-out, the palette
#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QFile>
#include <QGraphicsLineItem>
#include <QGraphicsSimpleTextItem>
#include <QImage>
#include <QLineSeries>
#include <QListWidget>
#include <QMouseEvent>
#include <QTemporaryDir>
#include <QTest>
#include <QValueAxis>
#include <QXmlStreamReader>
#include <clocale>
#include <cmath>
#include <set>

#include "bondsim/ui/plot_style.h"
#include "bondsim/ui/plot_widget.h"

using bondsim::ui::PlotData;
using bondsim::ui::PlotWidget;

class PlotWidgetTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  // appended points reach the chart on refresh, and the axes cover them
  void appendsAndRescales() {
    PlotWidget plot;
    plot.resize(500, 350);
    PlotData data;
    data.title = "t";
    data.xLabel = "time [s]";
    data.series = {{"a", {}, {}}, {"b", {}, {}}};
    plot.setData(data);
    for (int k = 0; k <= 10; ++k) {
      plot.appendPoint(0, k * 0.1, k * 2.0);
      plot.appendPoint(1, k * 0.1, -k * 1.0);
    }
    plot.appendPoint(5, 0, 0);  // ignored
    auto* line = static_cast<QLineSeries*>(plot.chart()->series().at(0));
    QCOMPARE(line->count(), 0);
    plot.refresh();
    QCOMPARE(line->count(), 11);
    QCOMPARE(plot.data().series[1].y.back(), -10.0);
    auto* y = static_cast<QValueAxis*>(plot.chart()->axes(Qt::Vertical).front());
    QVERIFY(y->min() <= -10 && y->max() >= 20);
    plot.clearPoints();
    QCOMPARE(line->count(), 0);
    QVERIFY(plot.data().series[0].x.empty());
    // a long curve is thinned on screen but kept whole in the data
    for (int k = 0; k < 20000; ++k) plot.appendPoint(0, k, k);
    plot.refresh();
    QVERIFY(line->count() < 6000);
    QCOMPARE(plot.data().series[0].x.size(), std::size_t(20000));
  }

  // markers: a dashed line at x with its label at the top, kept through new points, hidden
  // outside the x range, removed by clearMarkers
  void drawsMarkers() {
    PlotWidget plot;
    plot.resize(600, 400);
    PlotData data;
    data.xLabel = "time [s]";
    data.series = {{"q", {}, {}}};
    plot.setData(data);
    for (int k = 0; k <= 10; ++k) plot.appendPoint(0, k * 0.1, k * k * 0.01);
    plot.refresh();
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    plot.addMarker(0.6, "U = 5");
    plot.addMarker(7.0, "far = 1");
    QCOMPARE(plot.markers().size(), std::size_t(2));
    QCOMPARE(plot.markers()[0].x, 0.6);
    QCOMPARE(plot.markers()[0].label, QString("U = 5"));
    const auto items = [&](const QString& text) {
      std::vector<QGraphicsItem*> found;
      for (QGraphicsItem* item : plot.chart()->childItems()) {
        auto* label = dynamic_cast<QGraphicsSimpleTextItem*>(item);
        if (label != nullptr && label->text() == text) found.push_back(label);
      }
      return found;
    };
    auto* x = static_cast<QValueAxis*>(plot.chart()->axes(Qt::Horizontal).front());
    x->setRange(0.0, 1.0);
    const QRectF area = plot.chart()->plotArea();
    const auto shown = items("U = 5");
    QCOMPARE(shown.size(), std::size_t(1));
    QVERIFY(shown[0]->isVisible());
    const double px = area.left() + 0.6 * area.width();
    QVERIFY(std::abs(shown[0]->pos().x() - (px + 3.0)) < 1.0);
    QVERIFY(shown[0]->pos().y() < area.top() + 10.0);
    bool line = false;
    for (QGraphicsItem* item : plot.chart()->childItems()) {
      auto* l = dynamic_cast<QGraphicsLineItem*>(item);
      if (l != nullptr && l->isVisible() && std::abs(l->line().x1() - px) < 0.5 &&
          std::abs(l->line().y1() - area.top()) < 0.5 &&
          std::abs(l->line().y2() - area.bottom()) < 0.5)
        line = true;
    }
    QVERIFY(line);
    QCOMPARE(items("far = 1").size(), std::size_t(1));
    QVERIFY(!items("far = 1")[0]->isVisible());  // x = 7 is off the axis
    // two marks close together near the right edge: the second label goes left of its line and
    // a line down, never over the first
    plot.addMarker(0.9, "first = 1");
    plot.addMarker(0.96, "second = 2");
    const auto first = items("first = 1"), second = items("second = 2");
    QCOMPARE(first.size(), std::size_t(1));
    QCOMPARE(second.size(), std::size_t(1));
    const QRectF a = first[0]->sceneBoundingRect(), b = second[0]->sceneBoundingRect();
    QVERIFY(first[0]->isVisible() && second[0]->isVisible());
    QVERIFY2(!a.intersects(b), "the marker labels overlap");
    QVERIFY(b.right() <= area.right() + 0.5);
    plot.clearPoints();
    QCOMPARE(plot.markers().size(), std::size_t(4));
    plot.clearMarkers();
    QVERIFY(plot.markers().empty());
    QVERIFY(items("U = 5").empty());
  }

  // zooming changes the visible range and Show all brings the data back
  void zooms() {
    PlotWidget plot;
    plot.resize(500, 350);
    PlotData data;
    data.series = {{"a", {0, 1, 2}, {0, 1, 4}}};
    plot.setData(data);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    auto* x = static_cast<QValueAxis*>(plot.chart()->axes(Qt::Horizontal).front());
    const double width = x->max() - x->min();
    plot.zoomBy(2.0);
    QVERIFY(x->max() - x->min() < 0.75 * width);
    plot.resetZoom();
    QCOMPARE(x->min(), 0.0);
    QCOMPARE(x->max(), 2.0);
  }

  // PNG and CSV export; the CSV numbers do not depend on the locale
  void exportsPngAndCsv() {
    std::setlocale(LC_NUMERIC, "de_DE.UTF-8");  // a decimal comma, when installed
    QTemporaryDir dir;
    PlotWidget plot;
    plot.resize(400, 300);
    PlotData data;
    data.xLabel = "time [s]";
    data.series = {{"u", {0, 0.5}, {1.25, -2}}, {"i, A", {0, 0.5}, {0.1, 3}}};
    plot.setData(data);
    QCOMPARE(plot.csvText(), QString("time [s],u,\"i, A\"\n0,1.25,0.1\n0.5,-2,3\n"));
    plot.exportCsv(dir.filePath("p.csv"));
    QFile csv(dir.filePath("p.csv"));
    QVERIFY(csv.open(QIODevice::ReadOnly));
    QCOMPARE(QString::fromUtf8(csv.readAll()), plot.csvText());
    plot.exportPng(dir.filePath("p.png"));
    const QImage image(dir.filePath("p.png"));
    QCOMPARE(image.size(), QSize(400, 300));
    // an x-y curve with its own abscissae gets x/y column pairs
    PlotData xy;
    xy.equalAspect = true;
    xy.series = {{"path", {0, 1, 2}, {0, 1, 0}}, {"other", {5}, {6}}};
    plot.setData(xy);
    QCOMPARE(plot.csvText(), QString("path.x,path.y,other.x,other.y\n0,0,5,6\n1,1,,\n2,0,,\n"));
    try {
      plot.exportCsv(dir.filePath("missing/p.csv"));
      QFAIL("no error");
    } catch (const std::runtime_error& e) {
      QVERIFY(QString(e.what()).contains("missing/p.csv"));
    }
    std::setlocale(LC_NUMERIC, "C");
  }

  // the legend names every curve, however many, and a click on an entry toggles its curve
  void legendNamesAndTogglesEveryCurve() {
    PlotWidget plot;
    plot.resize(420, 380);  // about the default dock
    PlotData data;
    for (int i = 0; i < 24; ++i)
      data.series.push_back({"Wheel" + std::to_string(i / 8 + 1) + ".ch" + std::to_string(i),
                             {0, 1, 2},
                             {0.0, i == 5 ? 1000.0 : 1.0 * i, 0.0}});
    plot.setData(data);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    QListWidget* legend = plot.legend();
    QCOMPARE(legend->count(), 24);
    for (int i = 0; i < 24; ++i)
      QCOMPARE(legend->item(i)->text().toStdString(), data.series[i].name);
    QVERIFY(!plot.chart()->legend()->isVisible());
    auto* y = static_cast<QValueAxis*>(plot.chart()->axes(Qt::Vertical).front());
    QVERIFY(y->max() >= 1000);
    // a click on curve 5's entry hides it, and the axis follows the curves left
    legend->scrollToItem(legend->item(5));
    QTest::mouseClick(legend->viewport(), Qt::LeftButton, {},
                      legend->visualItemRect(legend->item(5)).center());
    QVERIFY(!plot.isSeriesVisible(5));
    QVERIFY(!plot.chart()->series().at(5)->isVisible());
    QVERIFY(legend->item(5)->toolTip().contains("hidden"));
    QVERIFY2(y->max() < 100, qPrintable(QString::number(y->max())));
    for (int i = 0; i < 24; ++i)
      if (i != 5) QVERIFY(plot.isSeriesVisible(i));
    // and a second click brings it back
    QTest::mouseClick(legend->viewport(), Qt::LeftButton, {},
                      legend->visualItemRect(legend->item(5)).center());
    QVERIFY(plot.isSeriesVisible(5));
    QVERIFY(y->max() >= 1000);
    // the last entry can be reached too
    legend->scrollToItem(legend->item(23));
    QTest::mouseClick(legend->viewport(), Qt::LeftButton, {},
                      legend->visualItemRect(legend->item(23)).center());
    QVERIFY(!plot.isSeriesVisible(23));
  }

  // in a narrow dock the legend goes under the chart, its entries in rows, and still toggles
  void aNarrowPlotPutsTheLegendBelow() {
    PlotWidget plot;
    PlotData data;
    for (int i = 0; i < 6; ++i)
      data.series.push_back({"curve" + std::to_string(i), {0, 1}, {0.0, 1.0 * i}});
    plot.setData(data);
    plot.resize(300, 400);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    QTRY_VERIFY(plot.isLegendBelow());
    QListWidget* legend = plot.legend();
    QVERIFY(legend->geometry().top() >= plot.view()->geometry().bottom());
    QVERIFY(legend->width() > 250);
    QVERIFY2(plot.view()->width() > 250, qPrintable(QString::number(plot.view()->width())));
    // two entries side by side: the entries flow in rows
    QCOMPARE(legend->visualItemRect(legend->item(1)).top(),
             legend->visualItemRect(legend->item(0)).top());
    legend->scrollToItem(legend->item(4));
    QTest::mouseClick(legend->viewport(), Qt::LeftButton, {},
                      legend->visualItemRect(legend->item(4)).center());
    QVERIFY(!plot.isSeriesVisible(4));
    // wide again: beside the chart
    plot.resize(700, 400);
    QTRY_VERIFY(!plot.isLegendBelow());
    QTRY_VERIFY(legend->geometry().left() >= plot.view()->geometry().right());
  }

  // no two of the first 40 curves share colour and line style; the first 10 all differ
  void curvesLookDistinct() {
    std::set<std::pair<QRgb, int>> looks;
    std::set<QRgb> first;
    for (std::size_t i = 0; i < 40; ++i) {
      looks.insert(
          {bondsim::ui::seriesColour(i).rgb(), static_cast<int>(bondsim::ui::seriesStyle(i))});
      if (i < 10) first.insert(bondsim::ui::seriesColour(i).rgb());
    }
    QCOMPARE(looks.size(), std::size_t(40));
    QCOMPARE(first.size(), std::size_t(10));
    PlotWidget plot;
    PlotData data;
    for (int i = 0; i < 12; ++i) data.series.push_back({"c" + std::to_string(i), {0, 1}, {0, 1}});
    plot.setData(data);
    auto* eleventh = static_cast<QLineSeries*>(plot.chart()->series().at(11));
    QCOMPARE(eleventh->pen().style(), Qt::DashLine);
    QCOMPARE(eleventh->pen().color(), bondsim::ui::seriesColour(1));
  }

  // ticks fall on 1, 2 or 5 x 10^k, the y range ends on ticks, labels carry the digits needed
  void ticksAreRound() {
    PlotWidget plot;
    plot.resize(500, 350);
    PlotData data;
    data.series = {{"a", {0, 50}, {-0.04, 431.8}}};
    plot.setData(data);
    auto* x = static_cast<QValueAxis*>(plot.chart()->axes(Qt::Horizontal).front());
    auto* y = static_cast<QValueAxis*>(plot.chart()->axes(Qt::Vertical).front());
    QCOMPARE(plot.tickStep(Qt::Vertical), 100.0);
    QCOMPARE(y->tickType(), QValueAxis::TicksDynamic);
    QCOMPARE(y->tickAnchor(), 0.0);
    QCOMPARE(y->min(), -100.0);
    QCOMPARE(y->max(), 500.0);
    QCOMPARE(y->labelFormat(), QString("%.0f"));
    QCOMPARE(plot.tickStep(Qt::Horizontal), 10.0);
    QCOMPARE(x->min(), 0.0);
    QCOMPARE(x->max(), 50.0);
    data.series = {{"small", {0, 1}, {-0.013, 0.042}}};
    plot.setData(data);
    QCOMPARE(plot.tickStep(Qt::Vertical), 0.02);
    QCOMPARE(y->min(), -0.02);
    QCOMPARE(y->max(), 0.06);
    QCOMPARE(y->labelFormat(), QString("%.2f"));
    QCOMPARE(plot.tickStep(Qt::Horizontal), 0.2);
    QCOMPARE(x->labelFormat(), QString("%.1f"));
    // zooming keeps the ticks round
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    plot.zoomBy(3.0);
    const double step = plot.tickStep(Qt::Horizontal);
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step)));
    QVERIFY2(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
                 std::abs(mantissa - 5) < 1e-9,
             qPrintable(QString::number(step)));
  }

  // curves of different units get axes of their own, each scaled to its curves only
  void oneAxisPerUnit() {
    PlotWidget plot;
    plot.resize(700, 400);
    PlotData data;
    data.xLabel = "time [s]";
    data.series = {{"Xc", {0, 1}, {0, 2}},
                   {"phi", {0, 1}, {0, 300}},
                   {"Yc", {0, 1}, {-1, 1}},
                   {"omega1", {0, 1}, {-0.01, 0.01}},
                   {"anything", {0, 1}, {50, 60}}};
    const char* units[] = {"m", "rad", "m", "rad/s", ""};
    for (int i = 0; i < 5; ++i) data.series[i].unit = units[i];
    plot.setData(data);
    QCOMPARE(plot.yAxes().size(), std::size_t(4));
    QCOMPARE(plot.chart()->axes(Qt::Vertical).size(), 4);
    QCOMPARE(plot.axisOfSeries(0), 0);
    QCOMPARE(plot.axisOfSeries(2), 0);
    QCOMPARE(plot.axisOfSeries(1), 1);
    QCOMPARE(plot.axisOfSeries(3), 2);
    QCOMPARE(plot.axisOfSeries(4), 3);
    QCOMPARE(plot.axisOfSeries(9), -1);
    for (int i = 0; i < 5; ++i)
      QVERIFY(plot.chart()->series().at(i)->attachedAxes().contains(
          plot.yAxes()[plot.axisOfSeries(i)]));
    QCOMPARE(plot.yAxes()[0]->titleText(), QString("Xc, Yc [m]"));
    QCOMPARE(plot.yAxes()[3]->titleText(), QString("anything (unit unknown)"));
    QCOMPARE(plot.yAxes()[0]->alignment(), Qt::AlignLeft);
    QCOMPARE(plot.yAxes()[1]->alignment(), Qt::AlignRight);
    // each axis covers its own curves: metres are not squashed by radians
    QVERIFY(plot.yAxes()[0]->min() <= -1 && plot.yAxes()[0]->max() >= 2);
    QVERIFY(plot.yAxes()[0]->max() < 10);
    QVERIFY(plot.yAxes()[1]->max() >= 300);
    QVERIFY(plot.yAxes()[2]->max() < 1);
    QCOMPARE(plot.legend()->item(3)->text(), QString("omega1 [rad/s]"));
    QCOMPARE(plot.legend()->item(4)->text(), QString("anything"));
    // fewer units: fewer axes
    data.series.resize(2);
    plot.setData(data);
    QCOMPARE(plot.chart()->axes(Qt::Vertical).size(), 2);
  }

  // over the plot area a crosshair follows the mouse and the read-out names each shown curve's
  // value at the cursor's time; outside it both go
  void hoverReadsOutValues() {
    PlotWidget plot;
    plot.resize(600, 400);
    PlotData data;
    data.xLabel = "time [s]";
    data.series = {{"up", {0, 10}, {0, 100}}, {"down", {0, 10}, {10, 0}}, {"off", {0, 10}, {5, 5}}};
    data.series[0].unit = "m";
    plot.setData(data);
    plot.setSeriesVisible(2, false);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    QChart* chart = plot.chart();
    QTRY_VERIFY(chart->plotArea().width() > 100);
    const QPointF at = chart->mapToPosition(QPointF(4, 40), chart->series().at(0));
    const QPoint pos = plot.view()->mapFromScene(chart->mapToScene(at));
    QVERIFY(!plot.isCrosshairShown());
    // a mouse move sent to the viewport, as the window system delivers it (QTest::mouseMove
    // warps the shared X pointer, which another test's window may be under)
    QWidget* viewport = plot.view()->viewport();
    const auto moveTo = [viewport](QPoint at) {
      QMouseEvent move(QEvent::MouseMove, at, viewport->mapToGlobal(at), Qt::NoButton, Qt::NoButton,
                       Qt::NoModifier);
      QApplication::sendEvent(viewport, &move);
    };
    moveTo(pos);
    QVERIFY(plot.isCrosshairShown());
    const QStringList lines = plot.hoverText().split('\n');
    QCOMPARE(lines.size(), 3);  // the time, then "up" and "down"; "off" is hidden
    QVERIFY2(lines[0].startsWith("time [s] = "), qPrintable(lines[0]));
    const double t = lines[0].mid(11).toDouble();
    QVERIFY2(std::abs(t - 4) < 0.1, qPrintable(lines[0]));
    QVERIFY2(lines[1].startsWith("up = ") && lines[1].endsWith(" m"), qPrintable(lines[1]));
    QVERIFY(std::abs(lines[1].mid(5).chopped(2).toDouble() - 10 * t) < 1e-2);
    QVERIFY(std::abs(lines[2].mid(7).toDouble() - (10 - t)) < 1e-3);
    auto* label = plot.view()->viewport()->findChild<QWidget*>("readout");
    QVERIFY(label != nullptr && label->isVisible());
    // outside the plot area: nothing
    moveTo(QPoint(2, 2));
    QVERIFY(!plot.isCrosshairShown());
    // and leaving the view hides it too
    moveTo(pos);
    QVERIFY(plot.isCrosshairShown());
    QEvent leave(QEvent::Leave);
    QApplication::sendEvent(viewport, &leave);
    QVERIFY(!plot.isCrosshairShown());
    QCOMPARE(plot.hoverText(), QString());
    QCOMPARE(plot.hoverAt(QPoint(2, 2)), QString());
    QVERIFY(plot.hoverAt(pos).startsWith("time [s] = "));
  }

  // SVG and PDF export: the SVG parses and names the curves, the PDF is a PDF; bad paths are
  // named in the error
  void exportsSvgAndPdf() {
    QTemporaryDir dir;
    PlotWidget plot;
    plot.resize(500, 320);
    PlotData data;
    data.title = "Wheel speeds";
    data.series = {{"omega1", {0, 1, 2}, {0, 1, 0}}, {"omega2", {0, 1, 2}, {1, 0, 1}}};
    plot.setData(data);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    plot.exportSvg(dir.filePath("p.svg"));
    QFile svg(dir.filePath("p.svg"));
    QVERIFY(svg.open(QIODevice::ReadOnly));
    const QByteArray text = svg.readAll();
    QXmlStreamReader xml(text);
    int elements = 0;
    QString root;
    while (!xml.atEnd()) {
      if (xml.readNext() == QXmlStreamReader::StartElement && elements++ == 0)
        root = xml.name().toString();
    }
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    QCOMPARE(root, QString("svg"));
    QVERIFY(elements > 20);
    QVERIFY(text.contains("omega2"));
    QVERIFY(text.contains("Wheel speeds"));
    plot.exportPdf(dir.filePath("p.pdf"));
    QFile pdf(dir.filePath("p.pdf"));
    QVERIFY(pdf.open(QIODevice::ReadOnly));
    const QByteArray bytes = pdf.readAll();
    QVERIFY(bytes.startsWith("%PDF-"));
    QVERIFY(bytes.size() > 1000);
    QVERIFY(bytes.contains("%%EOF"));
    for (const char* bad : {"missing/p.svg", "missing/p.pdf"}) {
      try {
        const QString file = dir.filePath(bad);
        file.endsWith(".svg") ? plot.exportSvg(file) : plot.exportPdf(file);
        QFAIL("no error");
      } catch (const std::runtime_error& e) {
        QVERIFY2(QString(e.what()).contains(bad), e.what());
      }
    }
  }

  // a dark palette gives a dark plot with light text: nothing stays black on white
  void followsThePalette() {
    PlotWidget plot;
    plot.resize(500, 320);
    PlotData data;
    data.title = "dark";
    data.series = {{"a", {0, 1}, {0, 1}}, {"b", {0, 1}, {1, 0}}};
    plot.setData(data);
    QPalette dark;
    dark.setColor(QPalette::Base, QColor(30, 30, 34));
    dark.setColor(QPalette::Window, QColor(40, 40, 44));
    dark.setColor(QPalette::Text, QColor(230, 230, 230));
    dark.setColor(QPalette::WindowText, QColor(230, 230, 230));
    plot.setPalette(dark);
    QCOMPARE(plot.chart()->backgroundBrush().color(), QColor(30, 30, 34));
    QCOMPARE(plot.chart()->titleBrush().color(), QColor(230, 230, 230));
    for (QAbstractAxis* axis : plot.chart()->axes()) {
      QCOMPARE(axis->labelsBrush().color(), QColor(230, 230, 230));
      QCOMPARE(axis->titleBrush().color(), QColor(230, 230, 230));
      QVERIFY(axis->gridLineColor().lightness() < 100);
    }
    QCOMPARE(plot.legend()->item(0)->foreground().color(), QColor(230, 230, 230));
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    const QImage image = plot.grab().toImage();
    QVERIFY(QColor(image.pixel(4, image.height() / 2)).lightness() < 60);
    // and back to a light one
    QPalette light;
    light.setColor(QPalette::Base, Qt::white);
    light.setColor(QPalette::Text, Qt::black);
    plot.setPalette(light);
    QCOMPARE(plot.chart()->backgroundBrush().color(), QColor(Qt::white));
    QCOMPARE(plot.chart()->axes().front()->labelsBrush().color(), QColor(Qt::black));
  }
};

QTEST_MAIN(PlotWidgetTest)
#include "bondsim_plot_widget_test.moc"
