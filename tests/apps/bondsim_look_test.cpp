// how the modeller's window looks: the canvas keeps most of a 1280x800 window, and the
// diagram and the plots follow a dark palette
#include <QApplication>
#include <QChart>
#include <QDockWidget>
#include <QImage>
#include <QPainter>
#include <QTabWidget>
#include <QTest>

#include "bondsim/ui/plot_widget.h"
#include "diagram_colours.h"
#include "diagram_scene.h"
#include "document_tab.h"
#include "model_document.h"
#include "modeller_window.h"
#include "plot_panel.h"
#include "run_panel.h"

using namespace bondsim::modeller;

namespace {

const QString kRobotino = QString(BONDSIM_SOURCE_DIR) + "/models/robotino/robotino.bgm";

QPalette darkPalette() {
  QPalette p;
  p.setColor(QPalette::Window, QColor(45, 45, 48));
  p.setColor(QPalette::WindowText, QColor(225, 225, 225));
  p.setColor(QPalette::Base, QColor(30, 30, 32));
  p.setColor(QPalette::AlternateBase, QColor(40, 40, 42));
  p.setColor(QPalette::Text, QColor(230, 230, 230));
  p.setColor(QPalette::Button, QColor(50, 50, 52));
  p.setColor(QPalette::ButtonText, QColor(225, 225, 225));
  p.setColor(QPalette::Highlight, QColor(80, 140, 230));
  p.setColor(QPalette::HighlightedText, Qt::white);
  p.setColor(QPalette::ToolTipBase, QColor(60, 60, 62));
  p.setColor(QPalette::ToolTipText, QColor(230, 230, 230));
  return p;
}

// the share of pixels of `image` lighter than `lightness`
double lightShare(const QImage& image, int lightness) {
  long light = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      light += QColor(image.pixel(x, y)).lightness() > lightness;
  return static_cast<double>(light) / (static_cast<double>(image.width()) * image.height());
}

}  // namespace

class BondsimLookTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase() {
    QCoreApplication::setOrganizationName("BondSimTest");
    QCoreApplication::setApplicationName("bondsim_look_test");
  }

  // at 1280x800 the docks give way: the canvas keeps at least 60 % of the width and of the
  // height of the window's inside, with every dock shown
  void theCanvasKeepsMostOfTheWindow() {
    ModellerWindow window;
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openFile(kRobotino));
    QTRY_COMPARE(window.size(), QSize(1280, 800));
    // measured with the plots of a run in their dock (their legends and axes want room)
    RunChoice choice;
    choice.run = window.currentTab()->document()->model().run;
    choice.run.endTime = 0.5;
    QVERIFY(window.run(choice));
    QTRY_VERIFY_WITH_TIMEOUT(!window.runPanel()->isRunning(), 120000);
    QVERIFY(window.plotPanel()->plot("outputs") != nullptr);
    for (int i = 0; i < 3; ++i) QCoreApplication::processEvents();  // the layout settles
    for (auto* dock : window.findChildren<QDockWidget*>())
      QVERIFY2(!dock->isHidden(), qPrintable(dock->objectName()));
    QWidget* canvas = window.centralWidget();
    const double width = double(canvas->width()) / window.width();
    const double height = double(canvas->height()) / window.height();
    qInfo(
        "canvas %dx%d of 1280x800: %.0f %% of the width, %.0f %% of the height, %.0f %% of the "
        "area",
        canvas->width(), canvas->height(), 100 * width, 100 * height, 100 * width * height);
    QVERIFY2(width >= 0.6, qPrintable(QString::number(width)));
    QVERIFY2(height >= 0.6, qPrintable(QString::number(height)));
    // and Reset Layout brings that back after the docks were dragged wide
    auto* plots = window.findChild<QDockWidget*>("Plots");
    window.resizeDocks({plots}, {700}, Qt::Horizontal);
    QTRY_VERIFY(canvas->width() < 0.6 * window.width());
    window.action("resetLayout")->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(canvas->width() >= 0.6 * window.width(), 10000);
  }

  // a dark palette: a dark canvas with light ink, and dark plots with light text
  void aDarkPaletteIsLegible() {
    const QPalette before = QApplication::palette();
    QApplication::setPalette(darkPalette());
    {
      ModellerWindow window;
      window.show();
      QVERIFY(QTest::qWaitForWindowExposed(&window));
      QVERIFY(window.openFile(kRobotino));
      QVERIFY(window.currentTab()->openPath({"Chassis"}));
      DiagramScene& scene = *window.currentTab()->scene();
      const DiagramColours colours = diagramColours(scene.palette());
      QCOMPARE(colours.background, QColor(30, 30, 32));
      QVERIFY(colours.ink.lightness() > 180);
      QVERIFY(colours.signal.lightness() > 100);
      QVERIFY(colours.wordFill.lightness() < 80);
      // drawn: mostly dark, with light ink on it
      const QRectF area = scene.itemsBoundingRect();
      QImage image(area.size().toSize(), QImage::Format_RGB32);
      image.fill(Qt::red);
      {
        QPainter painter(&image);
        scene.render(&painter, QRectF(QPointF(0, 0), area.size()), area);
      }
      QVERIFY2(lightShare(image, 128) < 0.2, qPrintable(QString::number(lightShare(image, 128))));
      QVERIFY2(lightShare(image, 180) > 0.005, qPrintable(QString::number(lightShare(image, 180))));
      // the plots: the chart's background and text come from the palette
      auto* plot = new bondsim::ui::PlotWidget(&window);
      QCOMPARE(plot->chart()->backgroundBrush().color(), QColor(30, 30, 32));
      QCOMPARE(plot->chart()->titleBrush().color(), QColor(230, 230, 230));
      // a palette changed while the window is open is followed too
      QPalette light = darkPalette();
      light.setColor(QPalette::Base, Qt::white);
      light.setColor(QPalette::Text, Qt::black);
      QApplication::setPalette(light);
      QTRY_COMPARE(diagramColours(scene.palette()).background, QColor(Qt::white));
    }
    QApplication::setPalette(before);
  }
};

QTEST_MAIN(BondsimLookTest)
#include "bondsim_look_test.moc"
