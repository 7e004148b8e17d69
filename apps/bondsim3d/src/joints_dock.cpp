#include "joints_dock.h"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSlider>
#include <numbers>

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
    connect(document_, &SceneDocument::jointsChanged, this, &JointsDock::refreshValues);
  }
  rebuild();
}

QDoubleSpinBox* JointsDock::spinBox(std::size_t index) const {
  return index < rows_.size() ? rows_[index].spin : nullptr;
}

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
    const double range = rotation ? 360.0 : 2.0;  // degrees or metres either way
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
    connect(slider, &QSlider::valueChanged, spin,
            [spin](int v) { spin->setValue(static_cast<double>(v) / kSliderSteps); });
    connect(spin, &QDoubleSpinBox::valueChanged, this, [this, i, slider, toUi](double v) {
      const QSignalBlocker block(slider);
      slider->setValue(static_cast<int>(std::lround(v * kSliderSteps)));
      if (document_ != nullptr) document_->setJointValue(i, v / toUi);
    });
    rows_.push_back({slider, spin, toUi});
  }
  grid->setRowStretch(2 * static_cast<int>(count) + 1, 1);
  static_cast<QScrollArea*>(widget())->setWidget(body_);
  refreshValues();
}

void JointsDock::refreshValues() {
  LiveScene* live = document_ != nullptr ? document_->liveScene() : nullptr;
  if (live == nullptr) return;
  for (std::size_t i = 0; i < rows_.size() && i < live->kinematics().jointCount(); ++i) {
    const double ui = live->kinematics().jointValue(i) * rows_[i].toUi;
    const QSignalBlocker b1(rows_[i].spin), b2(rows_[i].slider);
    rows_[i].spin->setValue(ui);
    rows_[i].slider->setValue(static_cast<int>(std::lround(ui * kSliderSteps)));
  }
}

}  // namespace bondsim::viewer
