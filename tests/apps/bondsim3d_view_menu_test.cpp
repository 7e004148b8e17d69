// the viewer's View > Save Screenshot and the one shortcut scheme of both apps
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QImage>
#include <QMap>
#include <QMenuBar>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeWidget>

#include "bondsim/ui/surface_format.h"
#include "bondsim/ui/vtk_widget.h"
#include "main_window.h"
#include "modeller_window.h"
#include "pipe_controller.h"
#include "playback_menu.h"
#include "scene_view.h"
#include "tree_pane.h"
#include "viewer_gui_helpers.h"

using namespace bondsim::viewer;

namespace {

// every action of a menu bar with a shortcut, by its key, named without '&' and "..."
QMap<QString, QString> shortcuts(QMenuBar* bar) {
  QMap<QString, QString> out;
  std::function<void(const QList<QAction*>&)> walk = [&](const QList<QAction*>& actions) {
    for (QAction* a : actions) {
      if (a->menu() != nullptr) walk(a->menu()->actions());
      for (const QKeySequence& k : a->shortcuts()) {
        QString name = a->text().remove('&');
        name.remove("...");
        const QString key = k.toString(QKeySequence::PortableText);
        if (out.contains(key) && out[key] != name) {
          out[key] += " | " + name;  // one key, two actions: reported below
        } else {
          out[key] = name;
        }
      }
    }
  };
  walk(bar->actions());
  return out;
}

// the share of pixels that differ from the view's background colour
double nonBackground(const QImage& image) {
  const QColor bg = QColor::fromRgbF(kBackground[0], kBackground[1], kBackground[2]);
  long n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (std::abs(c.red() - bg.red()) + std::abs(c.green() - bg.green()) +
              std::abs(c.blue() - bg.blue()) >
          30) {
        ++n;
      }
    }
  }
  return static_cast<double>(n) / (static_cast<double>(image.width()) * image.height());
}

}  // namespace

class ViewMenuTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void saveScreenshotWritesTheViewAsPng() {
    MainWindow w;
    const QString opened = bondsim::viewer::test::showNestedArm(w);
    QVERIFY2(opened.isEmpty(), qPrintable(opened));
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString file = dir.filePath("shot.png");
    w.setScreenshotQuestion([&] { return file; });
    QCOMPARE(w.screenshotAction()->shortcut(), QKeySequence("Ctrl+Shift+E"));
    w.screenshotAction()->trigger();
    QImage shot(file);
    QVERIFY2(!shot.isNull(), qPrintable(file));
    QCOMPARE(shot.size(), w.activeView()->pixelSize());
    QVERIFY(shot.width() > 100 && shot.height() > 100);
    // the arm is in it, not an empty background
    const double drawn = nonBackground(shot);
    QVERIFY2(drawn > 0.01 && drawn < 0.9, qPrintable(QString::number(drawn)));
    QVERIFY(!QDir(dir.path()).entryList(QDir::Files).filter(".tmp").size());

