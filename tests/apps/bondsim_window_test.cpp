#include <QAction>
#include <QApplication>
#include <QFileInfo>
#include <QImage>
#include <QMenu>
#include <QSettings>
#include <QTabWidget>
#include <QTest>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>

#include "document_tab.h"
#include "model_document.h"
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

  // File > Open Recent lists the models opened, newest first, and opens them again
  void openRecentListsAndReopens() {
    QSettings().remove("recentFiles");
    bondsim::modeller::ModellerWindow window;
    auto* recent = window.findChild<QMenu*>("recentFiles");
    QVERIFY(recent != nullptr);
    Q_EMIT recent->aboutToShow();
    QCOMPARE(recent->actions().size(), 1);
    QCOMPARE(recent->actions().front()->text(), QString("(none)"));
    QVERIFY(!recent->actions().front()->isEnabled());
    const QString rlc = BONDSIM_SOURCE_DIR "/models/examples/rlc.bgm";
    const QString msd = BONDSIM_SOURCE_DIR "/models/examples/mass_spring_damper.bgm";
    QVERIFY(window.openFile(rlc));
    QVERIFY(window.openFile(msd));
    QVERIFY(window.openFile(rlc));  // once in the list, first again
    Q_EMIT recent->aboutToShow();
    QStringList shown;
    for (QAction* a : recent->actions()) shown << a->text();
    QCOMPARE(shown,
             (QStringList{QFileInfo(rlc).absoluteFilePath(), QFileInfo(msd).absoluteFilePath()}));
    const int tabs = window.documents()->count();
    recent->actions().at(1)->trigger();
    QCOMPARE(window.documents()->count(), tabs + 1);
    QCOMPARE(window.currentTab()->document()->filePath(), QFileInfo(msd).absoluteFilePath());
    QSettings().remove("recentFiles");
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
