// the tree editor: schema-driven inserts, delete, undo/redo, the XML pane, save and reopen
#include <vtkMatrix4x4.h>
#include <QApplication>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QSettings>
#include <QSyntaxHighlighter>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <cmath>
#include <numbers>

#include "angle_turns.h"
#include "bondsim/render/scene_actors.h"
#include "bondsim/scene/schema.h"
#include "bondsim/scene/xml_reader.h"
#include "bondsim/scene/xml_writer.h"
#include "bondsim/ui/surface_format.h"
#include "insert_dialog.h"
#include "joints_dock.h"
#include "main_window.h"
#include "probes_dock.h"
#include "scene_view.h"
#include "tree_editor.h"
#include "tree_pane.h"
#include "viewer_gui_helpers.h"

using namespace bondsim::viewer;

namespace {

QStringList names(const std::vector<std::string>& v) {
  QStringList out;
  for (const auto& s : v) out << QString::fromStdString(s);
  return out;
}

// the names the modal insert dialog offers once `trigger` opens it; the dialog is cancelled
QStringList dialogOffer(const std::function<void()>& trigger) {
  QStringList seen;
  QTimer::singleShot(0, [&seen] {
    auto* dialog = qobject_cast<InsertDialog*>(QApplication::activeModalWidget());
    if (dialog == nullptr) return;
    seen = dialog->offeredNames();
    seen.prepend("<shown>");
    dialog->reject();
  });
  trigger();
  return seen;
}

}  // namespace

class TreeEditTest : public QObject {
  Q_OBJECT

 private slots:
  void insertDeleteUndoRedoFollowedByTheXmlPane() {
    MainWindow w;
    QString error;
    QVERIFY2(w.openFile(FIXTURES "/two_boxes.xml", &error), qPrintable(error));
    SceneDocument* doc = w.activeDocument();
    const QString original = w.xmlPane()->toPlainText();
    QCOMPARE(original, doc->xmlText());

    w.treePane()->select({{}, -1});
    QVERIFY(w.treeEditor()->insertElement(InsertPlace::Child, "sphere"));
    QCOMPARE(doc->root().children.size(), size_t(3));
    QCOMPARE(doc->root().children[2]->name, std::string("sphere"));
    // required attributes are filled with valid values and a fresh id
    QCOMPARE(doc->root().children[2]->attributeOr("id", ""), std::string("2"));
    QVERIFY(w.xmlPane()->toPlainText().contains("<sphere id=\"2\" radius=\"0.1\"/>"));
    QVERIFY(doc->isModified());
    // the new element is selected in the tree
    QCOMPARE(w.treePane()->selection()->element, (ElementPath{2}));
    QCOMPARE(w.treePane()->currentItem()->text(0), QString("sphere"));

    // delete the cuboid: the render that uses it stays (the user fixes it), XML follows
    w.treePane()->select({{0}, -1});
    QVERIFY(w.treeEditor()->deleteSelection());
    QVERIFY(!w.xmlPane()->toPlainText().contains("<cuboid"));

    doc->undoStack()->undo();
    QVERIFY(w.xmlPane()->toPlainText().contains("<cuboid id=\"1\" name=\"big\" size=\"1 1 1\"/>"));
    doc->undoStack()->undo();
    QCOMPARE(w.xmlPane()->toPlainText(), original);
    QVERIFY(!doc->isModified());
    doc->undoStack()->redo();
    QVERIFY(w.xmlPane()->toPlainText().contains("<sphere"));
    // the Edit menu's redo action is the same stack's
    QVERIFY(w.treeEditor()->redoAction()->isEnabled());
    w.treeEditor()->redoAction()->trigger();
    QVERIFY(!w.xmlPane()->toPlainText().contains("<cuboid"));
    QCOMPARE(w.xmlPane()->toPlainText(), doc->xmlText());
  }

