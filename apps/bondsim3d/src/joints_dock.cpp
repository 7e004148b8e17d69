#include "joints_dock.h"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSlider>
#include <cmath>
#include <numbers>

#include "angle_turns.h"
#include "scene_document.h"

namespace bondsim::viewer {

namespace {
constexpr int kSliderSteps = 100;  // slider ticks per UI unit (0.01 degree or 0.01 m)
}

JointsDock::JointsDock(QWidget* parent) : QDockWidget(tr("Joints"), parent), body_(nullptr) {
  setObjectName("jointsDock");
  auto* scroll = new QScrollArea;
  scroll->setWidgetResizable(true);
  setWidget(scroll);
  rebuild();
}

void JointsDock::setDocument(SceneDocument* document) {
  if (document_ != nullptr) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  if (document_ != nullptr) {
    connect(document_, &SceneDocument::sceneRebuilt, this, &JointsDock::rebuild);
    connect(document_, &SceneDocument::sceneRefreshed, this, &JointsDock::rebuild);
    connect(document_, &SceneDocument::jointsChanged, this, &JointsDock::refreshValues);
  }
  rebuild();
}

QDoubleSpinBox* JointsDock::spinBox(std::size_t index) const {
  return index < rows_.size() ? rows_[index].spin : nullptr;
}

QLabel* JointsDock::turnsLabel(std::size_t index) const {
  return index < rows_.size() ? rows_[index].turns : nullptr;
}

namespace {

QString turnsText(int turns) {
  return std::abs(turns) == 1 ? JointsDock::tr("%1 turn").arg(turns)
                              : JointsDock::tr("%1 turns").arg(turns);
}

}  // namespace

void JointsDock::rebuild() {
  rows_.clear();
  body_ = new QWidget;
  auto* grid = new QGridLayout(body_);
  LiveScene* live = document_ != nullptr ? document_->liveScene() : nullptr;
  const std::size_t count = live != nullptr ? live->kinematics().jointCount() : 0;
  if (count == 0) {
    grid->addWidget(new QLabel(live != nullptr ? tr("This scene has no joints.")
                                               : tr("No 3D scene yet (Scene > Create 3D Scene).")),
                    0, 0);
  }
  for (std::size_t i = 0; i < count; ++i) {
    const bool rotation = live->jointDrive(i) == scene::DriveType::Rotation;
    const double toUi = rotation ? 180.0 / std::numbers::pi : 1.0;
    // degrees within a turn (the turns apart), or metres either way
    const double range = rotation ? 359.99 : 2.0;
    auto* spin = new QDoubleSpinBox;
    spin->setRange(-range, range);
    spin->setDecimals(rotation ? 2 : 4);
    spin->setSingleStep(rotation ? 1.0 : 0.01);
    spin->setSuffix(rotation ? QString::fromUtf8(" °") : QString(" m"));
    auto* slider = new QSlider(Qt::Horizontal);
    slider->setRange(static_cast<int>(-range * kSliderSteps),
                     static_cast<int>(range * kSliderSteps));
    const int row = static_cast<int>(i);
    // a joint without a drive (a URDF fixed joint) is a rigid frame: shown, not editable
    const bool rigid = live->jointDrive(i) == scene::DriveType::None;
    const QString path = QString::fromStdString(live->kinematics().jointPath(i));
    grid->addWidget(new QLabel(rigid ? tr("%1 (fixed)").arg(path) : path), 2 * row, 0, 1, 2);
    slider->setEnabled(!rigid);
    spin->setEnabled(!rigid);
    grid->addWidget(slider, 2 * row + 1, 0);
    grid->addWidget(spin, 2 * row + 1, 1);
    QLabel* turns = nullptr;
    if (rotation) {
      turns = new QLabel(turnsText(0));
      turns->setObjectName(QString("turns%1").arg(row));
      turns->setToolTip(tr("whole turns of the joint; the box shows the angle within the turn"));
      grid->addWidget(turns, 2 * row + 1, 2);
    }
    connect(slider, &QSlider::valueChanged, spin,
            [spin](int v) { spin->setValue(static_cast<double>(v) / kSliderSteps); });
    connect(spin, &QDoubleSpinBox::valueChanged, this, [this, i, slider, toUi, rotation](double v) {
      const QSignalBlocker block(slider);
      slider->setValue(static_cast<int>(std::lround(v * kSliderSteps)));
      LiveScene* now = document_ != nullptr ? document_->liveScene() : nullptr;
      if (now == nullptr) return;
      // a new angle within the turn keeps the whole turns the joint has made
      const int whole = rotation ? splitTurns(now->kinematics().jointValue(i) * toUi).turns : 0;
      document_->setJointValue(i, joinTurns(whole, v) / toUi);
    });
    rows_.push_back({slider, spin, turns, toUi});
  }
  grid->setRowStretch(2 * static_cast<int>(count) + 1, 1);
  static_cast<QScrollArea*>(widget())->setWidget(body_);
  refreshValues();
}

void JointsDock::refreshValues() {
  LiveScene* live = document_ != nullptr ? document_->liveScene() : nullptr;
  if (live == nullptr) return;
  for (std::size_t i = 0; i < rows_.size() && i < live->kinematics().jointCount(); ++i) {
    double ui = live->kinematics().jointValue(i) * rows_[i].toUi;
    if (rows_[i].turns != nullptr) {
      const AngleTurns a = splitTurns(ui);
      rows_[i].turns->setText(turnsText(a.turns));
      ui = a.degrees;
    }
    const QSignalBlocker b1(rows_[i].spin), b2(rows_[i].slider);
    rows_[i].spin->setValue(ui);
    rows_[i].slider->setValue(static_cast<int>(std::lround(ui * kSliderSteps)));
  }
}

}  // namespace bondsim::viewer