    // a folder cannot be written over; the message names it
    QString error;
    QVERIFY(!w.saveScreenshot(dir.path(), &error));
    QVERIFY2(error.contains(dir.path()), qPrintable(error));
    QVERIFY2(error.contains("directory"), qPrintable(error));
    // a hidden view has no picture
    w.hide();
    QVERIFY(!w.saveScreenshot(dir.filePath("hidden.png"), &error));
    QVERIFY2(error.contains("the 3D view is not shown"), qPrintable(error));
    QVERIFY(!QFile::exists(dir.filePath("hidden.png")));
  }

  // the tree keeps its own Home; the playback keys work once the 3D view is clicked
  void keysReachThePlaybackFromTheView() {
    MainWindow w;
    const QString opened = bondsim::viewer::test::showNestedArm(w);
    QVERIFY2(opened.isEmpty(), qPrintable(opened));
    QApplication::setActiveWindow(&w);
    w.treePane()->setFocus();
    QTRY_VERIFY(w.treePane()->hasFocus());
    int resets = 0;
    connect(w.resetViewAction(), &QAction::triggered, this, [&resets] { ++resets; });
    QTreeWidgetItem* first = w.treePane()->topLevelItem(0);
    w.treePane()->setCurrentItem(first->child(2));
    QTest::keyClick(w.treePane(), Qt::Key_Home);
    QCOMPARE(w.treePane()->currentItem(), first);  // the tree's Home, not Reset View
    QCOMPARE(resets, 0);
    // a click into the 3D view takes the keyboard
    QWidget* vtk = w.activeView()->vtkWidget();
    QTest::mouseClick(vtk, Qt::LeftButton, {}, vtk->rect().center());
    QTRY_VERIFY(vtk->hasFocus());
    QTest::keyClick(vtk, Qt::Key_Home);
    QCOMPARE(resets, 1);
    QVERIFY(!w.pipe()->isPaused());
    QTest::keyClick(vtk, Qt::Key_Space);
    QVERIFY(w.pipe()->isPaused());
    QTest::keyClick(vtk, Qt::Key_Space);
    QVERIFY(!w.pipe()->isPaused());
    QTest::keyClick(vtk, Qt::Key_Period);
    QVERIFY(w.pipe()->isPaused());  // a step pauses first
    QVERIFY(w.playback()->pauseAction()->isChecked());
    QTest::keyClick(vtk, Qt::Key_BracketRight);  // from "as sent" to 1x, then 2x
    QCOMPARE(w.pipe()->speed(), 1.0);
    QTest::keyClick(vtk, Qt::Key_BracketRight);
    QCOMPARE(w.pipe()->speed(), 2.0);
    QTest::keyClick(vtk, Qt::Key_BracketLeft);
    QTest::keyClick(vtk, Qt::Key_BracketLeft);
    QCOMPARE(w.pipe()->speed(), 0.5);
  }

  void bothAppsFollowOneShortcutScheme() {
    MainWindow viewer;
    bondsim::modeller::ModellerWindow modeller;
    const QMap<QString, QString> v = shortcuts(viewer.menuBar());
    const QMap<QString, QString> m = shortcuts(modeller.menuBar());
    // no key means two things within an app
    for (auto it = v.begin(); it != v.end(); ++it) {
      QVERIFY2(!it.value().contains(" | "), qPrintable(it.key() + ": " + it.value()));
    }
    for (auto it = m.begin(); it != m.end(); ++it) {
      QVERIFY2(!it.value().contains(" | "), qPrintable(it.key() + ": " + it.value()));
    }
    // a key both apps use means the same in both: the export of the picture shown (the
    // modeller's diagram, the viewer's 3D view), and New (the viewer's File > New > Project)
    const QMap<QString, QString> same = {{"Save Screenshot", "Export Diagram"}, {"Project", "New"}};
    for (auto it = v.begin(); it != v.end(); ++it) {
      if (!m.contains(it.key())) continue;
      const QString ours = same.value(it.value(), it.value());
      QVERIFY2(ours == m[it.key()],
               qPrintable(it.key() + ": viewer " + it.value() + ", modeller " + m[it.key()]));
    }
    // Ctrl+R rotates in the modeller and is not Reset View in the viewer
    QCOMPARE(m.value("Ctrl+R"), QString("Rotate"));
    QVERIFY(!v.contains("Ctrl+R"));
    QCOMPARE(v.value("Home"), QString("Reset View"));
    QCOMPARE(viewer.resetViewAction()->shortcut(), QKeySequence(Qt::Key_Home));
    // Qt's standard keys where there are some
    QCOMPARE(v.value(QKeySequence(QKeySequence::Open).toString()), QString("Open"));
    QCOMPARE(v.value(QKeySequence(QKeySequence::Save).toString()), QString("Save"));
    QCOMPARE(v.value(QKeySequence(QKeySequence::Undo).toString()), QString("Undo"));
    QCOMPARE(v.value(QKeySequence(QKeySequence::Refresh).toString()), QString("Create 3D Scene"));
    QCOMPARE(v.value("Space"), QString("Pause"));
    QCOMPARE(v.value("."), QString("Step"));
  }
};

int main(int argc, char** argv) {
  bondsim::ui::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("BondSimTest");
  ViewMenuTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "bondsim3d_view_menu_test.moc"