  void insertAboveBelowAndAttributes() {
    MainWindow w;
    QString error;
    QVERIFY2(w.openFile(FIXTURES "/two_boxes.xml", &error), qPrintable(error));
    SceneDocument* doc = w.activeDocument();
    w.treePane()->select({{1}, -1});  // the render
    QVERIFY(w.treeEditor()->insertElement(InsertPlace::Above, "probe"));
    QCOMPARE(doc->root().children[1]->name, std::string("probe"));
    QVERIFY(w.treeEditor()->insertElement(InsertPlace::Below, "joint"));
    QCOMPARE(doc->root().children[2]->name, std::string("joint"));
    QCOMPARE(doc->root().children[3]->name, std::string("render"));
    // a render already has ref and color: the dialog offers the rest only
    w.treePane()->select({{3}, -1});
    QCOMPARE(w.treeEditor()->offeredAttributes(InsertPlace::Child), QStringList({"id", "opacity"}));
    QVERIFY(w.treeEditor()->insertAttribute(InsertPlace::Child, "opacity"));
    QCOMPARE(doc->root().children[3]->attributeOr("opacity", "?"), std::string("1"));
    // in-place edits are validated by the schema
    const QString bad = w.treeEditor()->applyValue({3}, 2, "1.5");
    QVERIFY2(bad.contains("opacity"), qPrintable(bad));
    QCOMPARE(doc->root().children[3]->attributeOr("opacity", "?"), std::string("1"));
    QVERIFY(w.treeEditor()->applyValue({3}, 2, "0.25").isEmpty());
    QVERIFY(w.xmlPane()->toPlainText().contains("opacity=\"0.25\""));
    // a required attribute cannot be deleted; an optional one can
    w.treePane()->select({{3}, 0});
    QVERIFY(!w.treeEditor()->deleteSelection());
    w.treePane()->select({{3}, 2});
    QVERIFY(w.treeEditor()->deleteSelection());
    QVERIFY(!doc->root().children[3]->hasAttribute("opacity"));
  }

