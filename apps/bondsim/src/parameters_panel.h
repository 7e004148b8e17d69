#pragma once

#include <QString>
#include <QWidget>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bondsim/dae/compiled_model.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QSlider;
class QVBoxLayout;

namespace bondsim::modeller {

/// The Parameters dock's contents: live parameters of the runs (docs/modeller.md, "Live
/// parameters"). The user picks any of the model's parameters by hierarchical name (as
/// `--set` takes them, e.g. "Chassis.m"); each gets a slider, a value field and an editable
/// range (min, max; by default 0 to twice the model's value). Runs compile the picked ones as
/// live parameters; during a run a released slider or a value field's Enter is one change,
/// sent as changeRequested and applied at the next output time. The document is never edited.
class ParametersPanel : public QWidget {
  Q_OBJECT

 public:
  /// An empty panel ("build the model to list its parameters").
  explicit ParametersPanel(QWidget* parent = nullptr);
  /// The parameters one can pick (a build's or a run's ModelInfo::parameters); rows of names
  /// that are gone are removed.
  void setAvailable(const std::vector<dae::ParameterValue>& parameters);
  /// Adds a row for parameter `name` at its model value; false if it is unknown or picked.
  bool pick(const QString& name);
  /// The picked names, in the order picked (CompileOptions::liveParameters of the next run).
  std::vector<std::string> liveNames() const;
  /// The picked parameters whose value was changed away from the model's before the run
  /// (name, value): a run applies them at its first output time.
  std::vector<std::pair<QString, double>> changedValues() const;
  /// Marks whether a run with the picked parameters goes on (rows picked during it wait for
  /// the next run).
  void setRunning(bool running, const std::vector<std::string>& live = {});
  /// Sets `name`'s value as if typed and confirmed (one change); false if not picked or out of
  /// its range.
  bool setValue(const QString& name, double value);
  /// Shows the value `name` took in the run (a change from the dock or scheduled), without
  /// asking for a change; `time` [s] goes in the row's tool tip. Nothing if not picked.
  void showRunValue(const QString& name, double value, double time);
  /// The slider of `name`'s row (nullptr if not picked).
  QSlider* slider(const QString& name) const;
  /// The value field of `name`'s row (nullptr if not picked).
  QLineEdit* valueField(const QString& name) const;
  /// The min and max fields of `name`'s row (nullptr if not picked).
  std::pair<QLineEdit*, QLineEdit*> rangeFields(const QString& name) const;
  /// The line under the rows: what a change does now.
  QString status() const;

 Q_SIGNALS:
  /// The user changed `name` to `value` (at the next output time of the run).
  void changeRequested(const QString& name, double value);

 private:
  struct Row {
    QString name;
    QWidget* box;
    QSlider* slider;
    QLineEdit *value, *min, *max;
    double model;    ///< the model's value
    double current;  ///< the value last set
  };
  Row* find(const QString& name);
  const Row* find(const QString& name) const;
  void commit(Row& row, double value);
  void showValue(Row& row);
  void updateStatus();

  std::vector<dae::ParameterValue> available_;
  std::vector<std::unique_ptr<Row>> rows_;
  std::vector<std::string> runLive_;  ///< live in the run going on
  bool running_ = false;
  QComboBox* picker_;
  QVBoxLayout* list_;
  QLabel* status_;
};

}  // namespace bondsim::modeller
