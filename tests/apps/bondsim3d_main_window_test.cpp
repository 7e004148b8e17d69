#include <QApplication>
#include <QDir>
#include <QMenu>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>

#include "bondsim/ui/surface_format.h"
#include "main_window.h"
#include "scene_view.h"
#include "tree_pane.h"

using bondsim::viewer::MainWindow;

// the viewer's main frame: two tabs on the left, 3D documents on the right
class MainWindowTest : public QObject {
  Q_OBJECT

 private slots:
  void startsEmptyWithTreeAndXmlTabs() {
    MainWindow window;
    QCOMPARE(window.leftTabs()->count(), 2);
    QCOMPARE(window.leftTabs()->tabText(0), QString("Tree View"));
    QCOMPARE(window.leftTabs()->tabText(1), QString("XML Output"));
    QVERIFY(window.xmlPane()->isReadOnly());
    QVERIFY(window.activeView() == nullptr);
  }

  void openingAFileFillsTreeXmlAndScene() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QString error;
    QVERIFY2(window.openFile(FIXTURES "/two_boxes.xml", &error), qPrintable(error));
    QTreeWidgetItem* root = window.treePane()->topLevelItem(0);
    QVERIFY(root != nullptr);
    QCOMPARE(root->text(0), QString("object"));
    QCOMPARE(root->child(0)->text(0), QString("id = 7001"));
    QCOMPARE(root->child(2)->text(0), QString("cuboid"));
    const QString xml = window.xmlPane()->toPlainText();
    QVERIFY2(xml.contains("<object id=\"7001\" name=\"TwoBoxes\">"), qPrintable(xml));
    QVERIFY(window.activeView() != nullptr);
    QCOMPARE(window.activeView()->actorCount(), 1);
  }

  void menusOfferFilesEditingSceneAndViews() {
    MainWindow window;
    QStringList menus, entries;
    for (QAction* top : window.menuBar()->actions()) {
      menus << top->text();
      if (QMenu* m = top->menu()) {
        for (QAction* a : m->actions()) {
          entries << a->text();
          if (a->menu() != nullptr) {
            for (QAction* sub : a->menu()->actions()) entries << sub->text();
          }
        }
      }
    }
    QCOMPARE(menus, QStringList({"&File", "&Edit", "&Scene", "&View", "&Help"}));
    for (const char* e : {"&Robot",
                          "&Tool",
                          "&Object",
                          "&Project",
                          "Open &Project...",
                          "&Open...",
                          "Recent &Files",
                          "Import &URDF...",
                          "&Save",
                          "Save &As...",
                          "&Undo",
                          "&Redo",
                          "Insert &Element as Child...",
                          "Insert Element &Above...",
                          "Insert Element &Below...",
                          "Insert A&ttribute...",
                          "&Delete",
                          "Cu&t",
                          "&Copy",
                          "&Paste",
                          "&Create 3D Scene",
                          "&Reset View",
                          "&Top",
                          "&Front",
                          "&Iso",
                          "Joints",
                          "Probes"}) {
      QVERIFY2(entries.contains(e), e);
    }
  }

  void importingAUrdfWritesTheRobotAndOpensIt() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QTemporaryDir root;
    QVERIFY(QDir(root.path()).mkdir("Robots"));
    const QString robot = root.path() + "/Robots/Arm6.xml";
    QString error;
    QVERIFY2(
        window.importUrdf(BONDSIM_SOURCE_DIR "/tests/scene/data/urdf/arm6.urdf", robot, &error),
        qPrintable(error));
    QVERIFY(QFileInfo::exists(robot));
    QCOMPARE(window.documentCount(), 1);
    QVERIFY(window.activeView() != nullptr);
    // arm6 has seven visuals (base_link to link6): each is one object in the 3D view
    QCOMPARE(window.activeView()->actorCount(), 7);
    QVERIFY(window.xmlPane()->toPlainText().contains("<robot id="));
    QVERIFY(window.xmlPane()->toPlainText().contains("name=\"Arm6\""));
  }

  void aRefusedUrdfOpensNothingAndSaysWhy() {
    MainWindow window;
    QTemporaryDir root;
    QVERIFY(QDir(root.path()).mkdir("Robots"));
    const QString robot = root.path() + "/Robots/Bad.xml";
    QString error;
    QVERIFY(!window.importUrdf(BONDSIM_SOURCE_DIR "/tests/scene/data/urdf/malformed_loop.urdf",
                               robot, &error));
    QVERIFY2(error.contains("malformed_loop.urdf:10: <link name=\"a\">"), qPrintable(error));
    QVERIFY(!QFileInfo::exists(robot));
    QCOMPARE(window.documentCount(), 0);
  }

  void aBrokenFileIsRefusedWithItsLine() {
    MainWindow window;
    QString error;
    QVERIFY(!window.openFile(FIXTURES "/malformed_not_xml.xml", &error));
    QVERIFY2(error.contains("malformed_not_xml.xml:"), qPrintable(error));
    QVERIFY(window.activeView() == nullptr);
  }
};

int main(int argc, char** argv) {
  bondsim::ui::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  MainWindowTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "bondsim3d_main_window_test.moc"
