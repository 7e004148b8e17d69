// a tree edit re-renders the 3D view at once (no F5), keeping joint values, trace and camera
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <QApplication>
#include <QDoubleSpinBox>
#include <QImage>
#include <QStatusBar>
#include <QTest>
#include <array>
#include <cmath>

#include "bondsim/render/scene_actors.h"
#include "bondsim/ui/surface_format.h"
#include "bondsim/ui/vtk_widget.h"
#include "joints_dock.h"
#include "main_window.h"
#include "scene_view.h"
#include "tree_editor.h"
#include "viewer_gui_helpers.h"

using namespace bondsim::viewer;

namespace {

// pixels that are clearly pure green (the colour the edit gives the hand), outside the axes
// marker in the bottom-left corner (its y axis is green too)
int greenPixels(const QImage& image) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      if (x < image.width() * 0.2 && y > image.height() * 0.8) continue;
      const QColor c = image.pixelColor(x, y);
      if (c.green() > 120 && c.red() < 60 && c.blue() < 60) ++n;
    }
  }
  return n;
}

std::array<double, 3> cameraPosition(SceneView* view) {
  std::array<double, 3> p{};
  view->vtkWidget()->renderer()->GetActiveCamera()->GetPosition(p.data());
  return p;
}

// the path of the hand's <render> in NestedArm.xml: joint Turn / joint Elbow / joint Reach
const ElementPath kHandRender{3, 4, 4, 2};

}  // namespace

class LiveEditTest : public QObject {
  Q_OBJECT

 private slots:
  void anEditShowsAtOnceAndKeepsJointsTraceAndCamera() {
    MainWindow w;
    const QString opened = bondsim::viewer::test::showNestedArm(w);
    QVERIFY2(opened.isEmpty(), qPrintable(opened));
    SceneView* view = w.activeView();
    // the user moves a joint, turns the camera and collects a trace
    w.jointsDock()->spinBox(0)->setValue(90.0);
    w.activeDocument()->applyJointValues({{"NestedArm/Reach", 0.1}});
    view->vtkWidget()->renderer()->GetActiveCamera()->Azimuth(40.0);
    view->vtkWidget()->renderer()->GetActiveCamera()->Zoom(0.6);
    const std::array<double, 3> camera = cameraPosition(view);
    const size_t tracePoints = view->trace().size();
    QVERIFY(tracePoints >= 2);
    const double handX = view->actors()->actors().back().placement->GetElement(0, 3);
    const double handY = view->actors()->actors().back().placement->GetElement(1, 3);
    QTRY_VERIFY_WITH_TIMEOUT(!view->vtkWidget()->grabFramebuffer().isNull(), 60000);
    QCOMPARE(greenPixels(view->vtkWidget()->grabFramebuffer()), 0);

    // one undo command: the hand turns green
    QVERIFY(w.treeEditor()->applyValue(kHandRender, 1, "0 1 0").isEmpty());
    const auto& hand = view->actors()->actors().back();
    QVERIFY2(QString::fromStdString(hand.label).endsWith("/hand"), hand.label.c_str());
    double rgb[3];
    hand.actor->GetProperty()->GetColor(rgb);
    QCOMPARE(rgb[0], 0.0);
    QCOMPARE(rgb[1], 1.0);
    // ... without F5: the joints stay where the user put them, and so does the hand
    QCOMPARE(w.jointsDock()->spinBox(0)->value(), 90.0);
    QCOMPARE(w.jointsDock()->spinBox(2)->value(), 0.1);
    QVERIFY(std::abs(hand.placement->GetElement(0, 3) - handX) < 1e-12);
    QVERIFY(std::abs(hand.placement->GetElement(1, 3) - handY) < 1e-12);
    QCOMPARE(cameraPosition(view), camera);
    QCOMPARE(view->trace().size(), tracePoints);
    QCOMPARE(view->actorCount(), 4);
    QCOMPARE(view->actors()->geometryBuilds(), 0);  // a colour: no geometry built again
    // the pixels show it
    const QImage after = view->vtkWidget()->grabFramebuffer();
    QVERIFY2(greenPixels(after) > 50, qPrintable(QString::number(greenPixels(after))));

    // undo is an edit too: back to crimson, joints and camera kept
    w.activeDocument()->undoStack()->undo();
    view->actors()->actors().back().actor->GetProperty()->GetColor(rgb);
    QVERIFY(rgb[1] < 0.5);
    QCOMPARE(greenPixels(view->vtkWidget()->grabFramebuffer()), 0);
    QCOMPARE(w.jointsDock()->spinBox(0)->value(), 90.0);
    QCOMPARE(cameraPosition(view), camera);

    // F5 still resets: joints from the file, the camera fitted again
    QString error;
    QVERIFY2(w.createScene(&error), qPrintable(error));
    QCOMPARE(w.jointsDock()->spinBox(0)->value(), 0.0);
    QVERIFY(cameraPosition(view) != camera);
  }