  void valuesAreEditedInPlaceAndValidated() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QString error;
    QVERIFY2(w.openFile(FIXTURES "/two_boxes.xml", &error), qPrintable(error));
    SceneDocument* doc = w.activeDocument();
    // the tree's context menu carries the Edit actions
    QStringList texts;
    for (QAction* a : w.treePane()->actions()) texts << a->text();
    QVERIFY(texts.contains("Insert &Element as Child..."));
    QVERIFY(texts.contains("&Undo"));
    auto typeInto = [&](const TreeSelection& where, const QString& text) {
      w.treePane()->setFocus();
      w.treePane()->select(where);
      w.treeEditor()->editValue();
      QLineEdit* editor = nullptr;
      for (QLineEdit* e : w.treePane()->findChildren<QLineEdit*>()) {
        if (e->isVisible()) editor = e;
      }
      QVERIFY(editor != nullptr);
      QCOMPARE(editor->text(), QString("1 1 1"));
      editor->selectAll();
      QTest::keyClicks(editor, text);
      QTest::keyClick(editor, Qt::Key_Return);
    };
    QString message;
    QObject::connect(w.treeEditor(), &TreeEditor::message,
                     [&message](const QString& m) { message = m; });
    typeInto({{0}, 2}, "1 2");
    QTRY_VERIFY(!message.isEmpty());
    QCOMPARE(message, QString("size: expected three positive numbers, got '1 2'"));
    QCOMPARE(doc->root().children[0]->attributeOr("size", ""), std::string("1 1 1"));
    QVERIFY(!doc->isModified());
    typeInto({{0}, 2}, "0.5 2 0.25");
    QTRY_COMPARE(doc->root().children[0]->attributeOr("size", ""), std::string("0.5 2 0.25"));
    QVERIFY(w.xmlPane()->toPlainText().contains("size=\"0.5 2 0.25\""));
    QCOMPARE(w.treePane()->currentItem()->text(0), QString("size = 0.5 2 0.25"));
    doc->undoStack()->undo();
    QCOMPARE(doc->root().children[0]->attributeOr("size", ""), std::string("1 1 1"));
  }

  void theInsertDialogOffersOnlyWhatTheSchemaAllows() {
    MainWindow w;
    QString error;
    QVERIFY2(w.openFile(FIXTURES "/two_boxes.xml", &error), qPrintable(error));
    const auto& schema = bondsim::scene::Schema::scene();
    w.treePane()->select({{}, -1});
    // inside an object root: the frame content
    QStringList offered = dialogOffer([&] { w.treeEditor()->insertElement(InsertPlace::Child); });
    QCOMPARE(offered.value(0), QString("<shown>"));
    offered.removeFirst();
    QCOMPARE(offered, names(schema.allowedChildren("object", bondsim::scene::ElementRole::Root)));
    QVERIFY(!offered.contains("robot"));  // robots go in projects only
    QVERIFY(!offered.contains("link"));
    // a new joint: link first, and only once
    QVERIFY(w.treeEditor()->insertElement(InsertPlace::Child, "joint"));
    offered = w.treeEditor()->offeredElements(InsertPlace::Child);
    QCOMPARE(offered, names(schema.allowedChildren("joint")));
    QVERIFY(w.treeEditor()->insertElement(InsertPlace::Child, "link"));
    w.treePane()->select({{2}, -1});
    offered = w.treeEditor()->offeredElements(InsertPlace::Child);
    QVERIFY(!offered.contains("link"));
    QVERIFY(offered.contains("cuboid"));
    // nothing may go above the link
    w.treePane()->select({{2, 0}, -1});
    QVERIFY(w.treeEditor()->offeredElements(InsertPlace::Above).isEmpty());
    QCOMPARE(w.treeEditor()->offeredElements(InsertPlace::Child),
             QStringList({"pre", "drive", "post"}));
    QVERIFY(!w.treeEditor()->insertElement(InsertPlace::Above, "cuboid"));
    // inside a link: pre, drive, post in that order
    QVERIFY(w.treeEditor()->insertElement(InsertPlace::Child, "drive"));
    w.treePane()->select({{2, 0}, -1});
    QCOMPARE(w.treeEditor()->offeredElements(InsertPlace::Child), QStringList({"post"}));
    w.treePane()->select({{2, 0, 0}, -1});
    QCOMPARE(w.treeEditor()->offeredElements(InsertPlace::Above), QStringList({"pre"}));
    QCOMPARE(w.treeEditor()->offeredElements(InsertPlace::Below), QStringList({"post"}));
    // bodies have no children; nothing goes beside the root
    w.treePane()->select({{0}, -1});
    offered = dialogOffer([&] { w.treeEditor()->insertElement(InsertPlace::Child); });
    QCOMPARE(offered, QStringList({"<shown>"}));
    w.treePane()->select({{}, -1});
    QVERIFY(w.treeEditor()->offeredElements(InsertPlace::Below).isEmpty());
    // a project holds references only
    w.newDocument(ModelKind::Project);
    w.treePane()->select({{}, -1});
    QCOMPARE(w.treeEditor()->offeredElements(InsertPlace::Child),
             names(schema.allowedChildren("project", bondsim::scene::ElementRole::Root)));
  }

  void cutCopyPaste() {
    MainWindow w;
    QString error;
    QVERIFY2(w.openFile(FIXTURES "/two_boxes.xml", &error), qPrintable(error));
    SceneDocument* doc = w.activeDocument();
    w.treePane()->select({{}, -1});
    QVERIFY(w.treeEditor()->insertElement(InsertPlace::Child, "joint"));
    w.treePane()->select({{1}, -1});  // the render
    QVERIFY(w.treeEditor()->cutSelection());
    QCOMPARE(doc->root().children.size(), size_t(2));
    w.treePane()->select({{1}, -1});  // the joint
    QVERIFY(w.treeEditor()->paste());
    QCOMPARE(doc->root().children[1]->children.back()->name, std::string("render"));
    QVERIFY(w.treeEditor()->copySelection());
    w.treePane()->select({{0}, -1});  // a cuboid takes no children, so it goes below
    QVERIFY(w.treeEditor()->paste());
    QCOMPARE(doc->root().children[1]->name, std::string("render"));
  }

  void saveAndReopenGiveTheSameFile() {
    QTemporaryDir dir;
    const QString file = dir.filePath("Edited.xml");
    QString xmlBefore;
    {
      MainWindow w;
      QString error;
      QVERIFY2(w.openFile(FIXTURES "/two_boxes.xml", &error), qPrintable(error));
      w.treePane()->select({{}, -1});
      QVERIFY(w.treeEditor()->insertElement(InsertPlace::Child, "cylinder"));
      QVERIFY(w.treeEditor()->applyValue({2}, 1, "0.25").isEmpty());
      QVERIFY2(w.saveActive(file, &error), qPrintable(error));
      QVERIFY(!w.activeDocument()->isModified());
      xmlBefore = w.xmlPane()->toPlainText();
    }
    QFile saved(file);
    QVERIFY(saved.open(QIODevice::ReadOnly));
    const QByteArray bytes = saved.readAll();
    QCOMPARE(QString::fromUtf8(bytes), xmlBefore);
    // no temporary file is left beside it
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList({"Edited.xml"}));
    MainWindow again;
    QString error;
    QVERIFY2(again.openFile(file, &error), qPrintable(error));
    QCOMPARE(again.xmlPane()->toPlainText(), xmlBefore);
    const QString copy = dir.filePath("Copy.xml");
    QVERIFY2(again.saveActive(copy, &error), qPrintable(error));
    QFile second(copy);
    QVERIFY(second.open(QIODevice::ReadOnly));
    QCOMPARE(second.readAll(), bytes);
  }

  void recentFilesAndHighlightedXml() {
    MainWindow w;
    QString error;
    QVERIFY2(w.openFile(FIXTURES "/two_boxes.xml", &error), qPrintable(error));
    const QStringList recent = QSettings().value("recentFiles").toStringList();
    QCOMPARE(recent.value(0), QFileInfo(FIXTURES "/two_boxes.xml").absoluteFilePath());
    QVERIFY(w.xmlPane()->document()->findChild<QSyntaxHighlighter*>() != nullptr);
    QVERIFY(w.xmlPane()->isReadOnly());
  }

  void newModelsGetUniqueMachineIds() {
    MainWindow w;
    SceneDocument* robot = w.newDocument(ModelKind::Robot);
    SceneDocument* tool = w.newDocument(ModelKind::Tool);
    QCOMPARE(robot->root().name, std::string("robot"));
    QCOMPARE(tool->root().name, std::string("tool"));
    QVERIFY(robot->root().attributeOr("id", "") != tool->root().attributeOr("id", ""));
    QVERIFY(std::stoll(robot->root().attributeOr("id", "0")) > 0);
    QCOMPARE(w.documentCount(), 2);
  }

  void unsavedChangesAreAskedAboutBeforeClosing() {
    MainWindow w;
    QString error;
    QVERIFY2(w.openFile(FIXTURES "/two_boxes.xml", &error), qPrintable(error));
    w.treePane()->select({{}, -1});
    QVERIFY(w.treeEditor()->insertElement(InsertPlace::Child, "sphere"));
    int asked = 0;
    w.setSaveQuestion([&](const QString& title) {
      ++asked;
      return title == "two_boxes.xml" ? QMessageBox::Cancel : QMessageBox::Save;
    });
    QVERIFY(!w.closeActive());
    QCOMPARE(asked, 1);
    QCOMPARE(w.documentCount(), 1);
    w.setSaveQuestion([&](const QString&) {
      ++asked;
      return QMessageBox::Discard;
    });
    QVERIFY(w.closeActive());
    QCOMPARE(asked, 2);
    QCOMPARE(w.documentCount(), 0);
    QVERIFY(w.xmlPane()->toPlainText().isEmpty());
  }

  void jointsDriveTransformsOnlyAndProbesFollow() {
    MainWindow w;
    const QString opened = bondsim::viewer::test::showNestedArm(w);
    QVERIFY2(opened.isEmpty(), qPrintable(opened));
    SceneView* view = w.activeView();
    QCOMPARE(view->actorCount(), 4);
    const int builds = view->actors()->geometryBuilds();
    QCOMPARE(w.jointsDock()->rowCount(), size_t(3));
    QTableWidget* table = w.probesDock()->table();
    QCOMPARE(table->rowCount(), 1);
    QCOMPARE(table->item(0, 0)->text(), QString("NestedArm/tip"));
    QCOMPARE(table->item(0, 1)->text(), QString("1.16000"));
    // 90 degrees on the turn joint: the tip swings to +y
    w.jointsDock()->spinBox(0)->setValue(90.0);
    QCOMPARE(table->item(0, 1)->text(), QString("0.00000"));
    QCOMPARE(table->item(0, 2)->text(), QString("1.16000"));
    QCOMPARE(view->actors()->geometryBuilds(), builds);
    // a pipe session's entry point: joint values by path
    w.activeDocument()->applyJointValues({{"NestedArm/Turn", 0.0}, {"NestedArm/Reach", 0.1}});
    QCOMPARE(table->item(0, 1)->text(), QString("1.26000"));
    QCOMPARE(w.jointsDock()->spinBox(0)->value(), 0.0);
    QCOMPARE(w.jointsDock()->spinBox(2)->value(), 0.1);
    QCOMPARE(view->actors()->geometryBuilds(), builds);
    // the actor of the hand carries the joint transform in its user matrix
    const auto& hand = view->actors()->actors().back();
    QVERIFY(std::abs(hand.placement->GetElement(0, 3) - 1.2) < 1e-12);
  }

  // a wheel that has turned 41.6 rad reads 6 turns + 223.49 degrees, not a pinned 360
  void jointsShowTheAngleWithinATurnAndTheTurns() {
    QCOMPARE(splitTurns(2383.5).turns, 6);
    QCOMPARE(splitTurns(2383.5).degrees, 223.5);
    QCOMPARE(splitTurns(-401.0).turns, -1);
    QCOMPARE(splitTurns(-401.0).degrees, -41.0);
    QCOMPARE(splitTurns(359.5).turns, 0);
    QCOMPARE(splitTurns(720.0).turns, 2);
    QCOMPARE(splitTurns(720.0).degrees, 0.0);
    QCOMPARE(joinTurns(6, 223.5), 2383.5);

    MainWindow w;
    const QString opened = bondsim::viewer::test::showNestedArm(w);
    QVERIFY2(opened.isEmpty(), qPrintable(opened));
    JointsDock* dock = w.jointsDock();
    QVERIFY(dock->turnsLabel(0) != nullptr);  // Turn is a rotation
    QVERIFY(dock->turnsLabel(2) == nullptr);  // Reach is a translation
    QCOMPARE(dock->turnsLabel(0)->text(), QString("0 turns"));
    w.activeDocument()->applyJointValues({{"NestedArm/Turn", 41.6}});
    const double degrees = 41.6 * 180.0 / std::numbers::pi;  // 2383.49...
    QCOMPARE(dock->turnsLabel(0)->text(), QString("6 turns"));
    QVERIFY(std::abs(dock->spinBox(0)->value() - (degrees - 2160.0)) < 0.005);
    // a new angle within the turn keeps the six turns
    dock->spinBox(0)->setValue(10.0);
    const double joint = w.activeDocument()->liveScene()->kinematics().jointValue(0);
    QVERIFY2(std::abs(joint - (2160.0 + 10.0) * std::numbers::pi / 180.0) < 1e-9,
             qPrintable(QString::number(joint)));
    QCOMPARE(dock->turnsLabel(0)->text(), QString("6 turns"));
    // backwards past a turn
    w.activeDocument()->applyJointValues({{"NestedArm/Turn", -7.0}});
    QCOMPARE(dock->turnsLabel(0)->text(), QString("-1 turn"));
    QVERIFY(std::abs(dock->spinBox(0)->value() - (-7.0 * 180.0 / std::numbers::pi + 360.0)) <
            0.005);
  }

  void createSceneRebuildsFromTheEditedTree() {
    MainWindow w;
    QString error;
    QVERIFY2(w.openFile(FIXTURES "/two_boxes.xml", &error), qPrintable(error));
    QCOMPARE(w.activeView()->actorCount(), 1);
    w.treePane()->select({{}, -1});
    QVERIFY(w.treeEditor()->insertElement(InsertPlace::Child, "render"));
    QVERIFY2(w.createScene(&error), qPrintable(error));
    QCOMPARE(w.activeView()->actorCount(), 2);
    // a broken tree keeps the old scene and names the file
    QVERIFY(w.treeEditor()->applyValue({2}, 0, "7").isEmpty());
    QVERIFY(!w.createScene(&error));
    QVERIFY2(error.contains("two_boxes.xml"), qPrintable(error));
    QVERIFY2(!error.contains(".bondsim3d-"), qPrintable(error));
    QCOMPARE(w.activeView()->actorCount(), 2);
  }
};

int main(int argc, char** argv) {
  bondsim::ui::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("BondSimTest");
  TreeEditTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "bondsim3d_tree_edit_test.moc"
