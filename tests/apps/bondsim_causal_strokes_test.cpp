// the causal strokes a Build draws on the modeller's bonds: the textbook strokes of the RLC
// circuit, derivative causality in the alert colour, strokes across word-model ports, and an edit
// that hides them until the next Build
#include <QImage>
#include <QPainter>
#include <QTest>

#include "bondsim_gui_helpers.h"
#include "build_panel.h"
#include "causal_strokes.h"
#include "connection_item.h"

using namespace bondsim::modeller;

namespace {

// the bonds' stroke ends of the shown document, by bond index
std::vector<int> strokeEnds(DocumentTab* tab) {
  std::vector<int> ends(tab->document()->model().root.bonds.size(), 99);
  for (QGraphicsItem* item : tab->scene()->items()) {
    auto* c = dynamic_cast<ConnectionItem*>(item);
    if (c == nullptr || c->ref().signal) continue;
    if (c->ref().index < static_cast<int>(ends.size()) && tab->path().empty())
      ends[c->ref().index] = c->causalStrokeEnd();
  }
  return ends;
}

bool buildAndWait(ModellerWindow& window) {
  if (!window.build()) return false;
  QElapsedTimer clock;
  clock.start();
  while (window.buildPanel()->isBuilding() && clock.elapsed() < 60000) QTest::qWait(20);
  return window.buildPanel()->result().compiled != nullptr;
}

}  // namespace

class CausalStrokesTest : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  // U -> 1 (R1, L1, 0 (C1)): L1 sets the loop's flow, R1 and the capacitor branch answer with
  // efforts; a stroke sits at the end that has the effort imposed on it
  void rlcHasTheTextbookStrokes() {
    ModellerWindow window;
    window.resize(1280, 800);
    window.show();
    QVERIFY(window.openFile(BONDSIM_SOURCE_DIR "/models/examples/rlc.bgm"));
    DocumentTab* tab = window.currentTab();
    QCOMPARE(strokeEnds(tab), (std::vector<int>{0, 0, 0, 0, 0}));  // none before a Build
    QVERIFY(buildAndWait(window));
    // U.p->J.a, J.r->R1.p, J.l->L1.p, J.c->Z.a, Z.c->C1.p
    QCOMPARE(strokeEnds(tab), (std::vector<int>{1, -1, 1, -1, -1}));
    // a picture to look at: the circuit at three times its size
    const QRectF drawn = tab->scene()->itemsBoundingRect().adjusted(-20, -20, 20, 20);
    QImage image((drawn.size() * 3).toSize(), QImage::Format_ARGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    tab->scene()->render(&painter, QRectF(QPointF(0, 0), drawn.size() * 3), drawn);
    painter.end();
    image.save(QString(BONDSIM_BINARY_DIR) + "/test-scratch/rlc_causal_strokes.png");
    // an edit hides them: they belong to the model that was built
    const auto& u = tab->document()->model().root.components.front();
    const std::vector<std::pair<std::string, bondsim::bondgraph::Point>> moves{
        {u.name, {u.placement.position.x + 10, u.placement.position.y}}};
    QVERIFY(!moveComponents(*tab->document(), {}, moves));
    QTRY_COMPARE(strokeEnds(tab), (std::vector<int>{0, 0, 0, 0, 0}));
  }

  // two inertias joined rigidly: the one in derivative causality gets its stroke in the alert
  // colour, on the bond at its own port
  void derivativeCausalityIsMarked() {
    ModellerWindow window;
    window.show();
    QVERIFY(
        window.openFile(BONDSIM_SOURCE_DIR "/models/examples/derivative_causality/rigid_gear.bgm"));
    QVERIFY(buildAndWait(window));
    const auto& info = window.buildPanel()->result().compiled->info();
    const auto& doc = window.currentTab()->document()->model().root;
    const auto strokes = causalStrokes(info.causality, doc, {});
    QCOMPARE(strokes.size(), doc.bonds.size());
    int derivative = 0;
    for (std::size_t i = 0; i < strokes.size(); ++i) {
      QVERIFY(strokes[i].end != 0);
      if (!strokes[i].derivative) continue;
      ++derivative;
      QCOMPARE(doc.bonds[i].to.component, std::string("Motor"));  // Drive.m -> Motor.p
      QCOMPARE(strokes[i].end, -1);  // the motor gets its flow: the junction gets the effort
    }
    QCOMPARE(derivative, 1);
  }

  // inside a word model the document ports carry the stroke from outside
  void strokesCrossWordModelPorts() {
    ModellerWindow window;
    window.show();
    QVERIFY(window.openFile(BONDSIM_SOURCE_DIR "/models/examples/hierarchical_vector.bgm"));
    QVERIFY(buildAndWait(window));
    const auto& info = window.buildPanel()->result().compiled->info();
    const auto& model = window.currentTab()->document()->model();
    // top level: Forces.out -> Osc.drive, the forces' efforts go into Osc
    const auto top = causalStrokes(info.causality, model.root, {});
    QCOMPARE(top.size(), std::size_t(1));
    QCOMPARE(top[0].end, 1);
    // inside Forces: F1.p -> out[0], F2.p -> out[1]: the sources impose, the port receives
    const auto& forces = model.root.components.front();
    QCOMPARE(forces.name, std::string("Forces"));
    QVERIFY(forces.document != nullptr);
    const auto inside = causalStrokes(info.causality, *forces.document, {"Forces"});
    QCOMPARE(inside.size(), std::size_t(2));
    QCOMPARE(inside[0].end, 1);
    QCOMPARE(inside[1].end, 1);
  }
};

QTEST_MAIN(CausalStrokesTest)
#include "bondsim_causal_strokes_test.moc"
