// the canvas's view: a document opens fitted with a small margin and stays fitted as the window
// changes, until the user zooms; each document of a model comes back with its own view
#include <QApplication>
#include <QGraphicsView>
#include <QTest>

#include "diagram_scene.h"
#include "diagram_view.h"
#include "document_tab.h"
#include "modeller_window.h"

using namespace bondsim::modeller;

namespace {

// the diagram's items in viewport pixels
QRect itemsOnScreen(DocumentTab* tab) {
  return tab->view()->mapFromScene(tab->scene()->itemsBoundingRect()).boundingRect();
}

// true when the items fill the viewport to within the fit margin on one axis and fit on both
bool fitted(DocumentTab* tab) {
  const QRect items = itemsOnScreen(tab), port = tab->view()->viewport()->rect();
  const int m = DiagramView::kFitMargin;
  const bool inside = items.left() >= m - 2 && items.top() >= m - 2 &&
                      items.right() <= port.right() - m + 2 &&
                      items.bottom() <= port.bottom() - m + 2;
  const bool snug = std::abs(items.left() - m) <= 3 || std::abs(items.top() - m) <= 3 ||
                    tab->view()->zoom() >= DiagramView::kFitMaxZoom - 1e-9;
  return inside && snug;
}

}  // namespace

class BondsimViewTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void opensFittedAndStaysFittedUntilZoomed() {
    ModellerWindow window;
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openFile(BONDSIM_SOURCE_DIR "/models/robotino/robotino.bgm"));
    DocumentTab* tab = window.currentTab();
    QTRY_VERIFY_WITH_TIMEOUT(tab->view()->isFitted(), 30000);
    QVERIFY2(fitted(tab), qPrintable(QString("items %1,%2 %3x%4 in a %5x%6 view")
                                         .arg(itemsOnScreen(tab).x())
                                         .arg(itemsOnScreen(tab).y())
                                         .arg(itemsOnScreen(tab).width())
                                         .arg(itemsOnScreen(tab).height())
                                         .arg(tab->view()->viewport()->width())
                                         .arg(tab->view()->viewport()->height())));
    // a bigger window: still fitted
    window.resize(1600, 1000);
    QTRY_VERIFY_WITH_TIMEOUT(fitted(tab), 30000);
    // zoomed by the user: left alone by resizes
    tab->view()->zoomBy(2.0);
    QVERIFY(!tab->view()->isFitted());
    const double zoom = tab->view()->zoom();
    window.resize(1300, 820);
    QTest::qWait(0);
    QCOMPARE(tab->view()->zoom(), zoom);
    // View > Fit fits again
    window.action("fit")->trigger();
    QVERIFY(tab->view()->isFitted());
    QVERIFY(fitted(tab));
  }

  void eachDocumentKeepsItsOwnView() {
    ModellerWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openFile(BONDSIM_SOURCE_DIR "/models/robotino/robotino.bgm"));
    DocumentTab* tab = window.currentTab();
    QTRY_VERIFY_WITH_TIMEOUT(tab->view()->isFitted(), 30000);
    tab->view()->zoomBy(2.0);
    const double topZoom = tab->view()->zoom();
    const QPointF topCentre = tab->view()->look().centre;
    QVERIFY(tab->openPath({"Chassis"}));
    QTRY_VERIFY_WITH_TIMEOUT(tab->view()->isFitted() && fitted(tab), 30000);
    tab->view()->zoomBy(0.8);
    const double chassisZoom = tab->view()->zoom();
    QVERIFY(tab->goUp());
    QCOMPARE(tab->view()->zoom(), topZoom);
    // the same centre, give or take the breadcrumb bar's change of height
    const QPointF moved = tab->view()->look().centre - topCentre;
    QVERIFY2(moved.manhattanLength() * topZoom < 16,
             qPrintable(QString("moved by %1, %2").arg(moved.x()).arg(moved.y())));
    QVERIFY(tab->openPath({"Chassis"}));
    QCOMPARE(tab->view()->zoom(), chassisZoom);
    // a document not seen before opens fitted
    QVERIFY(tab->goUp());
    QVERIFY(tab->openPath({"Wheel1"}));
    QTRY_VERIFY_WITH_TIMEOUT(tab->view()->isFitted() && fitted(tab), 30000);
  }
};

QTEST_MAIN(BondsimViewTest)
#include "bondsim_view_test.moc"
