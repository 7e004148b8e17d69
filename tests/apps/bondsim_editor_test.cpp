// the modeller's editing: every edit undoes and redoes, files round-trip, refusals explain
#include <QApplication>
#include <QClipboard>
#include <QDropEvent>
#include <QGroupBox>
#include <QLineEdit>
#include <QMimeData>
#include <QPushButton>
#include <QStatusBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <functional>

#include <map>

#include "bondsim/bondgraph/model_compare.h"
#include "bondsim_gui_helpers.h"
#include "component_factory.h"
#include "component_item.h"
#include "diagram_view.h"
#include "palette_widget.h"
#include "parameter_dialog.h"

using namespace bondsim::modeller;
using bondsim::bondgraph::ElementKind;
using bondsim::bondgraph::PortKind;
using bondsim::bondgraph::PowerDirection;

namespace {

const QString kExamples = BONDSIM_SOURCE_DIR "/models/examples/";

// the position of a port in view (widget) coordinates
QPoint viewPoint(DocumentTab* tab, const bondsim::bondgraph::EndPoint& end) {
  return tab->view()->mapFromScene(*tab->scene()->portPosition(end));
}

}  // namespace

class ModellerEditorTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  // every kind of edit is one command: undo restores the text before, redo the text after
  void everyEditUndoesAndRedoes() {
    ModellerWindow window;
    QVERIFY(window.openFile(kExamples + "hierarchical_vector.bgm"));
    DocumentTab* tab = window.currentTab();
    ModelDocument& doc = *tab->document();
    QUndoStack* stack = doc.undoStack();
    QAction* undo = window.action("undo");
    QAction* redo = window.action("redo");
    int kinds = 0;
    const auto check = [&](const char* what, const std::function<EditResult()>& edit) {
      const std::string before = testing::modelText(doc);
      const int count = stack->count();
      const EditResult refusal = edit();
      QVERIFY2(!refusal,
               qPrintable(QString(what) + ": " + QString::fromStdString(refusal.value_or(""))));
      QCOMPARE(stack->count(), count + 1);
      const std::string after = testing::modelText(doc);
      QVERIFY2(after != before, what);
      undo->trigger();
      QCOMPARE(testing::modelText(doc), before);
      redo->trigger();
      QCOMPARE(testing::modelText(doc), after);
      ++kinds;
    };
    using bondsim::bondgraph::Point;
    check("add", [&] {
      return addComponent(doc, {}, makeComponent(ElementKind::C, "C1", {100, 400}));
    });
    check("add library", [&] {
      return addLibraryComponent(doc, {}, BONDSIM_SOURCE_DIR "/models/library", "Oscillator",
                                 {500, 400});
    });
    check("new component", [&] { return newWordComponent(doc, {}, {300, 500}); });
    check("move", [&] {
      return moveComponents(doc, {}, {{"C1", Point{120, 420}}, {"Plot", Point{560, 220}}});
    });
    check("rotate", [&] { return rotateComponents(doc, {}, {"C1", "Forces"}, 90); });
    check("flip", [&] { return flipComponents(doc, {}, {"C1"}); });
    check("align", [&] {
      return alignComponents(doc, {}, {"Forces", "Osc", "C1"}, AlignEdge::Top);
    });
    check("port inside", [&] {
      bondsim::bondgraph::PortSpec spec{"p", PortKind::Power, PowerDirection::Out, 1};
      return addDocumentPort(doc, {"Component"}, spec, {0, 200});
    });
    check("bond", [&] { return connectPorts(doc, {}, {"Component", "p", -1}, {"C1", "p", -1}); });
    check("component port", [&] {
      return addComponentPort(
          doc, {}, "Plot",
          testing::makePort("v3", PortKind::SignalIn, PowerDirection::In, "left", 0.9));
    });
    check("signal", [&] {
      return connectPorts(doc, {}, {"Plot", "v3", -1}, {"Oscillator", "v", -1});
    });
    check("route", [&] {
      return setRoute(doc, {}, ConnectionRef{true, 0}, {{420, 200}, {440, 150}});
    });
    check("values", [&] { return setComponentValues(doc, {}, "Osc", {}, {{"m2", "3*M", "", 0}}); });
    check("document parameters", [&] {
      return setDocumentParameters(doc, {}, {{"M", "0.75", "kg", 0}});
    });
    check("run settings", [&] {
      auto run = doc.model().run;
      run.endTime = 7;
      return setRunSettings(doc, run);
    });
    check("remove port", [&] { return removeComponentPort(doc, {}, "Plot", "v3"); });
    check("delete", [&] {
      return removeItems(doc, {}, Selection{{"C1"}, {ConnectionRef{false, 0}}});
    });
    Selection forces{{"Forces"}, {}};
    const std::string clip = copyItems(doc, {}, forces);
    QVERIFY(clip.find("name=\"Forces\"") != std::string::npos);
    check("paste", [&] { return pasteItems(doc, {}, clip, {40, 40}); });
    QVERIFY(doc.document({})->component("Forces1") != nullptr);
    check("edit inside", [&] {
      return moveComponents(doc, {"Forces"}, {{"F1", Point{220, 100}}});
    });
    QCOMPARE(kinds, 19);
    // undo everything: back to the file as read
    while (stack->canUndo()) undo->trigger();
    QCOMPARE(QByteArray::fromStdString(testing::modelText(doc)),
             testing::fileBytes(kExamples + "hierarchical_vector.bgm"));
    QVERIFY(!doc.isModified());
  }

  // refused edits leave no command and say why
  void refusedEditsSayWhy() {
    ModellerWindow window;
    QVERIFY(window.openFile(kExamples + "hierarchical_vector.bgm"));
    ModelDocument& doc = *window.currentTab()->document();
    const int count = doc.undoStack()->count();
    EditResult r = connectPorts(doc, {}, {"Forces", "out", -1}, {"Plot", "v1", -1});
    QCOMPARE(QString::fromStdString(*r),
             QString("cannot connect power port 'Forces.out' to signal input port 'Plot.v1': bonds "
                     "join power ports only"));
    QVERIFY(!addComponent(doc, {}, makeComponent(ElementKind::C, "C1", {100, 400})));
    r = connectPorts(doc, {}, {"Forces", "out", -1}, {"C1", "p", -1});
    QCOMPARE(QString::fromStdString(*r),
             QString("cannot connect 'Forces.out' and 'C1.p': 'Forces.out' carries 2 and 'C1.p' "
                     "carries 1 bonds"));
    r = connectPorts(doc, {}, {"Forces", "out", -1}, {"Osc", "drive", -1});
    QVERIFY2(r && r->find("already connected") != std::string::npos, r->c_str());
    r = addComponent(doc, {"Osc"}, makeComponent(ElementKind::C, "X", {0, 0}));
    QVERIFY2(r && r->find("read-only") != std::string::npos, r->c_str());
    r = addDocumentPort(doc, {}, {"p", PortKind::Power, PowerDirection::In, 1}, {0, 0});
    QCOMPARE(QString::fromStdString(*r),
             QString("the top document has no ports: open a component first"));
    QCOMPARE(doc.undoStack()->count(), count + 1);
  }

  // dragging from a port to a port with the mouse draws a bond, or shows why not in the status bar
  void mouseConnectionsAndRefusalReason() {
    ModellerWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    DocumentTab* tab = window.newModel("drag");
    const std::string se = window.placeItem("kind:SE", {100, 100});
    const std::string c = window.placeItem("kind:C", {300, 100});
    const std::string plot = window.placeItem("kind:xt-plot", {300, 250});
    QTest::qWait(50);
    tab->view()->centerOn(200, 150);
    QWidget* vp = tab->view()->viewport();
    // power to signal: refused with the reason
    QTest::mousePress(vp, Qt::LeftButton, {}, viewPoint(tab, {se, "p", -1}));
    QTest::mouseMove(vp, viewPoint(tab, {plot, "x1", -1}));
    QTest::mouseRelease(vp, Qt::LeftButton, {}, viewPoint(tab, {plot, "x1", -1}));
    QCOMPARE(window.statusBar()->currentMessage(),
             QString("Connection refused: cannot connect power port 'SE.p' to signal input port "
                     "'XT.x1': bonds join power ports only"));
    QVERIFY(tab->document()->document({})->bonds.empty());
    // drawn backwards (from C to SE): the bond still runs SE -> C, the way power goes
    QTest::mousePress(vp, Qt::LeftButton, {}, viewPoint(tab, {c, "p", -1}));
    QTest::mouseMove(vp, viewPoint(tab, {se, "p", -1}));
    QTest::mouseRelease(vp, Qt::LeftButton, {}, viewPoint(tab, {se, "p", -1}));
    const auto& bonds = tab->document()->document({})->bonds;
    QCOMPARE(bonds.size(), std::size_t(1));
    QCOMPARE(bonds[0].from.component, se);
    QCOMPARE(bonds[0].to.component, c);
    // a double-click on the selected bond adds a corner; dragging the corner moves it
    QTest::qWait(20);
    const QPoint mid = tab->view()->mapFromScene(
        (*tab->scene()->portPosition({se, "p", -1}) + *tab->scene()->portPosition({c, "p", -1})) /
        2);
    QTest::mouseClick(vp, Qt::LeftButton, {}, mid);
    QCOMPARE(tab->scene()->selection().connections.size(), std::size_t(1));
    QTest::mouseDClick(vp, Qt::LeftButton, {}, mid);
    QTest::qWait(20);
    QCOMPARE(tab->document()->document({})->bonds[0].route.size(), std::size_t(1));
    QCOMPARE(tab->document()->undoStack()->undoText(), QString("Edit route"));
    tab->scene()->clearSelection();
    // moving an item with the mouse is one Move command, snapped to the grid
    QTest::qWait(20);
    const QPoint body = tab->view()->mapFromScene(QPointF(300, 100));
    QTest::mousePress(vp, Qt::LeftButton, {}, body);
    QTest::mouseMove(vp, body + QPoint(33, 27));
    QTest::mouseRelease(vp, Qt::LeftButton, {}, body + QPoint(33, 27));
    const auto* moved = tab->document()->document({})->component(c);
    const double zoom = tab->view()->zoom();
    QCOMPARE(moved->placement.position.x, std::round((300 + 33 / zoom) / 10) * 10);
    QCOMPARE(tab->document()->undoStack()->undoText(), QString("Move"));
    // rubber band selects both elements
    tab->scene()->clearSelection();
    QTest::mousePress(vp, Qt::LeftButton, {}, tab->view()->mapFromScene(QPointF(40, 40)));
    QTest::mouseMove(vp, tab->view()->mapFromScene(QPointF(400, 180)));
    QTest::mouseRelease(vp, Qt::LeftButton, {}, tab->view()->mapFromScene(QPointF(400, 180)));
    auto picked = tab->scene()->selectedComponents();
    std::sort(picked.begin(), picked.end());
    QCOMPARE(picked, (std::vector<std::string>{c, se}));
  }

  // Save writes the model atomically; reopening and saving again gives the same bytes
  void saveAndReopenByteIdentical() {
    QTemporaryDir dir;
    for (const QString name : {"rlc", "dc_motor", "mass_spring_damper", "hierarchical_vector"}) {
      ModellerWindow window;
      QVERIFY(window.openFile(kExamples + name + ".bgm"));
      const QString out = dir.filePath(name + ".bgm");
      QVERIFY(window.saveCurrent(out));
      QCOMPARE(testing::fileBytes(out), testing::fileBytes(kExamples + name + ".bgm"));
    }
    // an edited, drawn model keeps all its geometry through save and open
    ModellerWindow window;
    bool ok = false;
    DocumentTab* tab = testing::drawRlc(window, ok);
    QVERIFY(ok);
    ModelDocument& doc = *tab->document();
    QVERIFY(!setRoute(doc, {}, ConnectionRef{true, 0}, {{300, 236}, {300, 360}}));
    QVERIFY(!rotateComponents(doc, {}, {"I"}, 270));
    QVERIFY(!flipComponents(doc, {}, {"R"}));
    QVERIFY(doc.isModified());
    QVERIFY(tab->title().endsWith("*"));
    const QString file = dir.filePath("drawn.bgm");
    QVERIFY(window.saveCurrent(file));
    QVERIFY(!doc.isModified());
    QVERIFY(!tab->title().endsWith("*"));
    QVERIFY(window.openFile(file));
    DocumentTab* reopened = window.currentTab();
    QVERIFY(reopened != tab);
    QCOMPARE(QString::fromStdString(
                 bondsim::bondgraph::modelDifference(reopened->document()->model(), doc.model())),
             QString());
    const QString again = dir.filePath("again.bgm");
    QVERIFY(window.saveCurrent(again));
    QCOMPARE(testing::fileBytes(again), testing::fileBytes(file));
    QVERIFY(QDir(dir.path()).entryList({"*.tmp*", ".*tmp*"}, QDir::Files | QDir::Hidden).isEmpty());
    // a failed save names the file and leaves the model modified
    QVERIFY(!moveComponents(*reopened->document(), {}, {{"R", {10, 10}}}));
    QVERIFY(!window.saveCurrent(dir.filePath("missing/folder/x.bgm")));
    QVERIFY(window.statusBar()->currentMessage().contains("missing/folder"));
    QVERIFY(reopened->document()->isModified());
  }

  // closing with unsaved work asks first; Cancel keeps the window open
  void closingUnsavedWorkWarns() {
    ModellerWindow window;
    window.show();
    QVERIFY(window.openFile(kExamples + "rlc.bgm"));
    QStringList asked;
    QMessageBox::StandardButton answer = QMessageBox::Cancel;
    window.setSaveQuestion([&](const QString& name) {
      asked << name;
      return answer;
    });
    QVERIFY(window.close());  // nothing modified: no question
    QVERIFY(asked.isEmpty());
    window.show();
    QVERIFY(!rotateComponents(*window.currentTab()->document(), {}, {"R1"}, 90));
    QVERIFY(!window.close());
    QCOMPARE(asked, QStringList{"rlc"});
    QVERIFY(window.isVisible());
    answer = QMessageBox::Discard;
    QVERIFY(window.close());
    QCOMPARE(asked.size(), 2);
  }

  // double-click opens a component; the breadcrumb goes back; ports added inside appear outside
  void hierarchyAndDocumentPorts() {
    ModellerWindow window;
    window.show();
    QVERIFY(window.openFile(kExamples + "hierarchical_vector.bgm"));
    DocumentTab* tab = window.currentTab();
    QTest::qWait(20);
    const QPoint forces =
        tab->view()->mapFromScene(tab->scene()->componentItem("Forces")->scenePos());
    QTest::mouseDClick(tab->view()->viewport(), Qt::LeftButton, {}, forces);
    QCOMPARE(tab->path(), DocumentPath{"Forces"});
    QCOMPARE(tab->breadcrumb(), (QStringList{"hierarchical_vector", "Forces"}));
    QVERIFY(tab->scene()->portPosition({"", "out", -1}).has_value());  // document port drawn
    // drawn where the file puts it
    const bondsim::bondgraph::Document* inside = tab->document()->document({"Forces"});
    const auto out = std::find_if(inside->ports.begin(), inside->ports.end(),
                                  [](const auto& p) { return p.port.spec.name == "out"; });
    QVERIFY(out != inside->ports.end());
    QCOMPARE(*tab->scene()->portPosition({"", "out", -1}),
             QPointF(out->position.x, out->position.y));
    // the library component opens read-only
    QVERIFY(tab->goUp());
    QVERIFY(tab->openComponent("Osc"));
    bool readOnly = false;
    QVERIFY(tab->document()->document(tab->path(), &readOnly) != nullptr && readOnly);
    QVERIFY(tab->scene()->componentItem("A") != nullptr);
    // the breadcrumb's first button goes back to the top
    QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
    auto* top = tab->findChild<QPushButton*>("crumb0");
    QVERIFY(top != nullptr && top->isEnabled());
    QTest::mouseClick(top, Qt::LeftButton);
    QVERIFY(tab->path().empty());
    // New Component: an empty word model; a port added inside shows outside
    window.action("newComponent")->trigger();
    const auto* made = tab->document()->document({})->component("Component");
    QVERIFY(made != nullptr && made->document != nullptr && made->ports.empty());
    QVERIFY(tab->openComponent("Component"));
    QVERIFY(!addDocumentPort(*tab->document(), tab->path(),
                             {"w", PortKind::SignalOut, PowerDirection::In, 1}, {600, 120}));
    made = tab->document()->document({})->component("Component");
    QCOMPARE(made->ports.size(), std::size_t(1));
    QCOMPARE(made->ports[0].spec.name, std::string("w"));
    QCOMPARE(made->ports[0].side, std::string("right"));
    QCOMPARE(made->document->ports.size(), std::size_t(1));
    QTest::qWait(10);
    QVERIFY(tab->scene()->portPosition({"", "w", -1}).has_value());
    QVERIFY(tab->goUp());
    QVERIFY(tab->scene()
                ->componentItem("Component")
                ->portAt(tab->scene()->componentItem("Component")->portPosition("w"))
                .has_value());
  }

  // palette items dropped on the canvas become components; copy and paste work across models
  void paletteDropAndPasteBetweenDocuments() {
    ModellerWindow window;
    window.show();
    DocumentTab* first = window.newModel("first");
    QVERIFY(window.palette()->itemKeys().contains("kind:GY"));
    QVERIFY(window.palette()->itemKeys().filter("|Oscillator").size() == 1);
    QMimeData data;
    data.setData(kPaletteMimeType, "kind:GY");
    const QPoint at = first->view()->mapFromScene(QPointF(203, 98));
    QDragEnterEvent enter(at, Qt::CopyAction, &data, Qt::LeftButton, {});
    QCoreApplication::sendEvent(first->view()->viewport(), &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(at, Qt::CopyAction, &data, Qt::LeftButton, {});
    QCoreApplication::sendEvent(first->view()->viewport(), &drop);
    const auto* gy = first->document()->document({})->component("GY");
    QVERIFY(gy != nullptr);
    QCOMPARE(gy->placement.position.x, 200.0);  // snapped
    QCOMPARE(gy->placement.position.y, 100.0);
    QCOMPARE(
        window.placeItem(window.palette()->itemKeys().filter("|Oscillator").front(), {400, 100}),
        std::string("Oscillator"));
    QCOMPARE(first->document()->model().libraryPaths.size(), std::size_t(1));
    QTest::qWait(10);
    first->scene()->selectComponent("GY");
    window.action("copy")->trigger();
    QVERIFY(QApplication::clipboard()->mimeData()->hasFormat("application/x-bondsim-model"));
    DocumentTab* second = window.newModel("second");
    QCOMPARE(window.currentTab(), second);
    window.action("paste")->trigger();
    window.action("paste")->trigger();
    const auto* doc = second->document()->document({});
    QCOMPARE(doc->components.size(), std::size_t(2));
    QCOMPARE(doc->components[0].name, std::string("GY"));
    QCOMPARE(doc->components[1].name, std::string("GY1"));
    QCOMPARE(doc->components[0].placement.position.x, 220.0);
    window.action("undo")->trigger();
    QCOMPARE(second->document()->document({})->components.size(), std::size_t(1));
    QCOMPARE(first->document()->document({})->components.size(), std::size_t(2));  // untouched
    // cut removes and copies
    second->scene()->rebuild();
    second->scene()->selectComponent("GY");
    window.action("cut")->trigger();
    QVERIFY(second->document()->document({})->components.empty());
    window.action("paste")->trigger();
    QCOMPARE(second->document()->document({})->components.size(), std::size_t(1));
  }

  // the parameter dialog checks expressions while they are typed and shows the column
  void parameterDialogValidatesAsTyped() {
    auto c = makeComponent(ElementKind::C, "C1", {0, 0});
    c.parameters.push_back({"k", "2", "N/m", 0});
    ParameterDialog dialog(c);
    QLineEdit* e = dialog.propertyEdit("e");
    QVERIFY(e != nullptr);
    QCOMPARE(e->text(), QString("q"));
    QVERIFY(dialog.isValid());
    e->clear();
    QTest::keyClicks(e, "k*(q+");
    QCOMPARE(dialog.errorText().left(12), QString("e: column 6:"));
    QVERIFY(!dialog.isValid());
    QTest::keyClicks(e, "1)");
    QVERIFY(dialog.isValid());
    auto row = dialog.addParameterRow();
    row[0]->setText("m");
    row[1]->setText("3 +* 2");
    QVERIFY(dialog.errorText().startsWith("m: column "));
    row[1]->setText("3*2");
    row[2]->setText("kg");
    QVERIFY(dialog.isValid());
    QCOMPARE(dialog.properties().front().value, std::string("k*(q+1)"));
    QCOMPARE(dialog.parameters().size(), std::size_t(2));
    QCOMPARE(dialog.parameters()[1].units, std::string("kg"));
    QCOMPARE(expressionError("sin(t"), QString("column 6: expected ')' after function arguments"));
  }

  // an element's start guesses have their own group; a given one is shown, checked and kept
  void parameterDialogEditsStartGuesses() {
    auto c = makeComponent(ElementKind::R, "RA", {0, 0});
    c.properties.push_back({"f", "Ca*sign(e)*sqrt(abs(e))"});
    c.properties.push_back({"e_start", "P0/2"});
    ParameterDialog dialog(c);
    dialog.show();
    QLineEdit* guess = dialog.propertyEdit("e_start");
    QVERIFY(guess != nullptr);
    QCOMPARE(guess->text(), QString("P0/2"));
    QVERIFY(dialog.propertyEdit("f_start") != nullptr);
    QVERIFY(dialog.propertyEdit("f_start")->text().isEmpty());
    auto* box = qobject_cast<QGroupBox*>(guess->parentWidget());
    QVERIFY(box != nullptr);
    QVERIFY(box->title().startsWith("Start guesses"));
    QTest::keyClicks(dialog.propertyEdit("f_start"), "1 +");
    QVERIFY(dialog.errorText().startsWith("f_start: column "));
    dialog.propertyEdit("f_start")->clear();
    QVERIFY(dialog.isValid());
    // the guess given is kept, the empty one is not written
    std::map<std::string, std::string> properties;
    for (const auto& p : dialog.properties()) properties[p.name] = p.value;
    QCOMPARE(properties["e_start"], std::string("P0/2"));
    QVERIFY(properties.count("f_start") == 0);
    const QString shot = QString::fromStdString(BONDSIM_BINARY_DIR) + "/parameter_dialog_start.png";
    QVERIFY(dialog.grab().save(shot));
  }

  // zoom keeps a sane range and the grid can be switched off
  void zoomAndGrid() {
    ModellerWindow window;
    window.show();
    DocumentTab* tab = window.newModel("z");
    const double z0 = tab->view()->zoom();
    window.action("zoomIn")->trigger();
    QVERIFY(tab->view()->zoom() > z0);
    window.action("zoomOut")->trigger();
    QCOMPARE(tab->view()->zoom(), z0);
    window.action("snap")->trigger();
    QCOMPARE(tab->scene()->grid(), 0.0);
    QCOMPARE(window.placeItem("kind:R", {103, 47}), std::string("R"));
    QCOMPARE(tab->document()->document({})->components[0].placement.position.x, 103.0);
  }
};

QTEST_MAIN(ModellerEditorTest)
#include "bondsim_editor_test.moc"
