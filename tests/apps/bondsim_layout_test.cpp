// the diagrams as the modeller draws them: every document under models/ readable (no two
// component boxes overlap, no label overlaps another), and Model > Arrange as one undo step
#include <QAction>
#include <QApplication>
#include <QDirIterator>
#include <QFileInfo>
#include <QStatusBar>
#include <QTest>
#include <QUndoStack>
#include <set>

#include "bondsim/bondgraph/model_io.h"
#include "component_item.h"
#include "diagram_scene.h"
#include "diagram_view.h"
#include "document_port_item.h"
#include "document_tab.h"
#include "model_document.h"
#include "model_edits.h"
#include "modeller_window.h"
#include "palette_widget.h"

using namespace bondsim;
using namespace bondsim::modeller;

namespace {

struct Drawn {
  QString what;  // for messages: "box of J1", "label 'axle' of Wheel1"...
  QRectF rect;
};

QString rectText(const QRectF& r) {
  return QString("(%1, %2, %3 x %4)")
      .arg(r.x(), 0, 'f', 1)
      .arg(r.y(), 0, 'f', 1)
      .arg(r.width(), 0, 'f', 1)
      .arg(r.height(), 0, 'f', 1);
}

// every overlap among `items`, one line each
QStringList overlaps(const std::vector<Drawn>& items) {
  QStringList found;
  for (std::size_t i = 0; i < items.size(); ++i)
    for (std::size_t j = i + 1; j < items.size(); ++j) {
      const QRectF common = items[i].rect.intersected(items[j].rect);
      // a shared edge or a sliver under a quarter unit is no overlap
      if (common.width() > 0.25 && common.height() > 0.25)
        found << QString("%1 %2 overlaps %3 %4")
                     .arg(items[i].what, rectText(items[i].rect), items[j].what,
                          rectText(items[j].rect));
    }
  return found;
}

// the problems of the document the scene shows
QStringList problems(const DiagramScene& scene) {
  std::vector<Drawn> boxes, labels;
  for (QGraphicsItem* item : scene.items()) {
    if (auto* c = dynamic_cast<ComponentItem*>(item)) {
      const QString name = QString::fromStdString(c->name());
      boxes.push_back({"box of " + name, c->bodyRect()});
      for (const QRectF& r : c->labelRects()) labels.push_back({"a label of " + name, r});
    }
    if (auto* p = dynamic_cast<DocumentPortItem*>(item))
      labels.push_back(
          {"the label of document port " + QString::fromStdString(p->name()), p->labelRect()});
  }
  return overlaps(boxes) + overlaps(labels);
}

// walks every word model below `path` (each library reference once), checking each document
void checkBelow(DiagramScene& scene, ModelDocument& doc, const DocumentPath& path,
                std::set<std::string>& seen, const QString& file, QStringList& failures,
                int& documents) {
  scene.setPath(path);
  ++documents;
  for (const QString& p : problems(scene))
    failures << QString("%1, document '%2': %3")
                    .arg(file, QString::fromStdString(path.empty() ? "top" : pathText(path)), p);
  const bondgraph::Document* d = doc.document(path);
  for (const auto& c : d->components) {
    if (c.kind != bondgraph::ElementKind::Word) continue;
    if (!c.reference.empty() && !seen.insert(c.reference).second) continue;
    DocumentPath below = path;
    below.push_back(c.name);
    if (doc.document(below) != nullptr)
      checkBelow(scene, doc, below, seen, file, failures, documents);
  }
}

// a model whose only component is the library component in `file` (a .bgc)
std::unique_ptr<ModelDocument> holding(const QFileInfo& file) {
  bondgraph::Model m;
  m.name = "probe";
  m.sourceFile = file.absoluteDir().filePath("probe.bgm").toStdString();
  m.libraryPaths = {"."};
  bondgraph::Component c;
  c.name = file.baseName().toStdString();
  c.kind = bondgraph::ElementKind::Word;
  c.reference = c.name;
  m.root.components.push_back(std::move(c));
  return std::make_unique<ModelDocument>(std::move(m));
}

}  // namespace

class BondsimLayoutTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void everyDocumentUnderModelsIsReadable() {
    QStringList failures;
    int files = 0, documents = 0;
    QDirIterator it(QString(BONDSIM_SOURCE_DIR) + "/models", {"*.bgm", "*.bgc"}, QDir::Files,
                    QDirIterator::Subdirectories);
    while (it.hasNext()) {
      const QFileInfo file(it.next());
      const QString shown = QDir(BONDSIM_SOURCE_DIR).relativeFilePath(file.filePath());
      std::unique_ptr<ModelDocument> doc;
      DocumentPath start;
      if (file.suffix() == "bgm") {
        doc = ModelDocument::open(file.filePath());
      } else {
        doc = holding(file);
        start = {file.baseName().toStdString()};
        QVERIFY2(doc->document(start) != nullptr, qPrintable(shown + ": not found as a library"));
      }
      DiagramScene scene(doc.get(), start);
      std::set<std::string> seen;
      checkBelow(scene, *doc, start, seen, shown, failures, documents);
      ++files;
    }
    QVERIFY2(files >= 30, qPrintable(QString("only %1 model files under models/").arg(files)));
    QVERIFY2(documents >= files, qPrintable(QString("only %1 documents").arg(documents)));
    for (const QString& f : failures) qWarning("%s", qPrintable(f));
    QVERIFY2(failures.isEmpty(), qPrintable(QString("%1 overlaps in %2 documents (listed above)")
                                                .arg(failures.size())
                                                .arg(documents)));
  }

  void overlapsAreFound() {
    // the check itself: two components on one spot, and their labels, are reported
    auto doc = ModelDocument::open(QString(BONDSIM_SOURCE_DIR) +
                                   "/models/examples/mass_spring_damper.bgm");
    const bondgraph::Document& d = doc->model().root;
    QVERIFY(d.components.size() >= 2);
    QVERIFY(
        !moveComponents(*doc, {}, {{d.components[1].name, d.components[0].placement.position}}));
    DiagramScene scene(doc.get(), {});
    const QStringList found = problems(scene);
    const QString both = QString::fromStdString("box of " + d.components[0].name);
    QVERIFY2(found.join("\n").contains(both), qPrintable(found.join("\n")));
    QVERIFY2(found.join("\n").contains("a label of"), qPrintable(found.join("\n")));
  }

  void arrangeIsOneUndoStepWithoutOverlaps() {
    ModellerWindow window;
    QVERIFY(
        window.openFile(QString(BONDSIM_SOURCE_DIR) + "/models/examples/hierarchical_vector.bgm"));
    DocumentTab* tab = window.currentTab();
    ModelDocument& doc = *tab->document();
    // a pile: every component of the top document on one point
    std::vector<std::pair<std::string, bondgraph::Point>> pile;
    for (const auto& c : doc.model().root.components)
      pile.emplace_back(c.name, bondgraph::Point{200, 200});
    QVERIFY(!moveComponents(doc, {}, pile));
    tab->scene()->rebuild();
    QVERIFY(!problems(*tab->scene()).isEmpty());
    const std::string piled = bondgraph::writeModelString(doc.model());
    const int steps = doc.undoStack()->count();

    window.action("arrange")->trigger();
    QCOMPARE(doc.undoStack()->count(), steps + 1);
    QCOMPARE(doc.undoStack()->undoText(), QString("Arrange"));
    tab->scene()->rebuild();
    const QStringList left = problems(*tab->scene());
    QVERIFY2(left.isEmpty(), qPrintable(left.join("\n")));
    const std::string arranged = bondgraph::writeModelString(doc.model());
    QVERIFY(arranged != piled);

    doc.undoStack()->undo();
    QCOMPARE(bondgraph::writeModelString(doc.model()), piled);
    doc.undoStack()->redo();
    QCOMPARE(bondgraph::writeModelString(doc.model()), arranged);
  }

  void partsChosenFromThePaletteDoNotPileUp() {
    ModellerWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    DocumentTab* tab = window.newModel("parts");
    // measured right before the first choice: no event runs in between
    const QPointF middle = tab->view()->mapToScene(tab->view()->viewport()->rect().center());
    for (const char* key : {"kind:C", "kind:C", "kind:1", "kind:gain", "kind:word", "kind:C"})
      Q_EMIT window.palette()->itemChosen(key);
    QCOMPARE(tab->document()->model().root.components.size(), std::size_t(6));
    tab->scene()->rebuild();
    const QStringList found = problems(*tab->scene());
    QVERIFY2(found.isEmpty(), qPrintable(found.join("\n")));
    // the first lies in the middle of the view, on the grid
    const auto& first = tab->document()->model().root.components.front().placement.position;
    QVERIFY(std::abs(first.x - middle.x()) <= 5 && std::abs(first.y - middle.y()) <= 5);
  }

  void arrangeRefusesALibraryDocument() {
    ModellerWindow window;
    QVERIFY(window.openFile(QString(BONDSIM_SOURCE_DIR) + "/models/robotino/robotino.bgm"));
    DocumentTab* tab = window.currentTab();
    QVERIFY(tab->openPath({"Chassis"}));
    const int steps = tab->document()->undoStack()->count();
    window.action("arrange")->trigger();
    QCOMPARE(tab->document()->undoStack()->count(), steps);
    const QString message = window.statusBar()->currentMessage();
    QVERIFY2(message.contains("read-only") && message.contains("Chassis.bgc"), qPrintable(message));
  }
};

QTEST_MAIN(BondsimLayoutTest)
#include "bondsim_layout_test.moc"
