// the viewer's View > Follow: the followed probe stays near the view's centre while it moves;
// View > Follow's menu, Follow Settings, a bad path, and the trace coloured live with its bar
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <algorithm>

#include <unistd.h>
#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QMenu>
#include <QProcess>
#include <QTest>
#include <cmath>

#include "bondsim/ui/surface_format.h"
#include "bondsim/ui/vtk_widget.h"
#include "live_scene.h"
#include "main_window.h"
#include "pipe_controller.h"
#include "scene_document.h"
#include "scene_view.h"

using namespace bondsim::viewer;

namespace {

const char* const kCart = BONDSIM_SOURCE_DIR "/tests/render/data/Robots/TraceCart.xml";

// the probe's distance from the view's centre, as a share of the view's height (which spans
// the camera's 30 degree view angle, whatever the view's shape)
double offCentre(SceneView* view, const LiveScene& scene,
                 const std::string& probe = "TraceCart/center") {
  vtkRenderer* renderer = view->vtkWidget()->renderer();
  const auto p = scene.kinematics().probeWorld(std::string_view(probe));
  renderer->SetWorldPoint(p.x, p.y, p.z, 1.0);
  renderer->WorldToDisplay();
  const double* d = renderer->GetDisplayPoint();
  const int* size = renderer->GetSize();
  return std::hypot(d[0] - size[0] / 2.0, d[1] - size[1] / 2.0) / size[1];
}

QAction* actionNamed(QMenu* menu, const QString& text) {
  for (QAction* a : menu->actions()) {
    if (a->text().remove('&') == text) return a;
  }
  return nullptr;
}

}  // namespace

class FollowTest : public QObject {
  Q_OBJECT

 private slots:
  void theFollowedProbeStaysNearTheCentreWhileItMoves() {
    MainWindow window;
    window.resize(900, 700);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QString error;
    QVERIFY2(window.openFile(kCart, &error), qPrintable(error));
    SceneDocument* doc = window.activeDocument();
    SceneView* view = window.activeView();
    QVERIFY(window.followPath("TraceCart/center", &error));
    QCOMPARE(QString::fromStdString(view->followTarget()->path), QString("TraceCart/center"));
    QTest::qWait(100);
    QVERIFY(offCentre(view, *doc->liveScene()) < 0.01);  // the camera jumped to it
    // 150 frames, 1 cm each (0.2 m/s at 20 fps): the camera keeps up within a damped lag of
    // (1 - 0.2) / 0.2 = 4 frames, 4 cm at 1 m, about 2.3 degrees
    double worst = 0.0;
    for (int k = 1; k <= 150; ++k) {
      doc->applyJointValues({{"TraceCart/x", 0.01 * k}, {"TraceCart/y", 0.004 * k}});
      QCoreApplication::processEvents();
      if (k >= 5) worst = std::max(worst, offCentre(view, *doc->liveScene()));
    }
    QVERIFY2(worst < 0.1,
             qPrintable(QString("the probe was %1 of the height off centre").arg(worst)));
    // the camera went along: its focal point is near the probe's 1.5 m of travel in x
    const double* focal = view->vtkWidget()->renderer()->GetActiveCamera()->GetFocalPoint();
    QVERIFY2(focal[0] > 1.3, qPrintable(QString::number(focal[0])));
    QVERIFY(std::abs(view->vtkWidget()->renderer()->GetActiveCamera()->GetDistance() -
                     view->followSettings().distance) < 1e-6);

    // not following, the probe leaves the centre as it moves on
    QVERIFY(window.followPath(QString()));
    QVERIFY(!view->followTarget().has_value());
    for (int k = 151; k <= 200; ++k) doc->applyJointValues({{"TraceCart/x", 0.01 * k}});
    QCoreApplication::processEvents();
    QVERIFY(offCentre(view, *doc->liveScene()) > 0.2);
  }

  void theMenuListsProbesAndElementsAndSettingsApply() {
    MainWindow window;
    window.resize(900, 700);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QString error;
    QVERIFY2(window.openFile(kCart, &error), qPrintable(error));
    QMenu* menu = window.followMenu();
    QVERIFY(menu != nullptr);
    emit menu->aboutToShow();
    QVERIFY(actionNamed(menu, "None") != nullptr);
    QVERIFY(actionNamed(menu, "None")->isChecked());
    QAction* center = actionNamed(menu, "TraceCart/center");
    QVERIFY(center != nullptr);
    QVERIFY(actionNamed(menu, "TraceCart/x") != nullptr);  // a joint's frame
    center->trigger();
    SceneView* view = window.activeView();
    QVERIFY(view->followTarget().has_value());
    emit menu->aboutToShow();
    QVERIFY(actionNamed(menu, "TraceCart/center")->isChecked());
    // Follow Settings: the distance and elevation chosen move the camera at once
    window.setFollowQuestion([](const bondsim::render::FollowSettings& now) {
      auto s = now;
      s.distance = 2.5;
      s.elevation = 60.0;
      return std::optional<bondsim::render::FollowSettings>(s);
    });
    QMenu* viewMenu = qobject_cast<QMenu*>(menu->parent());
    QVERIFY(viewMenu != nullptr);
    actionNamed(viewMenu, "Follow Settings...")->trigger();
    vtkCamera* camera = view->vtkWidget()->renderer()->GetActiveCamera();
    QVERIFY(std::abs(camera->GetDistance() - 2.5) < 1e-6);
    const double* pos = camera->GetPosition();
    const double* focal = camera->GetFocalPoint();
    QVERIFY(std::abs((pos[2] - focal[2]) - 2.5 * std::sin(60.0 * M_PI / 180.0)) < 1e-6);
    // a standard view ends following
    window.resetViewAction()->trigger();
    QVERIFY(!view->followTarget().has_value());
  }

