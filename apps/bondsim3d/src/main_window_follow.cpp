// the main window's View > Follow (a probe or element kept centred), Follow Settings and
// Fit to Trace
#include <QActionGroup>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QMenu>
#include <QStatusBar>
#include <stdexcept>

#include "main_window.h"
#include "scene_document.h"
#include "scene_view.h"

namespace bondsim::viewer {

void MainWindow::createFollowActions(QMenu* view) {
  followMenu_ = view->addMenu(tr("F&ollow"));
  connect(followMenu_, &QMenu::aboutToShow, this, &MainWindow::fillFollowMenu);
  view->addAction(tr("Follow Se&ttings..."), this, [this] {
    SceneView* v = activeView();
    if (v == nullptr) return;
    if (auto settings = askFollow_(v->followSettings())) v->setFollowSettings(*settings);
  });
  view->addAction(tr("Fit to Tra&ce"), this, [this] {
    if (SceneView* v = activeView()) v->fitToTrace();
  });
  askFollow_ = [this](const render::FollowSettings& now) -> std::optional<render::FollowSettings> {
    QDialog dialog(this);
    dialog.setWindowTitle(tr("Follow Settings"));
    auto* form = new QFormLayout(&dialog);
    auto* distance = new QDoubleSpinBox;
    distance->setRange(0.05, 100.0);
    distance->setDecimals(2);
    distance->setSingleStep(0.1);
    distance->setSuffix(tr(" m"));
    distance->setValue(now.distance);
    auto* elevation = new QDoubleSpinBox;
    elevation->setRange(-89.0, 89.0);
    elevation->setDecimals(1);
    elevation->setSuffix(tr(" °"));
    elevation->setValue(now.elevation);
    form->addRow(tr("Distance"), distance);
    form->addRow(tr("Elevation"), elevation);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    form->addRow(buttons);
    if (dialog.exec() != QDialog::Accepted) return std::nullopt;
    render::FollowSettings chosen = now;
    chosen.distance = distance->value();
    chosen.elevation = elevation->value();
    return chosen;
  };
}

void MainWindow::fillFollowMenu() {
  followMenu_->clear();
  SceneView* view = activeView();
  SceneDocument* doc = activeDocument();
  if (view == nullptr || doc == nullptr || doc->liveScene() == nullptr) {
    followMenu_->addAction(tr("(no 3D scene)"))->setEnabled(false);
    return;
  }
  auto* group = new QActionGroup(followMenu_);
  const auto& current = view->followTarget();
  QAction* none = followMenu_->addAction(tr("&None"), this, [this] { followPath(QString()); });
  none->setCheckable(true);
  none->setChecked(!current);
  group->addAction(none);
  followMenu_->addSeparator();
  for (const std::string& path : followTargetNames(*doc->liveScene())) {
    const QString name = QString::fromStdString(path);
    QAction* a = followMenu_->addAction(name, this, [this, name] { followPath(name); });
    a->setCheckable(true);
    a->setChecked(current && current->path == path);
    group->addAction(a);
  }
}

bool MainWindow::followPath(const QString& path, QString* error) {
  SceneView* view = activeView();
  SceneDocument* doc = activeDocument();
  try {
    if (view == nullptr || doc == nullptr || doc->liveScene() == nullptr) {
      throw std::runtime_error("no 3D scene is open");
    }
    if (path.isEmpty()) {
      view->setFollowTarget(std::nullopt, *doc->liveScene());
      statusBar()->showMessage(tr("Not following"), 4000);
      return true;
    }
    view->setFollowTarget(findFollowTarget(*doc->liveScene(), path.toStdString()),
                          *doc->liveScene());
  } catch (const std::exception& e) {
    if (error != nullptr) *error = QString::fromStdString(e.what());
    statusBar()->showMessage(QString::fromStdString(e.what()), 8000);
    return false;
  }
  statusBar()->showMessage(tr("Following %1").arg(path), 4000);
  return true;
}

}  // namespace bondsim::viewer
