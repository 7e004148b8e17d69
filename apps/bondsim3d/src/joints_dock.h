#pragma once

#include <QDockWidget>
#include <QPointer>
#include <vector>

class QSlider;
class QDoubleSpinBox;
class QLabel;
class QVBoxLayout;

namespace bondsim::viewer {

class SceneDocument;

/// the Joints dock: a slider and a spin box per joint that drive the mechanism by hand;
/// rotations are shown in degrees modulo 360 with the whole turns beside them (a wheel at
/// 41.6 rad reads 6 turns + 223.49 degrees; editing the angle keeps the turns), translations
/// in metres (the document keeps SI values)
class JointsDock : public QDockWidget {
  Q_OBJECT

 public:
  /// an empty dock
  explicit JointsDock(QWidget* parent = nullptr);
  /// shows the joints of `document`'s scene (nullptr: none)
  void setDocument(SceneDocument* document);
  /// the spin box of joint `index`; nullptr when out of range
  QDoubleSpinBox* spinBox(std::size_t index) const;
  /// the turn count of joint `index` ("6 turns"); nullptr when out of range or a translation
  QLabel* turnsLabel(std::size_t index) const;
  /// the number of joint rows shown
  std::size_t rowCount() const { return rows_.size(); }

 private:
  struct Row {
    QSlider* slider;
    QDoubleSpinBox* spin;
    QLabel* turns;  // whole turns of a rotation, else nullptr
    double toUi;    // UI unit per SI unit (180/pi for rotations, 1 for translations)
  };
  void rebuild();
  void refreshValues();

  QPointer<SceneDocument> document_;
  QWidget* body_;
  std::vector<Row> rows_;
};

}  // namespace bondsim::viewer
