#include <QAction>
#include <QApplication>
#include <QImage>
#include <QTabWidget>
#include <QTest>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>

#include "modeller_window.h"
#include "palette_widget.h"

// the modeller's empty main window opens and closes; its palette entries
class ModellerWindowTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void opensAndClosesThroughQuit() {
    bondsim::modeller::ModellerWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QCOMPARE(window.windowTitle(), QString("BondSim"));
    QCOMPARE(window.documents()->count(), 0);
    window.quitAction()->trigger();
    QVERIFY(!window.isVisible());
  }

  // every built-in palette entry shows its symbol and says what it is and its equations
  void paletteEntriesShowSymbolsAndEquations() {
    bondsim::modeller::ModellerWindow window;
    int entries = 0;
    for (QTreeWidgetItemIterator it(window.palette()); *it; ++it) {
      const QString key = (*it)->data(0, Qt::UserRole).toString();
      if (!key.startsWith("kind:")) continue;
      ++entries;
      const QString tip = (*it)->toolTip(0);
      QVERIFY2(tip.startsWith(key.mid(5) + ": "), qPrintable(key + " -> " + tip));
      QVERIFY2(tip.contains("double-click"), qPrintable(tip));
      const QImage icon = (*it)->icon(0).pixmap(32, 20).toImage();
      QVERIFY2(!icon.isNull(), qPrintable(key));
      int inked = 0;  // pixels of the drawn symbol
      for (int y = 0; y < icon.height(); ++y)
        for (int x = 0; x < icon.width(); ++x) inked += qAlpha(icon.pixel(x, y)) > 100 ? 1 : 0;
      QVERIFY2(inked > 12, qPrintable(key + QString(": %1 inked pixels").arg(inked)));
    }
    QCOMPARE(entries, 20);
    const auto tipOf = [&](const QString& key) {
      for (QTreeWidgetItemIterator it(window.palette()); *it; ++it)
        if ((*it)->data(0, Qt::UserRole).toString() == key) return (*it)->toolTip(0);
      return QString();
    };
    QVERIFY(tipOf("kind:C").startsWith("C: capacitor. State q with q' = f, and e = E(q)."));
    QVERIFY(tipOf("kind:1").startsWith("1: one junction. Every flow is equal"));
    QVERIFY(tipOf("kind:integrator").startsWith("integrator: integrator. State y with y' = u"));
  }
};

QTEST_MAIN(ModellerWindowTest)
#include "bondsim_window_test.moc"