  void editingAJointsOwnValueTakesTheNewValue() {
    MainWindow w;
    QString error;
    QVERIFY2(w.openFile(BONDSIM_SOURCE_DIR "/tests/render/data/Robots/NestedArm.xml", &error),
             qPrintable(error));
    w.activeDocument()->applyJointValues({{"NestedArm/Reach", 0.1}, {"NestedArm/Turn", 1.0}});
    // <joint name="Reach"> gets value="0.2"
    const ElementPath reach{3, 4, 4};
    QCOMPARE(
        w.activeDocument()->root().children[3]->children[4]->children[4]->attributeOr("name", ""),
        std::string("Reach"));
    QVERIFY(w.activeDocument()->setAttribute(reach, "value", "0.2").isEmpty());
    const auto& k = w.activeDocument()->liveScene()->kinematics();
    QCOMPARE(k.jointValue(k.jointIndex("NestedArm/Reach")), 0.2);
    QCOMPARE(k.jointValue(k.jointIndex("NestedArm/Turn")), 1.0);  // untouched: kept
  }

  void anEditThatDoesNotResolveKeepsTheSceneAndSaysWhy() {
    MainWindow w;
    QString error;
    QVERIFY2(w.openFile(BONDSIM_SOURCE_DIR "/tests/render/data/Robots/NestedArm.xml", &error),
             qPrintable(error));
    w.activeDocument()->applyJointValues({{"NestedArm/Turn", 1.0}});
    // the hand's render refers to an id that does not exist
    QVERIFY(w.treeEditor()->applyValue(kHandRender, 0, "77").isEmpty());
    const QString shown = w.statusBar()->currentMessage();
    QVERIFY2(shown.startsWith("3D scene not updated: "), qPrintable(shown));
    QVERIFY2(shown.contains("NestedArm.xml"), qPrintable(shown));
    QVERIFY2(shown.contains("<render>: ref 77 does not name a body or assembly above it"),
             qPrintable(shown));
    qInfo("%s", qPrintable(shown));
    QVERIFY2(!shown.contains(".bondsim3d-"), qPrintable(shown));
    QCOMPARE(w.activeView()->actorCount(), 4);
    const auto& k = w.activeDocument()->liveScene()->kinematics();
    QCOMPARE(k.jointValue(k.jointIndex("NestedArm/Turn")), 1.0);
    // undoing the bad edit brings the scene back in step, joints kept
    w.activeDocument()->undoStack()->undo();
    QCOMPARE(w.activeView()->actorCount(), 4);
    const auto& again = w.activeDocument()->liveScene()->kinematics();
    QCOMPARE(again.jointValue(again.jointIndex("NestedArm/Turn")), 1.0);
  }
};

int main(int argc, char** argv) {
  bondsim::ui::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("BondSimTest");
  LiveEditTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "bondsim3d_live_edit_test.moc"