  void aBadPathIsRefusedNamingValidOnes() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QString error;
    QVERIFY2(window.openFile(kCart, &error), qPrintable(error));
    QVERIFY(!window.followPath("TraceCart/centre", &error));
    QCOMPARE(error, QString("%1 has no probe or element 'TraceCart/centre' (try "
                            "'TraceCart/center', 'TraceCart/nose', 'TraceCart', 'TraceCart/x', "
                            "'TraceCart/y', 'TraceCart/theta')")
                        .arg(kCart));
    QVERIFY(!window.activeView()->followTarget().has_value());
  }

  void theLiveTraceIsColouredWithABar() {
    MainWindow window;
    window.resize(900, 700);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QString error;
    QVERIFY2(window.openFile(kCart, &error), qPrintable(error));
    window.showTraceAction()->setChecked(true);
    SceneDocument* doc = window.activeDocument();
    SceneView* view = window.activeView();
    // what a session whose hello names a colour channel sets (PipeController's bind)
    doc->liveScene()->setTraceColour(bondsim::render::ColourScale{"Pipe.err (m)", 0.0, 0.0});
    for (int k = 0; k <= 20; ++k) {
      doc->liveScene()->setTraceValue(0.001 * k);
      doc->applyJointValues({{"TraceCart/x", 0.05 * k}});
    }
    QVERIFY(view->colourBar().isVisible());
    QCOMPARE(QString::fromStdString(view->colourBar().title()), QString("Pipe.err (m)"));
    QCOMPARE(view->trace().values().size(), std::size_t{21});
    QCOMPARE(view->colourBar().labels().back(), std::string("0.02"));
    // the picture has the bar's colours at the right edge
    const QImage frame = view->vtkWidget()->grabFramebuffer();
    const double* box = bondsim::render::ColourBar::kBox;
    const int x = static_cast<int>((box[0] + box[2]) / 2 * frame.width());
    const QColor low = frame.pixelColor(x, static_cast<int>((1.0 - box[1]) * frame.height()) - 3);
    const QColor high = frame.pixelColor(x, static_cast<int>((1.0 - box[3]) * frame.height()) + 3);
    QVERIFY2(low.blue() > low.red() && high.red() > high.blue(),
             qPrintable(low.name() + " " + high.name()));
    // without the trace, no bar
    window.showTraceAction()->setChecked(false);
    QVERIFY(!view->colourBar().isVisible());
  }

  // a real Robotino run over the pipe: the window follows the robot and colours its path by the
  // tracking error the model sends; BONDSIM_DOC_IMAGES=DIR also saves viewer_follow.png there
  void aRealRunIsFollowedAndColouredInTheWindow() {
    MainWindow window;
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QString error;
    QVERIFY2(window.openFile(BONDSIM_SOURCE_DIR "/models/robotino/Projects/Robotino.xml", &error),
             qPrintable(error));
    window.showTraceAction()->setChecked(true);
    SceneView* view = window.activeView();
    view->setFollowSettings(bondsim::render::FollowSettings{.distance = 1.4, .elevation = 20.0});
    QVERIFY(window.followPath("Robotino/center", &error));
    const QString channel = QString("follow-%1").arg(getpid());
    QVERIFY2(window.pipe()->open(channel, &error), qPrintable(error));
    QProcess sim;
    sim.setProcessChannelMode(QProcess::MergedChannels);
    sim.start(BONDSIM_CLI, {"run", BONDSIM_SOURCE_DIR "/models/robotino/robotino.bgm", "--t-end",
                            "12", "--connect", channel, "--pace", "fast", "--fps", "20",
                            "--viewer-timeout", "60", "--quiet"});
    QVERIFY(sim.waitForStarted());
    QElapsedTimer clock;
    clock.start();
    while (sim.state() != QProcess::NotRunning && clock.elapsed() < 300000) QTest::qWait(20);
    const QByteArray said = sim.readAll();
    QVERIFY2(sim.exitCode() == 0, said.constData());
    QCOMPARE(window.pipe()->framesServed(), 241L);
    QVERIFY(view->colourBar().isVisible());
    QCOMPARE(QString::fromStdString(view->colourBar().title()), QString("Pipe.err (m)"));
    QCOMPARE(view->colourBar().labels().back(), std::string("2e-06"));  // the model's trace-range
    QVERIFY(view->trace().values().size() > 200);
    const auto [lo, hi] =
        std::minmax_element(view->trace().values().begin(), view->trace().values().end());
    QVERIFY2(*lo >= 0.0 && *hi > *lo && *hi < 2e-6, qPrintable(QString::number(*hi)));
    const double off = offCentre(view, *window.activeDocument()->liveScene(), "Robotino/center");
    QVERIFY2(off < 0.25, qPrintable(QString::number(off)));
    const QByteArray folder = qgetenv("BONDSIM_DOC_IMAGES");
    if (!folder.isEmpty()) {
      qInfo("the probe is %g of the view's height off its centre", off);
      QTest::qWait(200);
      QVERIFY(window.grab().save(QString::fromUtf8(folder) + "/viewer_follow.png"));
    }
    window.pipe()->close();
  }
};

int main(int argc, char** argv) {
  bondsim::ui::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("BondSimTest");
  FollowTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "bondsim3d_follow_test.moc"
